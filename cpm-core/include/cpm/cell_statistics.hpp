// cpm-core: per-cell particle statistics (docs/model.md sections 4 and 5).
//
// Two phases, so a parallel caller can sum across ranks in between:
//   (a) accumulateCellSums(): raw per-cell sums of plain doubles, additive
//       over particles, hence over MPI ranks:
//         MPI_Allreduce(MPI_IN_PLACE, sums, kCellSumStride * numCells,
//                       MPI_DOUBLE, MPI_SUM, world);
//   (b) finaliseCellStatistics(): sums -> eps_s, U_s, mass, COM, V_cm, G, C,
//       grad u_s = G^-1 C, Theta.
//
// Layout of the sums: kCellSumStride (= 29) doubles per cell, cell c at
// sums[29*c .. 29*c+28]. Mapped entries (0..4) take every particle whose
// trilinear stencil touches c, weighted by w_ic; the statistics entries
// (5..28) take only the particles whose centre lies in c (section 5), with
// positions relative to the cell centre x_c (d_i = r_i - x_c) to keep
// round-off small:
//    0  sum_i w_ic V_i                         mapped volume (eq. 18)
//    1  sum_i w_ic m_i                         mapped mass
//    2..4   sum_i w_ic m_i u_i                 mapped momentum (x, y, z)
//    5  M   = sum m_i                          statistics mass
//    6  N   = number of particles
//    7..9   sum m_i d_i                        (x, y, z)
//    10..12 sum m_i u_i                        (x, y, z)
//    13..18 sum m_i d_a d_b                    (xx, yy, zz, xy, xz, yz)
//    19..27 sum m_i d_a u_b                    (3a + b; a = position, b = velocity)
//    28     sum m_i |u_i|^2
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpm/grid.hpp"

namespace cpm {

namespace cellsum {
constexpr int kMappedVolume = 0;
constexpr int kMappedMass = 1;
constexpr int kMappedMomentum = 2;
constexpr int kMass = 5;
constexpr int kCount = 6;
constexpr int kMassPosition = 7;
constexpr int kMomentum = 10;
constexpr int kSecondMoment = 13;
constexpr int kPositionVelocity = 19;
constexpr int kVelocitySquared = 28;
}  // namespace cellsum
constexpr int kCellSumStride = 29;

// Granular temperature estimator, section 5.
enum class ThetaDefinition {
  AboutMean,       // Theta = 1/3 <|v - V_cm|^2>, the model's (docs/model.md) formula (default)
  AboutLinearFit,  // [choice] fluctuation about V_cm + grad u_s^T (r - R_cm):
                   // the resolved mean shear is not counted as temperature
};

// Regularisation of degenerate cells, section 5 [choice]; see docs/cpm-core.md.
struct StatisticsOptions {
  // Below this many particles in a cell grad u_s = 0 (G cannot be resolved).
  int minParticlesForGradient = 4;
  // A principal direction of G is unresolved (dropped from the pseudo-inverse)
  // when its standard deviation sqrt(lambda) is below this fraction of the
  // smallest cell edge ...
  double minSpreadFraction = 0.01;
  // ... or when lambda < lambda_max / maxConditionNumber.
  double maxConditionNumber = 1e8;
  ThetaDefinition theta = ThetaDefinition::AboutMean;
};

// The statistics of one cell (section 5).
struct CellStatistics {
  double mass = 0.0;                 // M
  int count = 0;                     // N
  Vec3 centreOfMass = Vec3::Zero();  // R_cm (absolute; the cell centre when empty)
  Vec3 meanVelocity = Vec3::Zero();  // V_cm
  Mat3 gyration = Mat3::Zero();      // G, eq. 16
  Mat3 correlation = Mat3::Zero();   // C, eq. 17
  Mat3 velocityGradient = Mat3::Zero();   // grad u_s = G^+ C, eq. 15; (a, b) = d u_b / d x_a
  double theta = 0.0;                // granular temperature
  double fluctuationTheta = 0.0;     // Theta about V_cm + grad u_s^T (r - R_cm), whatever ThetaDefinition
                                     // says (section 7d: what collisions dissipate)
  int resolvedDirections = 0;        // rank of the regularised G (0 when grad u_s = 0)
};

// Per-cell fields for the whole grid, structure of arrays (vectors 3 per
// cell, tensors 9 per cell row-major). Filled by finaliseCellStatistics,
// evaluateCellStress and the collision phase; all are what VTK output needs.
struct CellFields {
  explicit CellFields(std::size_t numCells = 0) { resize(numCells); }
  void resize(std::size_t numCells);
  std::size_t numCells() const { return epsS.size(); }

  std::vector<double> epsS;              // eq. 18
  std::vector<double> solidsVelocity;    // U_s,c = sum w m u / sum w m (3), [choice] mapped mean
  std::vector<double> bulkDensity;       // rho_p eps_s = sum w m / V_cell (mapped solids mass per volume)
  std::vector<double> mass;              // M (particles with centre in c)
  std::vector<double> count;             // N
  std::vector<double> centreOfMass;      // R_cm (3)
  std::vector<double> meanVelocity;      // V_cm (3)
  std::vector<double> velocityGradient;  // grad u_s (9)
  std::vector<double> theta;             // Theta
  std::vector<double> fluctuationTheta;  // Theta about the cell's linear velocity field (section 7d)
  // Section 6, from evaluateCellStress:
  std::vector<double> pressure;          // p_s
  std::vector<double> strainRate;        // |S| = sqrt(S:S)
  std::vector<double> viscousCoefficient;  // 2 eps_s mu_s [Pa s] (after the stability cap, section 7b)
  std::vector<double> viscousStress;     // tau = 2 eps_s mu_s S (9), tension positive
  // Section 7b: Gauss-theorem viscous cell force F_c (3)
  std::vector<double> viscousForce;
  // From finaliseCellStatistics: cells whose raw sums hold a NaN or Inf (a
  // particle with a non-finite position, velocity or mass in the stencil),
  // and the first of them.
  std::size_t nonFiniteCells = 0;
  std::size_t firstNonFiniteCell = 0;
};

void clearCellSums(double* sums, std::size_t numCells);

// The statistics part of one particle (entries kMass .. kVelocitySquared of
// its home cell's sums, or a copy of them): d = r - x_c, the position
// relative to the home cell's centre. Shared by the Grid and the PolyMesh
// (poly_statistics.hpp), so both take the same moments.
inline void addCellMoments(const double d[3], const double* u, double mass, double* cell) {
  using namespace cellsum;
  cell[kMass] += mass;
  cell[kCount] += 1.0;
  for (int a = 0; a < 3; ++a) {
    cell[kMassPosition + a] += mass * d[a];
    cell[kMomentum + a] += mass * u[a];
    for (int b = 0; b < 3; ++b) cell[kPositionVelocity + 3 * a + b] += mass * d[a] * u[b];
  }
  cell[kSecondMoment + 0] += mass * d[0] * d[0];
  cell[kSecondMoment + 1] += mass * d[1] * d[1];
  cell[kSecondMoment + 2] += mass * d[2] * d[2];
  cell[kSecondMoment + 3] += mass * d[0] * d[1];
  cell[kSecondMoment + 4] += mass * d[0] * d[2];
  cell[kSecondMoment + 5] += mass * d[1] * d[2];
  cell[kVelocitySquared] += mass * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

// Adds particle (r, u, m, V) with stencil s to the sums (layout above).
void accumulateParticle(const Grid& grid, const ParticleStencil& s, const double* r, const double* u, double mass,
                        double volume, double* sums);

// Clears sums (kCellSumStride * numCells) and adds every particle, in the
// order order[0 .. n) when given (a permutation of 0 .. n-1, e.g. sorted by
// home cell for cache locality), else 0 .. n-1.
void accumulateCellSums(const Grid& grid, const ParticleStencil* stencils, const ParticleArrays& particles,
                        ConstScalarView volume, double* sums, const std::uint32_t* order = nullptr);

// The same sums with each particle's stencil and volume computed on the fly
// in the loop (nothing per particle is stored or read back): the stepper's
// hot loop. order as above (nullptr: 0 .. n-1).
void accumulateCellSums(const Grid& grid, const ParticleArrays& particles, double* sums, const std::uint32_t* order);

// Statistics of one cell from its kCellSumStride sums; cellCentre is x_c,
// minCellEdge the smallest cell edge (for the spread threshold).
CellStatistics finaliseCell(const double* cellSums, const Vec3& cellCentre, double minCellEdge,
                            const StatisticsOptions& options);

// Pseudo-inverse of the symmetric positive semi-definite G: principal
// directions with eigenvalue <= eigenvalueFloor or <= lambda_max /
// maxCondition are dropped. rank (if given) gets the number kept.
Mat3 regularisedInverse(const Mat3& g, double eigenvalueFloor, double maxCondition, int* rank = nullptr);

// Cell c's fields in out from its sums: eps_s and the bulk density (the
// mapped volume and mass times invCellVolume), U_s, and finaliseCell's
// statistics; a non-finite sum is counted in out.nonFiniteCells.
void finaliseCellInto(std::size_t c, const double* cellSums, const Vec3& cellCentre, double invCellVolume,
                      double minCellEdge, const StatisticsOptions& options, CellFields& out);

// Sums of every cell -> eps_s, U_s and the section 5 statistics in out
// (out must have grid.numCells() cells; stress fields are left untouched).
void finaliseCellStatistics(const Grid& grid, const double* sums, const StatisticsOptions& options,
                            CellFields& out);

}  // namespace cpm
