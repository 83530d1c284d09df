// cpm-core: one CPM particle step on a PolyMesh (poly_stepper.hpp).
#include "cpm/poly_stepper.hpp"

#include <stdexcept>
#include <string>

#include "cpm/integrator.hpp"
#include "cpm/mapping.hpp"
#include "cpm/poly_operators.hpp"
#include "cpm/poly_statistics.hpp"

namespace cpm {

namespace {

// The options of StepperOptions the general path does not have yet.
void refuseUnsupported(const StepperOptions& o) {
  const auto refuse = [](const std::string& what) {
    throw std::invalid_argument("cpm::PolyStepper: " + what + " is not available on a general mesh yet (issue 29)");
  };
  if (o.collision.packing == PackingCorrection::Implicit) refuse("the implicit packing correction (section 7c)");
  if (o.collision.viscousLimit == ViscousLimit::Stick) refuse("the viscous limit 'stick' (section 7b)");
  if (o.wallFriction == WallFriction::Continuum) refuse("the continuum wall friction (section 9)");
  if (o.wallGradient == WallGradient::CentreOfMass) refuse("the wall layer's own gradient (section 7a)");
  if (o.dissipation.model != Dissipation::None || o.dissipation.pressure != CollisionalPressure::None ||
      o.dissipation.viscosity != CollisionalViscosity::None)
    refuse("the collisional dissipation closures (section 7d)");
}

}  // namespace

PolyStepper::PolyStepper(const PolyMesh& mesh, std::vector<SurfaceWall> walls, const StepperOptions& options)
    : mesh_(mesh), stencils_(mesh), walls_(std::move(walls)), options_(options),
      stress_(makeStressModel(options.stressModel, options.stress)),
      cellSums_(kCellSumStride * mesh.numCells(), 0.0), cells_(mesh.numCells()) {
  if (!(options.dt > 0.0)) throw std::invalid_argument("cpm::PolyStepper: dt must be positive");
  refuseUnsupported(options_);
  // W_c (docs/model.md section 4, "Any mesh"): over the whole mesh (the
  // Grid's fold), or less the walls' band (its wall_fraction reachable)
  const bool reachable = options_.wallPacking == WallPacking::Reachable;
  stencilVolume_ = cpm::stencilVolumes(stencils_, reachable ? walls_ : std::vector<SurfaceWall>{},
                                       reachable ? options_.wallReach : 0.0);
  edges_ = polyCellEdges(stencils_);
  linearWeights_ = linearWeights(mesh_);
  inverseSquares_.resize(mesh_.numCells());
  for (std::size_t c = 0; c < mesh_.numCells(); ++c) {   // sum_a 1/h_a^2 of the viscous cap (section 7b)
    double sum = 0.0;
    if (stencils_.isHexahedron(c)) {
      for (int d = 0; d < 3; ++d) {
        const auto& pair = stencils_.oppositeFaces(c, d);
        sum += 1.0 / (mesh_.faceCentre(pair[1]) - mesh_.faceCentre(pair[0])).squaredNorm();
      }
    } else {
      sum = 3.0 / (edges_[c] * edges_[c]);
    }
    inverseSquares_[c] = sum;
  }
  pressureGradient_.assign(mesh_.numFaces(), 0.0);
  epsGradient_.assign(mesh_.numFaces(), 0.0);
  pressureCells_.assign(3 * mesh_.numCells(), 0.0);
  epsCells_.assign(3 * mesh_.numCells(), 0.0);
  collisionCells_.assign(kCollisionCellStride * mesh_.numCells(), 0.0);
}

std::size_t PolyStepper::beginStep(const ParticleArrays& p, const ParticleForcing& forcing, bool withWalls) {
  halfKickAndDrift(p, forcing, options_.dt, nullptr, nullptr, &largestDriftSpeedSquared_);   // Table 2, steps 1-2
  if (!withWalls) return 0;
  std::size_t impacts = 0;   // section 9, right after the drift
  for (std::size_t i = 0; i < p.size(); ++i)
    impacts += applySurfaceWallsToParticle(walls_, p.position.at(i), p.velocity.at(i), p.radius[i]);
  return impacts;
}

void PolyStepper::accumulate(const ParticleArrays& p) {
  homeCell_.resize(p.size(), -1);
  stencilKeys_.resize(p.size());
  outside_ = accumulatePolyCellSums(stencils_, p, cellSums_.data(), homeCell_.data(), stencilKeys_.data());   // sections 4, 5 (a)
  firstOutside_ = 0;
  if (outside_ > 0)
    while (homeCell_[firstOutside_] >= 0) ++firstOutside_;
}

void PolyStepper::finalise() {
  finalisePolyCellStatistics(stencils_, cellSums_.data(), edges_, stencilVolume_, options_.statistics, cells_,
                             packing_);                                            // sections 4, 5 (b)
  evaluateCellStress(*stress_, cells_, packing_.data());                          // section 6
  viscousCapped_ = 0;
  const double maxNumber = options_.collision.maxViscousDiffusionNumber;
  if (maxNumber > 0.0)   // section 7b [choice]: nu dt sum 1/h^2 <= maxViscousDiffusionNumber, per cell
    for (std::size_t c = 0; c < mesh_.numCells(); ++c)
      viscousCapped_ += capCellViscousStress(cells_, c, maxNumber / (options_.dt * inverseSquares_[c]) * cells_.bulkDensity[c]);
  polyFaceNormalGradient(mesh_, cells_.pressure.data(), pressureGradient_.data());   // section 7a
  polyFaceNormalGradient(mesh_, packing_.data(), epsGradient_.data());
  stencils_.reconstruct(pressureGradient_.data(), pressureCells_.data());
  stencils_.reconstruct(epsGradient_.data(), epsCells_.data());
  polyViscousCellForces(mesh_, linearWeights_, cells_.viscousStress.data(), cells_.epsS.data(),
                        options_.collision.wallStress, cells_.viscousForce.data());   // section 7b, eq. 28
  for (std::size_t c = 0; c < mesh_.numCells(); ++c)
    packCollisionCell(cells_, c, 1.0 / mesh_.cellVolume(c), options_.collision.relativeReference,
                      &collisionCells_[kCollisionCellStride * c]);
}

void PolyStepper::finishVerlet(const ParticleArrays& p, const ParticleForcing& forcing) {
  halfStepVelocity_.resize(3 * p.size());
  recordAndHalfKick(p, forcing, options_.dt, halfStepVelocity_.data());   // Table 2, step 5: u'
}

StepReport PolyStepper::endStep(const ParticleArrays& p) {
  StepReport report;
  const bool corrected = options_.positionUpdate == PositionUpdate::Corrected;
  PolyStencil s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (homeCell_[i] < 0) continue;   // in no cell: accumulate() counted it; nothing to interpolate
    double* r = p.position.at(i);
    stencils_.stencilFromKey(static_cast<std::size_t>(homeCell_[i]), r, stencilKeys_[i], s);   // the positions of accumulate()
    double atParticle[kCollisionCellStride];
    polyInterpolate<kCollisionCellStride>(s, collisionCells_.data(), atParticle);
    Vec3 gradP = Vec3::Zero(), gradEps = Vec3::Zero();
    if (options_.collision.pressurePart) {
      gradP = stencils_.faceVector(s, pressureGradient_.data(), pressureCells_.data());
      gradEps = stencils_.faceVector(s, epsGradient_.data(), epsCells_.data());
    }
    auto u = mutableVec(p.velocity, i);
    const ParticleCollision c = collisionFromInterpolated(atParticle, gradP, gradEps, u, p.mass[i],
                                                          sphereVolume(p.radius[i]), options_.dt, options_.collision);
    u += c.pressureChange + c.viscousChange;   // eq. 21
    report.limitedCorrections += c.limited;
    report.wrongDirection += c.wrongDirection;
    if (corrected)   // eq. 20 [choice]
      for (int a = 0; a < 3; ++a) r[a] += options_.dt * (u[a] - halfStepVelocity_[3 * i + a]);
    report.wallCollisions += applySurfaceWallsToParticle(walls_, r, p.velocity.at(i), p.radius[i]);   // section 9
  }
  report.viscousCappedCells = viscousCapped_;
  return report;
}

StepReport PolyStepper::step(const ParticleArrays& p, const ParticleForcing& forcing) {
  // the walls right after the drift, as fix cpm steps: a particle past a
  // wall is in no cell of the mesh (the Grid clamps it into its wall cell)
  beginStep(p, forcing, true);
  kickBeforeStatistics(p, forcing);
  accumulate(p);
  finalise();
  kickAfterStatistics(p, forcing);
  return endStep(p);
}

}  // namespace cpm
