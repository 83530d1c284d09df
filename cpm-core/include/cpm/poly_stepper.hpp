// cpm-core: one CPM particle step on a PolyMesh (issue 29; docs/cpm-core.md
// "Meshes"), the general path beside Stepper (stepper.hpp), which stays the
// fast path on the uniform grid, bit for bit.
//
// The same phases as Stepper, and the same physics functions where they do
// not depend on the mesh (the integrator, finaliseCell, the stress models,
// the limiter and collision update of section 7a-b, surface walls); the
// mesh-dependent parts are the polyhedral stencil (poly_stencil.hpp), the
// cell sums (poly_statistics.hpp) and the face operators (poly_operators.hpp).
// The packing the stress and the denser-packing test see is the mapped
// volume over the stencil volume W_c (docs/model.md section 4, "Any mesh");
// the mass and momentum the gas and eq. 29 see are over V_c. On a uniform
// mesh a step is Stepper's to round-off (tests PolyStepper.*).
//
// Options the general path does not have yet are refused by name at
// construction (std::invalid_argument): the implicit packing (section 7c),
// the continuum wall friction and the wall layer's own gradient (section
// 9, 7a), ViscousLimit::Stick and the section 7d closures.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "cpm/poly_stencil.hpp"
#include "cpm/stepper.hpp"
#include "cpm/surface_walls.hpp"

namespace cpm {

class PolyStepper {
 public:
  // walls: the surfaces of section 9 (LIGGGHTS' primitives or STL
  // triangles); StepperOptions::walls (the box's) is not used. With
  // WallPacking::Reachable the stencil volumes leave out the band of
  // options.wallReach along them. Keeps a reference to `mesh`.
  PolyStepper(const PolyMesh& mesh, std::vector<SurfaceWall> walls, const StepperOptions& options);

  std::size_t beginStep(const ParticleArrays& particles, const ParticleForcing& forcing, bool withWalls = false);
  // Locates every particle (from its last cell) and adds it to the sums; a
  // particle in no cell adds nothing and is counted (particlesOutside()).
  void accumulate(const ParticleArrays& particles);
  double* cellSums() { return cellSums_.data(); }
  std::size_t cellSumCount() const { return cellSums_.size(); }
  void finalise();
  void finishVerlet(const ParticleArrays& particles, const ParticleForcing& forcing);
  void kickBeforeStatistics(const ParticleArrays& p, const ParticleForcing& f) { if (fullStep()) finishVerlet(p, f); }
  void kickAfterStatistics(const ParticleArrays& p, const ParticleForcing& f) { if (!fullStep()) finishVerlet(p, f); }
  StepReport endStep(const ParticleArrays& particles);
  // All phases, as fix cpm calls them: the walls right after the drift
  // (beginStep with walls), then again after the collision update.
  StepReport step(const ParticleArrays& particles, const ParticleForcing& forcing);

  const PolyStencilMesh& stencils() const { return stencils_; }
  const StepperOptions& options() const { return options_; }
  const CellFields& cells() const { return cells_; }
  // The packing of section 6: mapped volume over W_c (valid after finalise()).
  const std::vector<double>& packing() const { return packing_; }
  const std::vector<double>& stencilVolumes() const { return stencilVolume_; }
  // The largest particle speed of the last beginStep's drift [m/s]
  double largestDriftSpeed() const { return std::sqrt(largestDriftSpeedSquared_); }
  // Particles in no cell at the last accumulate(), and the first of them.
  std::size_t particlesOutside() const { return outside_; }
  std::size_t firstOutside() const { return firstOutside_; }

 private:
  bool fullStep() const { return options_.statisticsVelocity == StatisticsVelocity::FullStep; }

  const PolyMesh& mesh_;
  PolyStencilMesh stencils_;
  std::vector<SurfaceWall> walls_;
  StepperOptions options_;
  std::unique_ptr<StressModel> stress_;
  std::vector<double> stencilVolume_, edges_, inverseSquares_, linearWeights_;
  std::vector<double> cellSums_, packing_;
  CellFields cells_;
  // section 7a on the faces (along each face's normal), their cell
  // reconstructions (the stencil's fallback), and the packed cell fields
  std::vector<double> pressureGradient_, epsGradient_, pressureCells_, epsCells_, collisionCells_;
  std::vector<std::int32_t> homeCell_;
  std::vector<PolyStencilKey> stencilKeys_;   // accumulate()'s stencils, for endStep()
  std::vector<double> halfStepVelocity_;
  std::size_t outside_ = 0, firstOutside_ = 0;
  std::size_t viscousCapped_ = 0;
  double largestDriftSpeedSquared_ = 0.0;
};

}  // namespace cpm
