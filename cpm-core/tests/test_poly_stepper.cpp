// One CPM step on a PolyMesh (poly_stepper.hpp; issue 29): Stepper's step on
// a uniform mesh, particles that never leave an O-grid cylinder, and the
// options the general path does not have yet refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "cpm/poly_stepper.hpp"
#include "poly_mesh_fixtures.hpp"
#include "test_helpers.hpp"

namespace cpm {
namespace {

// Table 3's cells on a 3 x 5 x 6 block: a Grid, the same mesh as a PolyMesh,
// and the box's six walls as planes
const double kH[3] = {0.005, 0.01, 0.01};
Grid blockGrid() { return Grid({0.0, 0.0, 0.0}, {3 * kH[0], 5 * kH[1], 6 * kH[2]}, {3, 5, 6}); }
PolyMeshData blockMesh() {
  return test::hexMesh(3, 5, 6, [](double i, double j, double k) { return Vec3(kH[0] * i, kH[1] * j, kH[2] * k); });
}
std::vector<SurfaceWall> boxPlanes(const Grid& grid) {
  std::vector<SurfaceWall> planes;
  for (int a = 0; a < 3; ++a) {
    const std::string name = std::string(1, "xyz"[a]) + "plane";
    planes.push_back(primitiveWall(name, {grid.lo(a)}, true));
    planes.push_back(primitiveWall(name, {grid.hi(a)}, false));
  }
  return planes;
}

// A dense lower half (eps_s about 0.55) moving at random, some 0.1 m/s
test::Particles denseBed(const Grid& grid, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 0.1);
  test::Particles p;
  const double r = 0.5 * test::kDiameter;
  for (int i = 0; i < n; ++i)
    p.add(test::uniformPoint(rng, Vec3(r, r, r), Vec3(grid.hi(0) - r, grid.hi(1) - r, 0.5 * grid.hi(2))),
          Vec3(g(rng), g(rng), g(rng)));
  return p;
}

TEST(PolyStepper, StepsOnAUniformMeshAreTheSteppersToRoundOff) {
  const Grid grid = blockGrid();
  const PolyMesh mesh(blockMesh());
  for (const char* model : {"ss", "lun"}) {
    StepperOptions options;
    options.stressModel = model;
    Stepper onGrid(grid, options);
    PolyStepper onMesh(mesh, boxPlanes(grid), options);
    test::Particles a = denseBed(grid, 2600, 31), b = a;
    ParticleForcing forcing;
    forcing.gravity = Vec3(0.0, 0.0, -9.81);
    double worstPosition = 0.0, worstVelocity = 0.0;
    for (int step = 0; step < 10; ++step) {
      // fix cpm's order: the walls after the drift and after the collision update
      onGrid.beginStep(a.view(), forcing, true);
      onGrid.kickBeforeStatistics(a.view(), forcing);
      onGrid.accumulate(a.view());
      onGrid.finalise();
      onGrid.kickAfterStatistics(a.view(), forcing);
      const StepReport ra = onGrid.endStep(a.view());
      const StepReport rb = onMesh.step(b.view(), forcing);
      EXPECT_EQ(onMesh.particlesOutside(), 0u);
      if (step == 0) {
        EXPECT_EQ(ra.wallCollisions, rb.wallCollisions) << model;
        EXPECT_GT(ra.limitedCorrections, 100u) << model;   // the limiter acts: a test of section 7a
        for (std::size_t c = 0; c < grid.numCells(); ++c) {
          EXPECT_NEAR(onMesh.packing()[c], onGrid.cells().epsS[c], 1e-12);
          EXPECT_NEAR(onMesh.cells().pressure[c], onGrid.cells().pressure[c], 1e-9 * (1.0 + onGrid.cells().pressure[c]));
        }
      }
      for (std::size_t i = 0; i < a.size(); ++i) {
        worstPosition = std::max(worstPosition, (a.position(i) - b.position(i)).norm());
        worstVelocity = std::max(worstVelocity, (a.velocity(i) - b.velocity(i)).norm());
      }
    }
    EXPECT_LT(worstPosition, 1e-12) << model;   // m, over 10 steps
    EXPECT_LT(worstVelocity, 1e-9) << model;    // m/s
  }
}

TEST(PolyStepper, ParticlesNeverLeaveAnOGridCylinder) {
  // A closed can on the O-grid, its walls LIGGGHTS' primitives: 200 steps
  // of a dense, agitated bed under gravity, and every particle stays in a
  // cell and a radius clear of the cylinder, floor and ceiling.
  const double R = 0.03, H = 0.04, r = 0.5 * test::kDiameter;
  const PolyMesh mesh(test::oGridCylinder(6, 4, 5, R, H));
  const std::vector<SurfaceWall> walls = {primitiveWall("zcylinder", {R, 0.0, 0.0}), primitiveWall("zplane", {0.0}, true),
                                          primitiveWall("zplane", {H}, false)};
  StepperOptions options;
  PolyStepper stepper(mesh, walls, options);
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 0.5);
  test::Particles p;
  while (p.size() < 3000) {
    const Vec3 x((R - r) * u(rng), (R - r) * u(rng), r + (0.5 * H - r) * (1.0 + u(rng)) * 0.5);
    if (x.head<2>().norm() <= R - r) p.add(x, Vec3(g(rng), g(rng), g(rng)));
  }
  ParticleForcing forcing;
  forcing.gravity = Vec3(0.0, 0.0, -9.81);
  std::size_t impacts = 0;
  for (int step = 0; step < 200; ++step) {
    impacts += stepper.step(p.view(), forcing).wallCollisions;
    ASSERT_EQ(stepper.particlesOutside(), 0u) << step;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 x = p.position(i);
      ASSERT_LE(x.head<2>().norm(), R - r + 1e-12) << step;
      ASSERT_GE(x[2], r - 1e-12);
      ASSERT_LE(x[2], H - r + 1e-12);
      ASSERT_TRUE(p.velocity(i).allFinite());
    }
  }
  EXPECT_GT(impacts, 100u);   // 175 measured: the walls are met
  double densest = 0.0;
  for (double e : stepper.packing()) densest = std::max(densest, e);
  EXPECT_GT(densest, 0.3);   // a bed, not a gas
  EXPECT_LT(densest, 0.75);  // the stress holds it (eps_max 0.64 plus the limiter's overshoot)
}

TEST(PolyStepper, OptionsNotYetOnAGeneralMeshAreRefusedByName) {
  const PolyMesh mesh(blockMesh());
  StepperOptions options;
  options.collision.packing = PackingCorrection::Implicit;
  try {
    PolyStepper stepper(mesh, {}, options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("implicit packing"), std::string::npos) << e.what();
  }
  const auto refusal = [&](const StepperOptions& o) {
    try {
      PolyStepper stepper(mesh, {}, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  struct Case { const char* names; std::function<void(StepperOptions&)> set; };
  const std::vector<Case> cases = {
      {"viscous limit 'stick'", [](StepperOptions& o) { o.collision.viscousLimit = ViscousLimit::Stick; }},
      {"continuum wall friction", [](StepperOptions& o) { o.wallFriction = WallFriction::Continuum; }},
      {"wall layer's own gradient", [](StepperOptions& o) { o.wallGradient = WallGradient::CentreOfMass; }},
      {"collisional dissipation closures", [](StepperOptions& o) { o.dissipation.model = Dissipation::Collisional; }},
      {"collisional dissipation closures", [](StepperOptions& o) { o.dissipation.pressure = CollisionalPressure::Kinetic; }},
      {"collisional dissipation closures", [](StepperOptions& o) { o.dissipation.viscosity = CollisionalViscosity::Kinetic; }},
  };
  for (const Case& k : cases) {
    StepperOptions o;
    k.set(o);
    EXPECT_NE(refusal(o).find(k.names), std::string::npos) << refusal(o);
  }
}

}  // namespace
}  // namespace cpm
