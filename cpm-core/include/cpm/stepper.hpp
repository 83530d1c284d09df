// cpm-core: one CPM particle step, sequencing the phase functions.
//
// Order of one step (docs/model.md sections 8, 4, 5, 6, 7, 9):
//   beginStep     Table 2 steps 1-2: implicit-drag half kick, drift
//   finishVerlet  Table 2 step 5: second half kick, giving u' = v(t+dt)
//   accumulate    step 3: stencils at the new positions; raw cell sums
//                 (mapped eps_s and U_s, section 5 moments of u'), see cell_statistics.hpp
//   -- a parallel caller sums cellSums() over ranks here --
//   finalise      section 5 statistics, section 6 stress, face gradients of
//                 p_s and eps_s, section 7b viscous cell forces
//   endStep       section 7 collision update, position update, section 9 walls
// step() runs them all for a serial caller. With StatisticsVelocity::HalfStep
// (the order before the model issue) finishVerlet comes after finalise, and
// the statistics are those of v(t+dt/2).
//
// The stepper owns every work buffer; after reserve(n) (or the first step
// with n particles) a step with at most n particles does no heap allocation.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cpm/cell_statistics.hpp"
#include "cpm/collision.hpp"
#include "cpm/dissipation.hpp"
#include "cpm/grid.hpp"
#include "cpm/integrator.hpp"
#include "cpm/packing.hpp"
#include "cpm/stress.hpp"
#include "cpm/walls.hpp"

namespace cpm {

// Section 7 [choice]: Corrected: r^{n+1} = r^n + dt u^{n+1} (eq. 20, default,
// stops over-packing); Verlet: keep r^n + dt v(t+dt/2).
enum class PositionUpdate { Corrected, Verlet };

// Section 5 [choice]: the velocities the cell statistics (U_s, grad u_s,
// Theta) are taken from. FullStep: u' = v(t+dt), after the second half kick,
// the velocities the collision update of section 7 corrects (the paper's
// order). HalfStep: v(t+dt/2), before it (default: with FullStep two
// coupled test beds' pressure drops left their tolerance; docs/cpm-core.md
// choice 12).
enum class StatisticsVelocity { FullStep, HalfStep };

// The solids fraction that the stress of section 6 (and the
// denser-packing test of section 7a) sees in wall cells [choice]:
// Fold (default): the mapped eps_s of section 4. Reachable: the mapped eps_s
// over the cell's reachable fraction prod_a (1 - r/h_a) along each axis
// with a wall at the cell (r: wallReach, the mean particle radius).
// Particle centres stay r from a wall, so uniformly spread centres map to
// (1 - r/h) of the bulk value there; Reachable reads such a packing as
// uniform (docs/model.md section 4). The gas and the mass and momentum
// mapping keep the mapped values.
enum class WallPacking { Fold, Reachable };

struct StepperOptions {
  double dt = 2e-4;                 // Table 3 fluid time step [s]
  std::string stressModel = "ss";   // see stressModelNames()
  StressParameters stress;
  StatisticsOptions statistics;
  CollisionOptions collision;
  PositionUpdate positionUpdate = PositionUpdate::Corrected;
  StatisticsVelocity statisticsVelocity = StatisticsVelocity::HalfStep;   // docs/cpm-core.md choice 12
  WallSet walls{};                  // xlo xhi ylo yhi zlo zhi, Table 3 defaults
  WallFriction wallFriction = WallFriction::Impulse;   // section 9
  WallPacking wallPacking = WallPacking::Fold;         // section 4
  WallGradient wallGradient = WallGradient::Zero;      // section 7a, wall faces of the face gradients
  double wallReach = 1.25e-3;       // r of WallPacking::Reachable and WallGradient::CentreOfMass [m] (Table 3's radius)
  ImplicitPackingOptions implicitPacking;   // collision.packing == Implicit (section 7c)
  DissipationOptions dissipation;           // section 7d: intra-cell dissipation and collisional pressure
};

struct StepReport {
  std::size_t limitedCorrections = 0;   // particles whose du_I was cut by MinMod (eq. 27)
  std::size_t wrongDirection = 0;       // particles moving away from denser packing: du_I' = 0
  std::size_t wallCollisions = 0;       // section 9 collisions
  std::size_t viscousCappedCells = 0;   // cells whose viscous coefficient hit the stability cap
  std::size_t viscousLimitedFaces = 0;  // face components whose exchange ViscousLimit::Stick cut
  std::size_t wallFrictionBounded = 0;  // wall cells whose continuum friction was bounded by their slip
  int packingIterations = 0;            // PackingCorrection::Implicit: CG iterations of the solve
  double packingResidual = 0.0;         // and its final relative residual
  double dissipatedEnergy = 0.0;        // Dissipation::Collisional: fluctuation energy removed this step [J]
};

class Stepper {
 public:
  // Throws std::invalid_argument for an unknown stress model or dt <= 0.
  Stepper(const Grid& grid, const StepperOptions& options, std::size_t particleCapacity = 0);

  // Grows the per-particle work buffers (the only call that allocates).
  void reserve(std::size_t particles);

  // Phases, in the order of the header comment. beginStep with withWalls applies each particle's
  // wall collisions (section 9) right after its drift, in the same pass, and
  // returns their number (fix cpm: no atom may be past a wall at LIGGGHTS'
  // exchange); without, it returns 0.
  std::size_t beginStep(const ParticleArrays& particles, const ParticleForcing& forcing, bool withWalls = false);
  void accumulate(const ParticleArrays& particles);
  double* cellSums() { return cellSums_.data(); }               // kCellSumStride * numCells doubles
  std::size_t cellSumCount() const { return cellSums_.size(); }
  void finalise();
  // The particles may have been re-ordered or migrated since beginStep()
  // (LIGGGHTS' exchange and sort between initial_ and final_integrate):
  // finishVerlet records v(t+dt/2) from their velocities when it is called.
  void finishVerlet(const ParticleArrays& particles, const ParticleForcing& forcing);   // Table 2 step 5
  // finishVerlet at its place in the order that StatisticsVelocity sets: a
  // caller calls the first before accumulate() and the second after
  // finalise(); exactly one of them runs finishVerlet.
  void kickBeforeStatistics(const ParticleArrays& p, const ParticleForcing& f) { if (fullStep()) finishVerlet(p, f); }
  void kickAfterStatistics(const ParticleArrays& p, const ParticleForcing& f) { if (!fullStep()) finishVerlet(p, f); }
  // Section 7, the position update and section 9 walls (applyCollisions with
  // walls), with the capped-cell count of finalise() in the report.
  StepReport endStep(const ParticleArrays& particles);

  // endStep's parts, for callers (and the benchmark) that time them;
  // applyCollisions with withWalls also does applyWalls' work, particle by
  // particle in the same pass (endStep's two, fused).
  StepReport applyCollisions(const ParticleArrays& particles, bool withWalls = false);  // section 7 + position
  std::size_t applyWalls(const ParticleArrays& particles);                              // section 9

  // All phases with the same forcing for both half kicks (serial caller).
  StepReport step(const ParticleArrays& particles, const ParticleForcing& forcing);

  // The grid the stepper works on: the whole grid, or a rank's window of it
  // (docs/parallel.md; the walls of faces inside the whole grid are then
  // disabled in options().walls by the caller). The safeguard counts of
  // finalise() take only the cells of setCountedCells() (default: all).
  const Grid& grid() const { return grid_; }
  void setCountedCells(const CellBox& cells) { counted_ = cells; }
  const CellBox& countedCells() const { return counted_; }
  const StepperOptions& options() const { return options_; }
  const StressModel& stressModel() const { return *stress_; }
  // Finalised per-cell fields (eps_s, U_s, p_s, Theta, |S|, ...), valid after finalise().
  const CellFields& cells() const { return cells_; }
  // Safeguards of the last finalise(): cells capped by maxViscousDiffusionNumber,
  // face components cut by ViscousLimit::Stick.
  std::size_t viscousCappedCells() const { return viscousCapped_; }
  // The largest particle speed of the last beginStep's drift [m/s]
  double largestDriftSpeed() const { return std::sqrt(largestDriftSpeedSquared_); }
  std::size_t viscousLimitedFaces() const { return viscousLimitedFaces_; }
  std::size_t wallFrictionBounded() const { return wallFrictionBounded_; }
  const ImplicitPackingReport& implicitPackingReport() const { return packingReport_; }
  // PackingCorrection::Implicit: the face correction velocity of the last finalise().
  const FaceVectorField& packingVelocity() const { return packingVelocity_; }
  const FaceVectorField& pressureGradient() const { return pressureGradient_; }
  const FaceVectorField& epsGradient() const { return epsGradient_; }
  // Section 7d, valid after finalise() when enabled: f and p_c per cell.
  const std::vector<double>& decayFactor() const { return decayFactor_; }
  const std::vector<double>& collisionalPressure() const { return collisionalPressure_; }
  const std::vector<double>& collisionalViscosity() const { return collisionalViscosity_; }

  // Heap memory the stepper holds [bytes]: per-particle work buffers
  // (capacity, home cell, order and v(t+dt/2): 32 bytes per particle) and
  // per-cell fields (sums, statistics, stress, face gradients, packed
  // collision fields), as reported by fix cpm's memory_usage().
  std::size_t particleBufferBytes() const;
  std::size_t cellBufferBytes() const;

 private:
  bool fullStep() const { return options_.statisticsVelocity == StatisticsVelocity::FullStep; }
  void ensureCapacity(std::size_t particles);
  void sortByHomeCell(std::size_t particles);

  Grid grid_;
  StepperOptions options_;
  std::unique_ptr<StressModel> stress_;
  std::vector<double> cellSums_;
  CellFields cells_;
  FaceVectorField pressureGradient_, epsGradient_;
  CollisionFieldStorage collisionFields_;
  CellBox counted_;
  std::size_t viscousCapped_ = 0;
  double largestDriftSpeedSquared_ = 0.0;
  std::size_t viscousLimitedFaces_ = 0;
  std::size_t wallFrictionBounded_ = 0;
  WallSet driftWalls_, updateWalls_;        // options_.walls as the impacts after the drift and after
                                            // the collision update see them (impactWalls())
  std::vector<double> packingFraction_;     // WallPacking::Reachable: eps_s over the reachable fraction
  // PackingCorrection::Implicit (section 7c): the solver, p_s' and rho_p per cell, the face velocity
  std::unique_ptr<ImplicitPacking> implicitPacking_;
  std::vector<double> stressDerivative_, particleDensity_;
  FaceVectorField packingVelocity_;
  ImplicitPackingReport packingReport_;
  // Section 7d: the fluctuation decay factor f and the collisional pressure p_c per cell
  std::vector<double> decayFactor_, collisionalPressure_, collisionalViscosity_;
  // Per particle only the home cell is stored: the stencils and volumes are
  // recomputed where they are used (cheaper than writing and re-reading
  // ~100 bytes per particle; the same function of the same position).
  std::vector<std::uint32_t> homeCell_;     // at the drifted positions
  std::vector<double> halfStepVelocity_;    // v(t+dt/2), for the corrected position update
  std::vector<std::uint32_t> order_;        // particle indices sorted by home cell (cache locality)
  std::vector<std::uint32_t> cellStart_;    // counting-sort offsets, numCells + 1
};

}  // namespace cpm
