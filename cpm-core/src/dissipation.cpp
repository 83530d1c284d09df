// cpm-core: intra-cell collisional dissipation and pressure (docs/model.md section 7d).
#include "cpm/dissipation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpm/mapping.hpp"
#include "names.hpp"

namespace cpm {

const std::vector<std::string>& dissipationNames() {
  static const std::vector<std::string> names = {"none", "collisional"};
  return names;
}
Dissipation dissipationFromName(const std::string& name) {
  return static_cast<Dissipation>(detail::nameIndex("dissipation", name, dissipationNames()));
}

const std::vector<std::string>& collisionalPressureNames() {
  static const std::vector<std::string> names = {"none", "kinetic", "kinetic_force"};
  return names;
}
CollisionalPressure collisionalPressureFromName(const std::string& name) {
  return static_cast<CollisionalPressure>(
      detail::nameIndex("collisional pressure", name, collisionalPressureNames()));
}

const std::vector<std::string>& fluctuationReferenceNames() {
  static const std::vector<std::string> names = {"interpolated", "fit"};
  return names;
}
FluctuationReference fluctuationReferenceFromName(const std::string& name) {
  return static_cast<FluctuationReference>(
      detail::nameIndex("fluctuation reference", name, fluctuationReferenceNames()));
}

const std::vector<std::string>& collisionalViscosityNames() {
  static const std::vector<std::string> names = {"none", "kinetic"};
  return names;
}
CollisionalViscosity collisionalViscosityFromName(const std::string& name) {
  return static_cast<CollisionalViscosity>(
      detail::nameIndex("collisional viscosity", name, collisionalViscosityNames()));
}

const std::vector<std::string>& radialDistributionNames() {
  static const std::vector<std::string> names = {"carnahan_starling", "lun"};
  return names;
}
RadialDistribution radialDistributionFromName(const std::string& name) {
  return static_cast<RadialDistribution>(
      detail::nameIndex("radial distribution", name, radialDistributionNames()));
}

double radialDistribution(RadialDistribution model, double epsS, double epsMax) {
  const double inf = std::numeric_limits<double>::infinity();
  const double eps = std::max(epsS, 0.0);
  if (model == RadialDistribution::Lun) {
    if (!(eps < epsMax)) return inf;
    return std::pow(1.0 - eps / epsMax, -2.5 * epsMax);
  }
  if (!(eps < 1.0)) return inf;
  const double free = 1.0 - eps;
  return (1.0 - 0.5 * eps) / (free * free * free);
}

const std::vector<std::string>& frictionLawNames() {
  static const std::vector<std::string> names = {"dem", "jenkins_zhang"};
  return names;
}
FrictionLaw frictionLawFromName(const std::string& name) {
  return static_cast<FrictionLaw>(detail::nameIndex("friction law", name, frictionLawNames()));
}

namespace {

// DEM's homogeneous cooling (validation/results/dissipation-2026-12-22,
// `validation/cooling.py report`): e_eff of Haff's law with Carnahan-Starling's
// g0 fitted to KE(t) over 0.5 s, eps_s 0.35, LIGGGHTS' hertz with tangential
// history (Young 5e6 Pa, Poisson 0.45, dt 1e-5), 2744 beads of 2.5 mm from a
// melted start. Rows: the contacts' e; columns: mu.
constexpr int kMeasuredE = 3, kMeasuredMu = 6;
constexpr double kMeasuredRestitution[kMeasuredE] = {0.84, 0.9, 0.97};
constexpr double kMeasuredFriction[kMeasuredMu] = {0.0, 0.1, 0.2, 0.35, 0.5, 1.0};
constexpr double kMeasuredEffective[kMeasuredE][kMeasuredMu] = {
    {0.823, 0.704, 0.643, 0.600, 0.601, 0.586},
    {0.885, 0.759, 0.699, 0.667, 0.638, 0.640},
    {0.965, 0.830, 0.763, 0.730, 0.711, 0.712},
};

// Linear interpolation of y(x) on the ascending nodes, held at the ends.
template <int N>
double interpolateHeld(const double (&x)[N], const double* y, double at) {
  if (at <= x[0]) return y[0];
  for (int k = 1; k < N; ++k)
    if (at <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[N - 1];
}

// 1 - e_eff^2 = r_n(e) (1 - e^2) + Delta(e, mu) of the measured law.
double measuredLoss(double e, double mu) {
  double normalRatio[kMeasuredE], friction[kMeasuredE];
  for (int r = 0; r < kMeasuredE; ++r) {
    const double e0 = kMeasuredRestitution[r];
    double loss[kMeasuredMu];
    for (int m = 0; m < kMeasuredMu; ++m) loss[m] = 1.0 - kMeasuredEffective[r][m] * kMeasuredEffective[r][m];
    normalRatio[r] = loss[0] / (1.0 - e0 * e0);
    friction[r] = interpolateHeld(kMeasuredFriction, loss, mu) - loss[0];
  }
  return interpolateHeld(kMeasuredRestitution, normalRatio, e) * (1.0 - e * e) +
         interpolateHeld(kMeasuredRestitution, friction, e);
}

}  // namespace

double effectiveRestitution(double restitution, double friction, FrictionLaw law) {
  if (law == FrictionLaw::JenkinsZhang)
    return std::max(0.0, restitution - 1.5 * friction * std::exp(-3.0 * friction));
  return std::sqrt(std::max(0.0, 1.0 - measuredLoss(restitution, friction)));
}

double unbiasedFluctuationTheta(double theta, double count, int minParticlesForGradient) {
  const double fitted = count >= minParticlesForGradient ? 4.0 : 1.0;
  return count > fitted ? theta * count / (count - fitted) : theta;
}

double haffCoefficient(const DissipationOptions& o, double epsS) {
  const double g0 = radialDistribution(o.g0, epsS, o.epsMax);
  if (std::isinf(g0)) return g0;
  const double e = o.restitution;
  return 8.0 * (1.0 - e * e) * g0 * std::max(epsS, 0.0) / (o.particleDiameter * std::sqrt(M_PI));
}

double fluctuationDecayFactor(const DissipationOptions& o, double epsS, double theta, double dt) {
  if (!(theta > 0.0) || !(epsS > 0.0)) return 1.0;
  const double a = haffCoefficient(o, epsS);
  if (std::isinf(a)) return 0.0;   // g0 diverges: a packed cell's fluctuation is gone within the step
  return 1.0 / (1.0 + 0.5 * a * std::sqrt(theta) * dt);   // exact step of Haff's law (header, d1)
}

void fluctuationDecayFactors(const DissipationOptions& o, const CellFields& cells, double dt,
                             int minParticlesForGradient, double* factor) {
  for (std::size_t c = 0; c < cells.numCells(); ++c)
    factor[c] = fluctuationDecayFactor(
        o, cells.epsS[c], unbiasedFluctuationTheta(cells.fluctuationTheta[c], cells.count[c], minParticlesForGradient),
        dt);
}

double applyDissipation(const Grid& grid, const DissipationOptions& o, const CellFields& cells, const double* factor,
                        const ParticleArrays& p, const std::uint32_t* homeCell, const double* statisticsVelocity) {
  using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  double removed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t c = homeCell[i];
    const double damp = 1.0 - factor[c];
    if (!(damp > 0.0)) continue;
    const Eigen::Map<const Vec3> r(p.position.at(i));
    const Eigen::Map<const Vec3> v(statisticsVelocity ? statisticsVelocity + 3 * i : p.velocity.at(i));
    Vec3 reference;
    if (o.reference == FluctuationReference::Interpolated) {   // sum_c w_ic U_s,c (section 4's weights)
      reference = interpolateVec3(grid, computeStencil(grid, p.position.at(i)), cells.solidsVelocity.data());
    } else {   // the home cell's linear fit
      const Eigen::Map<const Vec3> mean(&cells.meanVelocity[3 * c]);
      const Eigen::Map<const Vec3> centre(&cells.centreOfMass[3 * c]);
      const Eigen::Map<const RowMat3> gradU(&cells.velocityGradient[9 * c]);   // (a, b) = d u_b / d x_a
      reference = mean + gradU.transpose() * (r - centre);
    }
    const Vec3 fluctuation = v - reference;
    auto u = mutableVec(p.velocity, i);
    const Vec3 before = u;
    u -= damp * fluctuation;
    removed += 0.5 * p.mass[i] * (before.squaredNorm() - u.squaredNorm());
  }
  return removed;
}

void collisionalPressure(const DissipationOptions& o, const CellFields& cells, int minParticlesForGradient,
                         double* pressure) {
  for (std::size_t c = 0; c < cells.numCells(); ++c) {
    const double eps = cells.epsS[c];
    const double theta = unbiasedFluctuationTheta(cells.fluctuationTheta[c], cells.count[c], minParticlesForGradient);
    pressure[c] = 0.0;
    if (!(eps > 0.0) || !(theta > 0.0)) continue;
    // rho_p eps_s^2 = (rho_p eps_s) eps_s with the mapped bulk density; g0 bounded
    // where it diverges (the packing pressure of section 6 takes over there)
    const double g0 = std::min(radialDistribution(o.g0Stress, eps, o.epsMax), o.g0StressMax);
    pressure[c] = 2.0 * (1.0 + o.restitution) * cells.bulkDensity[c] * eps * g0 * theta;   // header, d2
  }
}

void collisionalViscosity(const DissipationOptions& o, const CellFields& cells, int minParticlesForGradient,
                          double* viscosity) {
  for (std::size_t c = 0; c < cells.numCells(); ++c) {
    const double eps = cells.epsS[c];
    const double theta = unbiasedFluctuationTheta(cells.fluctuationTheta[c], cells.count[c], minParticlesForGradient);
    viscosity[c] = 0.0;
    if (!(eps > 0.0) || !(theta > 0.0)) continue;
    const double g0 = std::min(radialDistribution(o.g0Stress, eps, o.epsMax), o.g0StressMax);
    viscosity[c] = 0.8 * (1.0 + o.restitution) * cells.bulkDensity[c] * eps * g0 * o.particleDiameter *
                   std::sqrt(theta / M_PI);   // header, d3
  }
}

std::size_t addViscousExchange(const Grid& grid, const double* mu, const CellFields& cells, double dt,
                               double* force) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
  const double cellVolume = grid.cellVolume();
  std::size_t cut = 0;
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          if (ijk[a] == n[a] - 1) continue;   // walls: section 9
          const std::size_t hi = c + stride[a];
          if (!(cells.epsS[c] > 0.0) || !(cells.epsS[hi] > 0.0)) continue;
          const double coefficient = 0.5 * (mu[c] + mu[hi]) * grid.faceArea(a) / grid.spacing(a);
          const double mLo = cells.bulkDensity[c] * cellVolume, mHi = cells.bulkDensity[hi] * cellVolume;
          const double reduced = mLo * mHi / (mLo + mHi);
          for (int b = 0; b < 3; ++b) {
            const double difference = cells.solidsVelocity[3 * hi + b] - cells.solidsVelocity[3 * c + b];
            double flux = coefficient * difference;            // the force on c, -flux on hi
            const double bound = reduced * difference / (6.0 * dt);
            if (std::abs(flux) > std::abs(bound)) {
              flux = bound;
              ++cut;
            }
            force[3 * c + b] += flux;
            force[3 * hi + b] -= flux;
          }
        }
      }
  return cut;
}

void addPressureForces(const Grid& grid, const double* pressure, const double* epsS, double* force) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        if (!(epsS[c] > 0.0)) continue;   // no particles to carry it
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          // face value: sqrt(p_lo p_hi), the pair density across the face (header, d2); a wall
          // face the cell's own (the wall's reaction)
          const double high = ijk[a] == n[a] - 1 ? pressure[c] : std::sqrt(pressure[c] * pressure[c + stride[a]]);
          const double low = ijk[a] == 0 ? pressure[c] : std::sqrt(pressure[c] * pressure[c - stride[a]]);
          force[3 * c + a] -= grid.faceArea(a) * (high - low);
        }
      }
}

}  // namespace cpm
