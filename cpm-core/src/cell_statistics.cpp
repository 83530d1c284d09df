// cpm-core: per-cell particle statistics (docs/model.md sections 4 and 5).
#include "cpm/cell_statistics.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cpm/mapping.hpp"

namespace cpm {

void CellFields::resize(std::size_t n) {
  for (auto* scalar : {&epsS, &bulkDensity, &mass, &count, &theta, &fluctuationTheta, &pressure, &strainRate, &viscousCoefficient}) scalar->assign(n, 0.0);
  for (auto* vec : {&solidsVelocity, &centreOfMass, &meanVelocity, &viscousForce}) vec->assign(3 * n, 0.0);
  for (auto* tensor : {&velocityGradient, &viscousStress}) tensor->assign(9 * n, 0.0);
}

void clearCellSums(double* sums, std::size_t numCells) {
  std::fill(sums, sums + kCellSumStride * numCells, 0.0);
}

namespace {

// Mapped part, section 4 / eq. 18: volume, mass and momentum with weights w_ic.
inline void addMapped(const Grid& grid, const ParticleStencil& s, const double* u, double mass, double volume,
                      double* sums) {
  using namespace cellsum;
  const double mapped[5] = {volume, mass, mass * u[0], mass * u[1], mass * u[2]};
  mapFixed<5, kCellSumStride>(grid, s, mapped, sums + kMappedVolume);
}

// Statistics part, section 5: moments about the home cell's centre, added to
// cell[kMass .. kVelocitySquared] (the home cell's sums, or a copy of them).
inline void addStatistics(const Grid& grid, const ParticleStencil& s, const double* r, const double* u, double mass,
                          double* cell) {
  double d[3];
  for (int a = 0; a < 3; ++a) d[a] = r[a] - grid.cellCentreCoordinate(a, s.axis[a].cell);
  addCellMoments(d, u, mass, cell);
}

}  // namespace

void accumulateParticle(const Grid& grid, const ParticleStencil& s, const double* r, const double* u, double mass,
                        double volume, double* sums) {
  addMapped(grid, s, u, mass, volume, sums);
  addStatistics(grid, s, r, u, mass, sums + static_cast<std::size_t>(s.homeCell) * kCellSumStride);
}

void accumulateCellSums(const Grid& grid, const ParticleStencil* stencils, const ParticleArrays& p,
                        ConstScalarView volume, double* sums, const std::uint32_t* order) {
  clearCellSums(sums, grid.numCells());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t i = order ? order[k] : k;
    accumulateParticle(grid, stencils[i], p.position.at(i), p.velocity.at(i), p.mass[i], volume[i], sums);
  }
}

void accumulateCellSums(const Grid& grid, const ParticleArrays& p, double* sums, const std::uint32_t* order) {
  clearCellSums(sums, grid.numCells());
  // A cell's statistics entries take only the particles whose centre it
  // holds. In home-cell order (the stepper's) those come one after another:
  // their sums are kept in `run`, which starts at 0 as the cleared sums do,
  // and added to the cell once, when the next cell starts. The additions are
  // then the same, in the same order, as accumulateParticle's (in any other
  // order the result is the same sums, rounded differently).
  double run[kCellSumStride] = {};   // the layout of a cell's sums; entries kMass .. kVelocitySquared used
  std::int64_t runCell = -1;
  const auto flush = [&]() {
    if (runCell < 0) return;
    double* cell = sums + static_cast<std::size_t>(runCell) * kCellSumStride;
    for (int k = cellsum::kMass; k <= cellsum::kVelocitySquared; ++k) {
      cell[k] += run[k];
      run[k] = 0.0;
    }
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t i = order ? order[k] : k;
    const double* r = p.position.at(i);
    const double* u = p.velocity.at(i);
    const ParticleStencil s = computeStencil(grid, r);
    addMapped(grid, s, u, p.mass[i], sphereVolume(p.radius[i]), sums);
    if (s.homeCell != runCell) {
      flush();
      runCell = s.homeCell;
    }
    addStatistics(grid, s, r, u, p.mass[i], run);
  }
  flush();
}

namespace {

// True when every eigenvalue of the symmetric g exceeds `bound` by a clear
// margin: g - 2 bound I positive definite (Sylvester: its leading minors
// are positive). lambda_max <= trace(g) for a positive semi-definite g, so
// with bound = max(floor, trace / maxCondition) every direction is resolved
// and the eigen-decomposition below would keep all three; the margin of a
// factor 2 lies far beyond its round-off, so both paths always agree.
bool clearlyFullRank(const Mat3& g, double bound) {
  const double s = 2.0 * bound;
  const double a = g(0, 0) - s, b = g(1, 1) - s, c = g(2, 2) - s;
  const double minor2 = a * b - g(0, 1) * g(1, 0);
  const double det = a * (b * c - g(1, 2) * g(2, 1)) - g(0, 1) * (g(1, 0) * c - g(1, 2) * g(2, 0)) +
                     g(0, 2) * (g(1, 0) * g(2, 1) - b * g(2, 0));
  return a > 0.0 && minor2 > 0.0 && det > 0.0;
}

}  // namespace

Mat3 regularisedInverse(const Mat3& g, double eigenvalueFloor, double maxCondition, int* rank) {
  // The common case (a cell with particles spread in 3D) without the
  // eigen-decomposition: the same exact inverse it would return.
  // (1e-8 trace: a margin above the eigen-solver's round-off even for a
  // zero floor and an unbounded condition number)
  if (clearlyFullRank(g, std::max({eigenvalueFloor, g.trace() / maxCondition, 1e-8 * g.trace()}))) {
    if (rank) *rank = 3;
    return g.inverse();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(g);
  const Vec3 lambda = eig.eigenvalues();   // ascending
  const double cut = std::max(eigenvalueFloor, lambda[2] / maxCondition);
  Mat3 inverse = Mat3::Zero();
  int kept = 0;
  for (int k = 0; k < 3; ++k) {
    if (!(lambda[k] > cut)) continue;   // unresolved direction, section 5 [choice]
    const Vec3 q = eig.eigenvectors().col(k);
    inverse += q * q.transpose() / lambda[k];
    ++kept;
  }
  if (rank) *rank = kept;
  return kept == 3 ? Mat3(g.inverse()) : inverse;   // full rank: the exact inverse, no eigenvector round-off
}

namespace {

Mat3 symmetricFromSums(const double* m) {
  Mat3 s;
  s << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
  return s;
}

// Fills the gradient and Theta of a cell whose M, N, R_cm, V_cm, G and C are set.
void velocityGradientAndTheta(CellStatistics& st, double meanSquaredFluctuation, double minCellEdge,
                              const StatisticsOptions& opt) {
  if (st.count >= opt.minParticlesForGradient) {
    const double spread = opt.minSpreadFraction * minCellEdge;
    const Mat3 gInverse = regularisedInverse(st.gyration, spread * spread, opt.maxConditionNumber,
                                             &st.resolvedDirections);
    st.velocityGradient = gInverse * st.correlation;   // eq. 15
  }
  // <|v - V_cm|^2>, and minus the part the linear fit explains
  const double aboutFit = meanSquaredFluctuation - (st.correlation.transpose() * st.velocityGradient).trace();
  const double fluctuation = opt.theta == ThetaDefinition::AboutLinearFit ? aboutFit : meanSquaredFluctuation;
  // section 5 / Table 1; >= 0 against round-off, exactly 0 for a single particle
  st.theta = st.count < 2 ? 0.0 : std::max(0.0, fluctuation / 3.0);
  st.fluctuationTheta = st.count < 2 ? 0.0 : std::max(0.0, aboutFit / 3.0);   // section 7d
}

}  // namespace

CellStatistics finaliseCell(const double* sum, const Vec3& cellCentre, double minCellEdge,
                            const StatisticsOptions& opt) {
  using namespace cellsum;
  CellStatistics st;
  st.centreOfMass = cellCentre;
  st.count = static_cast<int>(std::lround(sum[kCount]));
  st.mass = sum[kMass];
  if (!(st.mass > 0.0) || st.count == 0) return st;   // empty cell: all zero

  const double invM = 1.0 / st.mass;
  const Vec3 offset = Vec3(sum[kMassPosition], sum[kMassPosition + 1], sum[kMassPosition + 2]) * invM;
  st.centreOfMass = cellCentre + offset;   // R_cm = sum m r / M
  st.meanVelocity = Vec3(sum[kMomentum], sum[kMomentum + 1], sum[kMomentum + 2]) * invM;   // V_cm
  // eq. 16: G = (1/M) sum m d d^T - d_cm d_cm^T   (d relative to x_c)
  st.gyration = symmetricFromSums(sum + kSecondMoment) * invM - offset * offset.transpose();
  // eq. 17: C = (1/M) sum m d u^T - d_cm V_cm^T
  st.correlation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sum + kPositionVelocity) * invM -
                   offset * st.meanVelocity.transpose();
  const double meanSquare = sum[kVelocitySquared] * invM - st.meanVelocity.squaredNorm();
  velocityGradientAndTheta(st, meanSquare, minCellEdge, opt);
  return st;
}

void finaliseCellStatistics(const Grid& grid, const double* sums, const StatisticsOptions& options,
                            CellFields& out) {
  const double invCellVolume = 1.0 / grid.cellVolume();
  const double minEdge = grid.minSpacing();
  out.nonFiniteCells = 0;
  for (std::size_t c = 0; c < grid.numCells(); ++c)
    finaliseCellInto(c, sums + c * kCellSumStride, grid.cellCentre(c), invCellVolume, minEdge, options, out);
}

void finaliseCellInto(std::size_t c, const double* sum, const Vec3& cellCentre, double invCellVolume, double minEdge,
                      const StatisticsOptions& options, CellFields& out) {
  using namespace cellsum;
  double total = 0.0;   // NaN and Inf survive the sum
  for (int k = 0; k < kCellSumStride; ++k) total += sum[k];
  if (!std::isfinite(total) && out.nonFiniteCells++ == 0) out.firstNonFiniteCell = c;
  out.epsS[c] = sum[kMappedVolume] * invCellVolume;   // eq. 18
  const double mappedMass = sum[kMappedMass];
  out.bulkDensity[c] = mappedMass * invCellVolume;
  for (int a = 0; a < 3; ++a)   // U_s,c, section 7a [choice]: mass-weighted mapped mean
    out.solidsVelocity[3 * c + a] = mappedMass > 0.0 ? sum[kMappedMomentum + a] / mappedMass : 0.0;

  const CellStatistics st = finaliseCell(sum, cellCentre, minEdge, options);
  out.mass[c] = st.mass;
  out.count[c] = st.count;
  out.theta[c] = st.theta;
  out.fluctuationTheta[c] = st.fluctuationTheta;
  Eigen::Map<Vec3>(&out.centreOfMass[3 * c]) = st.centreOfMass;
  Eigen::Map<Vec3>(&out.meanVelocity[3 * c]) = st.meanVelocity;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&out.velocityGradient[9 * c]) = st.velocityGradient;
}

}  // namespace cpm
