// cpm-core: the CPM particle step (see stepper.hpp for the order of phases).
#include "cpm/stepper.hpp"

#include <algorithm>
#include <stdexcept>

#include "cpm/mapping.hpp"

namespace cpm {

Stepper::Stepper(const Grid& grid, const StepperOptions& options, std::size_t particleCapacity)
    : grid_(grid), options_(options), stress_(makeStressModel(options.stressModel, options.stress)),
      cellSums_(kCellSumStride * grid.numCells(), 0.0), cells_(grid.numCells()), cellStart_(grid.numCells() + 1) {
  counted_ = grid_.allCells();
  if (!(options.dt > 0.0)) throw std::invalid_argument("cpm::Stepper: dt must be positive");
  driftWalls_ = impactWalls(options_.walls, options_.wallFriction, false);
  updateWalls_ = impactWalls(options_.walls, options_.wallFriction, true);
  if (options_.wallPacking == WallPacking::Reachable || options_.wallGradient == WallGradient::CentreOfMass) {
    if (!(options_.wallReach >= 0.0) || !(options_.wallReach < 0.5 * grid_.minSpacing()))
      throw std::invalid_argument("cpm::Stepper: the wall reach (particle radius) must be in [0, h/2)");
  }
  if (options_.wallPacking == WallPacking::Reachable) packingFraction_.assign(grid_.numCells(), 0.0);
  pressureGradient_.resize(grid_);
  epsGradient_.resize(grid_);
  if (options_.collision.packing == PackingCorrection::Implicit) {
    implicitPacking_ = std::make_unique<ImplicitPacking>(grid_, options_.implicitPacking);
    stressDerivative_.assign(grid_.numCells(), 0.0);
    particleDensity_.assign(grid_.numCells(), 0.0);
    packingVelocity_.resize(grid_);
  }
  if (options_.dissipation.model != Dissipation::None) decayFactor_.assign(grid_.numCells(), 1.0);
  if (options_.dissipation.pressure != CollisionalPressure::None) collisionalPressure_.assign(grid_.numCells(), 0.0);
  if (options_.dissipation.viscosity != CollisionalViscosity::None) collisionalViscosity_.assign(grid_.numCells(), 0.0);
  reserve(particleCapacity);
}

namespace {
template <class T>
std::size_t bytesOf(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t Stepper::particleBufferBytes() const {
  return bytesOf(homeCell_) + bytesOf(halfStepVelocity_) + bytesOf(order_);
}

std::size_t Stepper::cellBufferBytes() const {
  std::size_t bytes = bytesOf(cellSums_) + bytesOf(cellStart_) + bytesOf(collisionFields_.cell);
  for (const auto* field : {&cells_.epsS, &cells_.solidsVelocity, &cells_.bulkDensity, &cells_.mass, &cells_.count,
                            &cells_.centreOfMass, &cells_.meanVelocity, &cells_.velocityGradient, &cells_.theta, &cells_.fluctuationTheta,
                            &cells_.pressure, &cells_.strainRate, &cells_.viscousCoefficient, &cells_.viscousStress,
                            &cells_.viscousForce})
    bytes += bytesOf(*field);
  bytes += bytesOf(packingFraction_) + bytesOf(stressDerivative_) + bytesOf(particleDensity_) +
           bytesOf(decayFactor_) + bytesOf(collisionalPressure_) + bytesOf(collisionalViscosity_);
  if (implicitPacking_) {
    bytes += implicitPacking_->bytes();
    for (int a = 0; a < 3; ++a) bytes += bytesOf(packingVelocity_.component[a]);
  }
  for (int a = 0; a < 3; ++a)
    bytes += bytesOf(pressureGradient_.component[a]) + bytesOf(epsGradient_.component[a]) +
             bytesOf(collisionFields_.face[a]);
  return bytes;
}

void Stepper::reserve(std::size_t n) {
  homeCell_.reserve(n);
  halfStepVelocity_.reserve(3 * n);
  order_.reserve(n);
}

void Stepper::ensureCapacity(std::size_t n) {
  if (n > homeCell_.capacity()) reserve(n + n / 4);   // headroom for atoms migrating in
  homeCell_.resize(n);
  halfStepVelocity_.resize(3 * n);
  order_.resize(n);
}

// Counting sort of the particles by home cell: the cell sums and the cell
// fields are then visited nearly in memory order.
void Stepper::sortByHomeCell(std::size_t n) {
  std::fill(cellStart_.begin(), cellStart_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) ++cellStart_[homeCell_[i] + 1];
  for (std::size_t c = 0; c < grid_.numCells(); ++c) cellStart_[c + 1] += cellStart_[c];
  for (std::size_t i = 0; i < n; ++i) order_[cellStart_[homeCell_[i]]++] = static_cast<std::uint32_t>(i);
}

std::size_t Stepper::beginStep(const ParticleArrays& p, const ParticleForcing& forcing, bool withWalls) {
  ensureCapacity(p.size());
  return halfKickAndDrift(p, forcing, options_.dt, &grid_, withWalls ? &driftWalls_ : nullptr,
                          &largestDriftSpeedSquared_);   // Table 2, steps 1-2
}

void Stepper::accumulate(const ParticleArrays& p) {
  ensureCapacity(p.size());
  // the home cell is the stencil's (section 4): Grid::cellOf clamps as computeStencil does
  for (std::size_t i = 0; i < p.size(); ++i) homeCell_[i] = static_cast<std::uint32_t>(grid_.cellOf(p.position.at(i)));
  sortByHomeCell(p.size());
  accumulateCellSums(grid_, p, cellSums_.data(), order_.data());   // sections 4, 5 (a)
}

void Stepper::finalise() {
  finaliseCellStatistics(grid_, cellSums_.data(), options_.statistics, cells_);   // sections 4, 5 (b)
  const double* packing = cells_.epsS.data();
  if (options_.wallPacking == WallPacking::Reachable) {   // section 4: what the stress sees at walls
    reachableFraction(grid_, options_.walls, options_.wallReach, cells_.epsS.data(), packingFraction_.data());
    packing = packingFraction_.data();
  }
  evaluateCellStress(*stress_, cells_, packing);                                  // section 6
  if (options_.dissipation.pressure == CollisionalPressure::Kinetic) {   // section 7d (d2), on p_s
    cpm::collisionalPressure(options_.dissipation, cells_, options_.statistics.minParticlesForGradient,
                             collisionalPressure_.data());
    for (std::size_t c = 0; c < grid_.numCells(); ++c) cells_.pressure[c] += collisionalPressure_[c];
  }
  viscousCapped_ = capViscousStress(grid_, options_.dt, options_.collision.maxViscousDiffusionNumber, cells_, &counted_);
  faceGradient(grid_, cells_.pressure.data(), pressureGradient_);                 // section 7a
  faceGradient(grid_, packing, epsGradient_);
  if (options_.wallGradient == WallGradient::CentreOfMass) {   // section 7a: the wall layer's own gradient
    double* eps[3] = {epsGradient_.component[0].data(), epsGradient_.component[1].data(), epsGradient_.component[2].data()};
    double* p[3] = {pressureGradient_.component[0].data(), pressureGradient_.component[1].data(),
                    pressureGradient_.component[2].data()};
    wallLayerGradients(grid_, options_.walls, options_.wallReach, *stress_, packing, cells_.centreOfMass.data(),
                       cells_.count.data(), cells_.theta.data(), options_.statistics.minParticlesForGradient, eps, p);
  }
  const StickLimit stick{cells_.solidsVelocity.data(), cells_.bulkDensity.data(), options_.dt};
  viscousLimitedFaces_ = viscousCellForces(
      grid_, cells_.viscousStress.data(), cells_.epsS.data(), options_.collision.wallStress,
      cells_.viscousForce.data(),
      options_.collision.viscousLimit == ViscousLimit::Stick ? &stick : nullptr, &counted_);   // section 7b, eq. 28
  wallFrictionBounded_ = 0;
  if (options_.wallFriction == WallFriction::Continuum)   // section 9: the walls' Coulomb traction
    wallFrictionBounded_ = wallFrictionForces(grid_, options_.walls, cells_.pressure.data(), cells_.bulkDensity.data(),
                                              cells_.solidsVelocity.data(), options_.dt, cells_.viscousForce.data());
  if (options_.dissipation.pressure == CollisionalPressure::KineticForce) {   // section 7d (d2): -sum p_f S_f
    cpm::collisionalPressure(options_.dissipation, cells_, options_.statistics.minParticlesForGradient,
                             collisionalPressure_.data());
    addPressureForces(grid_, collisionalPressure_.data(), cells_.epsS.data(), cells_.viscousForce.data());
  }
  if (!collisionalViscosity_.empty()) {   // section 7d (d3): the bounded face exchange of the cell means
    cpm::collisionalViscosity(options_.dissipation, cells_, options_.statistics.minParticlesForGradient,
                              collisionalViscosity_.data());
    addViscousExchange(grid_, collisionalViscosity_.data(), cells_, options_.dt, cells_.viscousForce.data());
  }
  if (!decayFactor_.empty())   // section 7d (d1): Haff's decay of each cell's fluctuations over dt
    fluctuationDecayFactors(options_.dissipation, cells_, options_.dt, options_.statistics.minParticlesForGradient,
                            decayFactor_.data());
  const FaceVectorField* pushField = &pressureGradient_;
  if (implicitPacking_) {   // section 7c: the implicit solve's velocity in place of grad p_s
    stressDerivative(*stress_, packing, cells_.theta.data(), grid_.numCells(), stressDerivative_.data());
    for (std::size_t c = 0; c < grid_.numCells(); ++c)
      particleDensity_[c] = cells_.epsS[c] > 0.0 ? cells_.bulkDensity[c] / cells_.epsS[c] : 0.0;
    packingReport_ = implicitPacking_->solve(packing, stressDerivative_.data(), particleDensity_.data(),
                                             cells_.solidsVelocity.data(), options_.dt, packingVelocity_);
    pushField = &packingVelocity_;
  }
  collisionFields_.pack(grid_, cells_, *pushField, epsGradient_, options_.collision.relativeReference);
}

void Stepper::finishVerlet(const ParticleArrays& p, const ParticleForcing& forcing) {
  // v(t+dt/2) is recorded here, not in beginStep: between the two a parallel
  // caller (LIGGGHTS' exchange and atom sorting) may renumber the particles.
  ensureCapacity(p.size());
  recordAndHalfKick(p, forcing, options_.dt, halfStepVelocity_.data());   // Table 2, step 5: u'
}

// The positions are still those of accumulate(), hence the same stencils;
// v(t+dt/2) was recorded by finishVerlet().
StepReport Stepper::applyCollisions(const ParticleArrays& p, bool withWalls) {
  double dissipated = 0.0;
  if (!decayFactor_.empty())   // section 7d (d1), on the velocities and positions the statistics saw
    dissipated = applyDissipation(grid_, options_.dissipation, cells_, decayFactor_.data(), p, homeCell_.data(),
                                  fullStep() ? nullptr : halfStepVelocity_.data());
  const CollisionCounts counts = applyCollisionUpdates(
      grid_, collisionFields_.view(), p, order_.data(), halfStepVelocity_.data(), options_.dt, options_.collision,
      options_.positionUpdate == PositionUpdate::Corrected, withWalls ? &updateWalls_ : nullptr);
  StepReport report;
  report.limitedCorrections = counts.limited;
  report.wrongDirection = counts.wrongDirection;
  report.wallCollisions = counts.wallCollisions;
  report.dissipatedEnergy = dissipated;
  return report;
}

std::size_t Stepper::applyWalls(const ParticleArrays& p) { return cpm::applyWalls(grid_, updateWalls_, p); }

StepReport Stepper::endStep(const ParticleArrays& p) {
  StepReport report = applyCollisions(p, true);
  report.viscousCappedCells = viscousCapped_;
  report.viscousLimitedFaces = viscousLimitedFaces_;
  report.wallFrictionBounded = wallFrictionBounded_;
  report.packingIterations = packingReport_.iterations;
  report.packingResidual = packingReport_.relativeResidual;
  return report;
}

StepReport Stepper::step(const ParticleArrays& p, const ParticleForcing& forcing) {
  beginStep(p, forcing);
  kickBeforeStatistics(p, forcing);   // FullStep: section 5 statistics of u'
  accumulate(p);
  finalise();
  kickAfterStatistics(p, forcing);    // HalfStep
  return endStep(p);
}

}  // namespace cpm
