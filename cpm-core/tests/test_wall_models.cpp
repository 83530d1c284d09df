// The wall and reference-velocity choices of issue 22 (docs/model.md
// sections 4, 7a and 9): the reachable wall-cell fraction, the mass-weighted
// du_rel reference and the continuum (Coulomb) wall friction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_helpers.hpp"

namespace cpm {
namespace {

// Mapped eps_s of uniformly spread centres in [r, L - r] across the depth
// (x) of the Table 3 grid, averaged over y and z, per x layer.
std::array<double, 3> depthProfile(WallPacking packing) {
  const Grid g = test::table3Grid();
  const double r = 0.5 * test::kDiameter;
  std::mt19937_64 rng(22);
  test::Particles p;
  for (int i = 0; i < 400000; ++i)
    p.add(test::uniformPoint(rng, Vec3(r, r, r), Vec3(0.015 - r, 0.15 - r, 0.45 - r)), Vec3::Zero());
  std::vector<double> sums(kCellSumStride * g.numCells());
  accumulateCellSums(g, p.view(), sums.data(), nullptr);
  CellFields cells(g.numCells());
  finaliseCellStatistics(g, sums.data(), StatisticsOptions{}, cells);
  std::vector<double> eps = cells.epsS;
  if (packing == WallPacking::Reachable) reachableFraction(g, WallSet{}, r, cells.epsS.data(), eps.data());
  std::array<double, 3> layer{};
  int count = 0;
  for (int k = 1; k < g.cells(2) - 1; ++k)   // away from the floor, the top and the side walls
    for (int j = 1; j < g.cells(1) - 1; ++j, ++count)
      for (int i = 0; i < 3; ++i) layer[i] += eps[g.index(i, j, k)];
  for (double& v : layer) v /= count;
  return layer;
}

TEST(WallPacking, UniformCentresMapToAUniformReachableFraction) {
  const std::array<double, 3> layer = depthProfile(WallPacking::Reachable);
  EXPECT_NEAR(layer[0] / layer[1], 1.0, 0.01);
  EXPECT_NEAR(layer[2] / layer[1], 1.0, 0.01);
}

TEST(WallPacking, TheFoldReadsWallCellsAtOneMinusROverH) {
  // the artefact the reachable fraction removes: 1 - r/h = 0.75 on 5 mm cells
  const std::array<double, 3> layer = depthProfile(WallPacking::Fold);
  EXPECT_NEAR(layer[0] / layer[1], 0.75, 0.01);
  EXPECT_NEAR(layer[2] / layer[1], 0.75, 0.01);
}

TEST(WallPacking, OnlyEnabledWallsAndBothSidesOfAOneCellAxis) {
  const Grid g({0, 0, 0}, {0.01, 0.03, 0.01}, {1, 3, 1});
  WallSet walls{};
  walls[3].enabled = false;   // yhi is a rank's window edge, not a wall
  const std::vector<double> eps(3, 0.5);
  std::vector<double> out(3);
  reachableFraction(g, walls, 1e-3, eps.data(), out.data());
  const double x = 1.0 - 2e-3 / 0.01, z = x;   // one cell between two walls along x and z
  EXPECT_NEAR(out[0], 0.5 / (x * z * (1.0 - 0.1)), 1e-14);
  EXPECT_NEAR(out[1], 0.5 / (x * z), 1e-14);
  EXPECT_NEAR(out[2], 0.5 / (x * z), 1e-14);   // no wall at yhi
}

// A particle on the face between a dense cell (mass 1, at rest) and a
// nearly empty one (mass 0.01 moving at -1 m/s along z).
CollisionFieldStorage twoCellFields(const Grid& g, RelativeReference reference) {
  CellFields cells(g.numCells());
  cells.epsS = {0.6, 0.006};
  cells.bulkDensity = {1.0, 0.01};
  cells.solidsVelocity = {0, 0, 0, 0, 0, -1.0};
  FaceVectorField none;
  none.resize(g);
  CollisionFieldStorage packed;
  packed.pack(g, cells, none, none, reference);
  return packed;
}

TEST(RelativeReference, MassWeightedIsTheMappedMomentumOverTheMappedMass) {
  const Grid g({0, 0, 0}, {0.01, 0.01, 0.02}, {1, 1, 2});
  const double r[3] = {0.005, 0.005, 0.01};   // halfway between the two centres
  const ParticleStencil s = computeStencil(g, r);
  for (RelativeReference ref : {RelativeReference::Geometric, RelativeReference::MassWeighted}) {
    const CollisionFieldStorage packed = twoCellFields(g, ref);
    double at[kCollisionCellStride];
    interpolateFixed<kCollisionCellStride>(g, s, packed.view().cell, at);
    const double uz = ref == RelativeReference::MassWeighted ? at[3] / at[7] : at[3];
    const double expected = ref == RelativeReference::MassWeighted ? 0.5 * 0.01 * -1.0 / (0.5 * 1.01) : -0.5;
    EXPECT_NEAR(uz, expected, 1e-14);
  }
}

TEST(RelativeReference, AParticleMovingWithTheDenseRoofIsNotKickedIntoTheBubble) {
  // Lead 4 of issue 22: a bubble (cell 0, nearly empty, its few particles
  // raining down at 1 m/s) under its dense roof (cell 1, rising at
  // 0.12 m/s), a roof particle on the face between them rising at 0.1 m/s.
  // Against the geometric mean (-0.44 m/s) it seems to approach the denser
  // roof and is kicked down into the bubble; against the mass-weighted
  // mean (0.109 m/s) it moves with the roof, away from it, and is left alone.
  const Grid g({0, 0, 0}, {0.01, 0.01, 0.02}, {1, 1, 2});
  CellFields cells(g.numCells());
  cells.epsS = {0.006, 0.6};
  cells.bulkDensity = {0.01, 1.0};
  cells.solidsVelocity = {0, 0, -1.0, 0, 0, 0.12};
  FaceVectorField gradP, gradEps;
  gradP.resize(g);
  gradEps.resize(g);
  faceGradient(g, cells.epsS.data(), gradEps);
  std::vector<double> p = {0.0, 1000.0};
  faceGradient(g, p.data(), gradP);
  const double r[3] = {0.005, 0.005, 0.01};
  const ParticleStencil s = computeStencil(g, r);
  const double volume = sphereVolume(1.25e-3), mass = 2526.0 * volume;
  CollisionOptions options;
  options.viscousPart = false;
  ParticleCollision result[2];
  for (int k = 0; k < 2; ++k) {
    options.relativeReference = k == 0 ? RelativeReference::Geometric : RelativeReference::MassWeighted;
    CollisionFieldStorage packed;
    packed.pack(g, cells, gradP, gradEps, options.relativeReference);
    result[k] = collisionUpdate(g, s, packed.view(), Vec3(0, 0, 0.1), mass, volume, 2e-4, options);
  }
  EXPECT_FALSE(result[0].wrongDirection);
  EXPECT_LT(result[0].pressureChange[2], -0.01);   // kicked down, into the bubble
  EXPECT_TRUE(result[1].wrongDirection);
  EXPECT_EQ(result[1].pressureChange, Vec3::Zero());
}

TEST(WallFriction, NamesAndImpactWalls) {
  EXPECT_EQ(wallFrictionFromName("continuum"), WallFriction::Continuum);
  EXPECT_EQ(wallFrictionFromName("impulse"), WallFriction::Impulse);
  EXPECT_THROW(wallFrictionFromName("coulomb"), std::invalid_argument);
  const WallSet walls{};
  EXPECT_EQ(wallFrictionFromName("approach"), WallFriction::Approach);
  for (bool after : {false, true}) {
    for (const auto& w : impactWalls(walls, WallFriction::Continuum, after)) {
      EXPECT_EQ(w.friction, 0.0);
      EXPECT_EQ(w.restitution, 0.97);
    }
    for (const auto& w : impactWalls(walls, WallFriction::Impulse, after)) EXPECT_EQ(w.friction, 0.35);
    for (const auto& w : impactWalls(walls, WallFriction::Approach, after)) EXPECT_EQ(w.friction, after ? 0.0 : 0.35);
  }
}

// One column of cells along z against the xlo wall of a one-cell-deep grid
// (x walls disabled except xlo): the wall layer slides down along z.
struct SlidingLayer {
  Grid g{{0, 0, 0}, {0.01, 0.01, 0.03}, {1, 1, 3}};
  WallSet walls{};
  std::vector<double> pressure{200.0, 200.0, 0.0}, bulk{1500.0, 1500.0, 1500.0}, velocity{0, 0, -0.2, 0, 0, -0.2, 0, 0, -0.2};
  SlidingLayer() {
    for (auto& w : walls) w.enabled = false;
    walls[0].enabled = true;   // xlo
  }
};

TEST(WallFriction, ABlockSlidingAlongAWallDeceleratesAtMuTimesItsNormalLoad) {
  SlidingLayer s;
  std::vector<double> force(9, 0.0);
  const double dt = 2e-4;
  const std::size_t bounded =
      wallFrictionForces(s.g, s.walls, s.pressure.data(), s.bulk.data(), s.velocity.data(), dt, force.data());
  EXPECT_EQ(bounded, 0u);
  const double load = 200.0 * s.g.faceArea(0);   // p_s A on the wall face
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(force[3 * c + 2], 0.35 * load, 1e-12);   // against the slip (down): up
    EXPECT_EQ(force[3 * c + 0], 0.0);   // nothing along the normal
    EXPECT_EQ(force[3 * c + 1], 0.0);
    const double mass = 1500.0 * s.g.cellVolume();
    EXPECT_NEAR(force[3 * c + 2] / mass, 0.35 * 200.0 / (1500.0 * 0.01), 1e-9);   // mu_w p_s / (rho eps_s h)
  }
  EXPECT_EQ(force[8], 0.0);   // no contact stress, no friction
}

TEST(WallFriction, NeverReversesTheSlipInAStep) {
  SlidingLayer s;
  s.velocity = {0, 0, -1e-4, 0, 0, -1e-4, 0, 0, -1e-4};   // nearly stuck
  std::vector<double> force(9, 0.0);
  const double dt = 2e-4;
  const std::size_t bounded =
      wallFrictionForces(s.g, s.walls, s.pressure.data(), s.bulk.data(), s.velocity.data(), dt, force.data());
  EXPECT_EQ(bounded, 2u);
  const double mass = 1500.0 * s.g.cellVolume();
  EXPECT_NEAR(-1e-4 + dt * force[2] / mass, 0.0, 1e-16);   // stops, does not turn
}

TEST(WallFriction, ContinuumImpactsRemoveNoTangentialVelocity) {
  // a particle pressed on the zlo wall at every step (the jittering wall layer)
  const Grid g = test::table3Grid();
  const WallSet impulse = impactWalls(WallSet{}, WallFriction::Impulse, true);
  const WallSet continuum = impactWalls(WallSet{}, WallFriction::Continuum, false);
  double r1[3] = {0.0075, 0.05, 1.0e-3}, v1[3] = {0.0, 0.1, -0.01};
  double r2[3] = {0.0075, 0.05, 1.0e-3}, v2[3] = {0.0, 0.1, -0.01};
  EXPECT_EQ(applyWallsToParticle(g, impulse, r1, v1, 1.25e-3), 1);
  EXPECT_EQ(applyWallsToParticle(g, continuum, r2, v2, 1.25e-3), 1);
  EXPECT_LT(v1[1], 0.1);              // eq. 32 slows it
  EXPECT_EQ(v2[1], 0.1);              // the traction does, not the impact
  EXPECT_NEAR(v2[2], 0.97 * 0.01, 1e-15);
}

TEST(WallFriction, StepperAppliesTheTractionThroughTheViscousCellForce) {
  // A dense layer one cell deep between the walls xlo and xhi (the only
  // walls enabled), sliding down at 0.1 m/s in a dry box without gravity:
  // with continuum friction its mean velocity changes in one step by
  // dt sum_c 2 mu_w p_s,c A_x / M (two rubbing faces per cell); the same
  // stepper with mu_w = 0 leaves it alone. The velocities are uniform, so
  // grad u_s = 0 and the viscous stress adds nothing.
  const Grid g({0, 0, 0}, {0.01, 0.04, 0.04}, {1, 4, 4});
  const double r = 1.25e-3;
  // a square lattice of 34 x 34 columns over y-z (uniform mapped eps_s of
  // 0.59 in every cell, folds included), random depths in [r, h - r]
  const int m = 34;
  auto run = [&](double mu) {
    test::Particles p;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> depth(r, 0.01 - r);
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) p.add(Vec3(depth(rng), (a + 0.5) * 0.04 / m, (b + 0.5) * 0.04 / m), Vec3(0, 0, -0.1));
    StepperOptions o;
    o.wallFriction = WallFriction::Continuum;
    o.collision.pressurePart = false;
    for (auto& w : o.walls) {
      w.friction = mu;
      w.enabled = false;
    }
    o.walls[0].enabled = o.walls[1].enabled = true;
    Stepper stepper(g, o);
    ParticleForcing none;
    none.gravity = Vec3::Zero();
    stepper.step(p.view(), none);
    double momentum = 0.0, mass = 0.0, load = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      momentum += p.mass[i] * p.v[3 * i + 2];
      mass += p.mass[i];
    }
    for (std::size_t c = 0; c < g.numCells(); ++c) load += stepper.cells().pressure[c] * g.faceArea(0);
    return std::array<double, 3>{momentum / mass, mass, load};
  };
  const auto frictionless = run(0.0);
  const auto rubbing = run(0.35);
  EXPECT_NEAR(frictionless[0], -0.1, 1e-14);
  ASSERT_GT(rubbing[2], 0.0);   // dense enough to press on the walls
  const double expected = 2e-4 * 0.35 * 2.0 * rubbing[2] / rubbing[1];
  EXPECT_GT(expected, 1e-7);
  EXPECT_NEAR(rubbing[0] - frictionless[0], expected, 1e-6 * expected);
}

// WallGradient::CentreOfMass (docs/model.md section 7a): the face
// gradients on the floor and the ceiling of a 1 x 1 x 4 column of 10 mm
// cells, its bottom and top cells filled with centres whose density is
// linear in z with slope beta over the reachable span (beta = 0: uniform).
struct WallLayer {
  Grid grid{{0, 0, 0}, {0.01, 0.01, 0.04}, {1, 1, 4}};
  CellFields cells{4};
  std::vector<double> epsGradient[3], pressureGradient[3];
  explicit WallLayer(double beta, int perCell = 200000) {
    const double r = 0.5 * test::kDiameter, h = 0.01, span = h - r;
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    test::Particles p;
    for (int i = 0; i < perCell; ++i) {
      // rejection sampling of 1 + beta (s - 1/2) on s in [0, 1] (s = 0 at the wall)
      double s;
      do s = u(rng); while (u(rng) * (1.0 + std::abs(beta) / 2.0) > 1.0 + beta * (s - 0.5));
      const double x = r + u(rng) * (h - 2 * r), y = r + u(rng) * (h - 2 * r);
      p.add(Vec3(x, y, r + s * span), Vec3::Zero());             // floor layer, s from the floor
      p.add(Vec3(x, y, 0.04 - r - s * span), Vec3::Zero());      // ceiling layer, s from the ceiling
    }
    std::vector<double> sums(kCellSumStride * grid.numCells());
    accumulateCellSums(grid, p.view(), sums.data(), nullptr);
    finaliseCellStatistics(grid, sums.data(), StatisticsOptions{}, cells);
    double* eps[3];
    double* pres[3];
    for (int a = 0; a < 3; ++a) {
      epsGradient[a].assign(grid.numFaces(a), 0.0);
      pressureGradient[a].assign(grid.numFaces(a), 0.0);
      eps[a] = epsGradient[a].data();
      pres[a] = pressureGradient[a].data();
    }
    const auto model = makeStressModel("ss");
    wallLayerGradients(grid, WallSet{}, r, *model, cells.epsS.data(), cells.centreOfMass.data(), cells.count.data(),
                       cells.theta.data(), 4, eps, pres);
  }
  double floorGradient() const { return epsGradient[2][grid.faceIndex(2, 0, 0, 0)]; }
  double ceilingGradient() const { return epsGradient[2][grid.faceIndex(2, 0, 0, 4)]; }
  double slope(double beta, int layer) const {   // d eps / dz of the sampled profile
    return cells.epsS[grid.index(0, 0, layer)] * beta / (0.01 - 0.5 * test::kDiameter);
  }
};

TEST(WallGradient, AUniformPackingShowsNoWallGradient) {
  const WallLayer layer(0.0);
  const double scale = std::abs(layer.slope(1.0, 0));   // the gradient of beta = 1
  EXPECT_LT(std::abs(layer.floorGradient()), 0.02 * scale);
  EXPECT_LT(std::abs(layer.ceilingGradient()), 0.02 * scale);
}

TEST(WallGradient, ALayerCrowdingAgainstAWallShowsItsGradientAtThatWall) {
  const WallLayer layer(-1.0);   // denser towards each wall
  EXPECT_NEAR(layer.floorGradient(), layer.slope(-1.0, 0), 0.05 * std::abs(layer.slope(-1.0, 0)));
  EXPECT_NEAR(layer.ceilingGradient(), -layer.slope(-1.0, 3), 0.05 * std::abs(layer.slope(-1.0, 3)));
  // the solids pressure rises towards the wall: d p_s / dz < 0 at the floor, > 0 at the ceiling
  EXPECT_LE(layer.pressureGradient[2][layer.grid.faceIndex(2, 0, 0, 0)], 0.0);
  EXPECT_GE(layer.pressureGradient[2][layer.grid.faceIndex(2, 0, 0, 4)], 0.0);
}

TEST(WallGradient, AParticleFallingIntoAPileOnTheFloorIsPushedBack) {
  // a dense pile in the bottom half of the floor cells, falling slowly: the
  // fold maps it wholly to the floor cells, so zero-gradient walls push it
  // only through the gradient of the face above; with the centre-of-mass
  // gradient it meets the packing pressure at the floor itself
  const Grid g({0, 0, 0}, {0.03, 0.03, 0.06}, {3, 3, 6});
  std::mt19937_64 rng(5);
  const auto pile = [&] {
    test::Particles p;
    const double r = 0.5 * test::kDiameter;
    for (int i = 0; i < 9 * 120; ++i)   // eps_s about 0.6 in the floor cells, all of it below 5 mm
      p.add(test::uniformPoint(rng, Vec3(r, r, r), Vec3(0.03 - r, 0.03 - r, 0.005)), Vec3(0, 0, -0.05));
    return p;
  };
  const auto meanPush = [&](WallGradient wallGradient) {
    test::Particles p = pile();
    StepperOptions options;
    options.wallGradient = wallGradient;
    options.collision.viscousPart = false;
    Stepper stepper(g, options);
    test::stepUpToCollisions(stepper, p);
    EXPECT_GT(stepper.cells().epsS[g.index(1, 1, 0)], 0.5);
    stepper.applyCollisions(p.view());   // no walls: the push alone
    double push = 0.0;   // of the particles within 2.5 mm of the floor, a quarter of the cell
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position(i)[2] < 0.0025) push += p.velocity(i)[2] + 0.05, ++n;
    return push / n;
  };
  const double zero = meanPush(WallGradient::Zero), moment = meanPush(WallGradient::CentreOfMass);
  // both are bounded by eq. 27's limit (1+e)|u_i|; zero-gradient walls
  // reach these particles only through the quarter weight of the face above
  EXPECT_GT(moment, 1.5 * zero);
}

}  // namespace
}  // namespace cpm
