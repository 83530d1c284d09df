// cpm-core: the CPM particle step (see stepper.hpp for the order of phases).
#include "cpm/stepper.hpp"

#include <algorithm>
#include <stdexcept>

#include "cpm/mapping.hpp"

namespace cpm {

Stepper::Stepper(const Grid& grid, const StepperOptions& options, std::size_t particleCapacity)
    : grid_(grid), options_(options), stress_(makeStressModel(options.stressModel, options.stress)),
      cellSums_(kCellSumStride * grid.numCells(), 0.0), cells_(grid.numCells()), cellStart_(grid.numCells() + 1) {
  if (!(options.dt > 0.0)) throw std::invalid_argument("cpm::Stepper: dt must be positive");
  pressureGradient_.resize(grid_);
  epsGradient_.resize(grid_);
  reserve(particleCapacity);
}

void Stepper::reserve(std::size_t n) {
  stencils_.reserve(n);
  volume_.reserve(n);
  halfStepVelocity_.reserve(3 * n);
  order_.reserve(n);
}

void Stepper::ensureCapacity(std::size_t n) {
  if (n > stencils_.capacity()) reserve(n + n / 4);   // headroom for atoms migrating in
  stencils_.resize(n);
  volume_.resize(n);
  halfStepVelocity_.resize(3 * n);
  order_.resize(n);
}

// Counting sort of the particles by home cell: the cell sums and the cell
// fields are then visited nearly in memory order.
void Stepper::sortByHomeCell(std::size_t n) {
  std::fill(cellStart_.begin(), cellStart_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[stencils_[i].homeCell + 1];
  for (std::size_t c = 0; c < grid_.numCells(); ++c) cellStart_[c + 1] += cellStart_[c];
  for (std::size_t i = 0; i < n; ++i) order_[cellStart_[stencils_[i].homeCell]++] = static_cast<std::uint32_t>(i);
}

void Stepper::beginStep(const ParticleArrays& p, const ParticleForcing& forcing) {
  ensureCapacity(p.size());
  halfKick(p, forcing, options_.dt);                          // Table 2, step 1
  drift(p.position, asConst(p.velocity), options_.dt);        // Table 2, step 2
}

void Stepper::accumulate(const ParticleArrays& p) {
  ensureCapacity(p.size());
  computeStencils(grid_, asConst(p.position), stencils_.data());   // section 4
  for (std::size_t i = 0; i < p.size(); ++i) volume_[i] = sphereVolume(p.radius[i]);
  sortByHomeCell(p.size());
  accumulateCellSums(grid_, stencils_.data(), p, {volume_.data(), p.size()}, cellSums_.data(), order_.data());   // section 5 (a)
}

void Stepper::finalise() {
  finaliseCellStatistics(grid_, cellSums_.data(), options_.statistics, cells_);   // sections 4, 5 (b)
  evaluateCellStress(*stress_, cells_);                                           // section 6
  viscousCapped_ = capViscousStress(grid_, options_.dt, options_.collision.maxViscousDiffusionNumber, cells_);
  faceGradient(grid_, cells_.pressure.data(), pressureGradient_);                 // section 7a
  faceGradient(grid_, cells_.epsS.data(), epsGradient_);
  viscousCellForces(grid_, cells_.viscousStress.data(), cells_.epsS.data(), options_.collision.wallStress,
                    cells_.viscousForce.data());                                  // section 7b, eq. 28
  collisionFields_.pack(grid_, cells_, pressureGradient_, epsGradient_);
}

void Stepper::finishVerlet(const ParticleArrays& p, const ParticleForcing& forcing) {
  // v(t+dt/2) is recorded here, not in beginStep: between the two a parallel
  // caller (LIGGGHTS' exchange and atom sorting) may renumber the particles.
  ensureCapacity(p.size());
  std::copy(p.velocity.data, p.velocity.data + 3 * p.size(), halfStepVelocity_.begin());
  halfKick(p, forcing, options_.dt);   // Table 2, step 5: u'
}

StepReport Stepper::applyCollisions(const ParticleArrays& p) {
  StepReport report;
  const double* vHalf = halfStepVelocity_.data();   // recorded by finishVerlet()
  const CollisionFields fields = collisionFields_.view();
  const double dt = options_.dt;
  const bool corrected = options_.positionUpdate == PositionUpdate::Corrected;
  for (std::uint32_t i : order_) {
    auto u = mutableVec(p.velocity, i);
    const ParticleCollision c =
        collisionUpdate(grid_, stencils_[i], fields, u, p.mass[i], volume_[i], dt, options_.collision);
    u += c.pressureChange + c.viscousChange;   // eq. 21: u^{n+1} = u' + du_I' + du_II
    report.limitedCorrections += c.limited;
    report.wrongDirection += c.wrongDirection;
    if (corrected) {   // eq. 20 [choice]: r^{n+1} = r^n + dt u^{n+1} = r_drifted + dt (u^{n+1} - v(t+dt/2))
      double* r = p.position.at(i);
      for (int a = 0; a < 3; ++a) r[a] += dt * (u[a] - vHalf[3 * i + a]);
    }
  }
  return report;
}

std::size_t Stepper::applyWalls(const ParticleArrays& p) { return cpm::applyWalls(grid_, options_.walls, p); }

StepReport Stepper::endStep(const ParticleArrays& p, const ParticleForcing& forcing) {
  finishVerlet(p, forcing);
  StepReport report = applyCollisions(p);
  report.wallCollisions = applyWalls(p);
  report.viscousCappedCells = viscousCapped_;
  return report;
}

StepReport Stepper::step(const ParticleArrays& p, const ParticleForcing& forcing) {
  beginStep(p, forcing);
  accumulate(p);
  finalise();
  return endStep(p, forcing);
}

}  // namespace cpm
