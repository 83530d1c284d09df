// Stepper::step() against analytic answers (docs/model.md sections 7-8):
// free fall of a dilute cloud, a head-on approach to a dense region reversed
// with restitution e, momentum conservation of the viscous part with its
// eq. 30 value, and the corrected position update of eq. 20. Each catches
// one deliberate bug in stepper.cpp that the phase-level tests do not: no
// second half kick, half the pressure correction, no viscous correction,
// the plain Verlet position.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpm/mapping.hpp"
#include "test_helpers.hpp"

namespace cpm {
namespace {

constexpr double kG = 9.81;

ParticleForcing gravity(double g) {
  ParticleForcing f;
  f.gravity = Vec3(0, 0, -g);
  return f;
}

// Every second cell of the Table 3 grid in y and z above z = 0.2 m holds one
// particle at its centre: eps_s < 0.01, no particle touches another's cell,
// SS's p_c is 0 below eps_min and Theta is 0 in one-particle cells, so the
// collision update must do nothing and each particle falls freely.
TEST(StepperPhysics, DiluteCloudFallsFreely) {
  const Grid g = test::table3Grid();
  test::Particles p;
  for (int k = 21; k < 44; k += 2)
    for (int j = 1; j < 14; j += 2) p.add(g.cellCentre(g.index(1, j, k)), Vec3::Zero());
  const test::Particles start = p;
  StepperOptions o;   // SS, corrected position update, dt 2e-4
  Stepper stepper(g, o);
  const int n = 50;
  for (int s = 0; s < n; ++s) stepper.step(p.view(), gravity(kG));
  // Verlet with the corrected position r^{k+1} = r^k + dt u^{k+1}, u^k = -g k dt:
  // z_n = z_0 - g dt^2 n (n + 1) / 2 (the plain Verlet position would give n^2 / 2)
  const double dt = o.dt, vz = -kG * n * dt, dz = -kG * dt * dt * n * (n + 1) / 2.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p.velocity(i)[2], vz, 1e-12) << i;
    EXPECT_NEAR(p.velocity(i)[0], 0.0, 1e-15) << i;
    EXPECT_NEAR(p.velocity(i)[1], 0.0, 1e-15) << i;
    EXPECT_NEAR(p.position(i)[2] - start.position(i)[2], dz, 1e-12) << i;
    EXPECT_NEAR(p.position(i)[0], start.position(i)[0], 1e-15) << i;
  }
}

// A 1 mm particle approaches a dense block (10 x 10 x 10 lattice at eps_s ~
// 0.52, HC stress, at rest) head on at U = 1e-5 m/s. The block's pressure
// push is far larger than (1 + e) U, so the MinMod limit of eq. 27 binds and
// the particle leaves with -e U, as a hard-sphere collision with restitution
// e would send it back; the block, with no relative velocity, stays at rest.
class HeadOn : public ::testing::TestWithParam<double> {};

TEST_P(HeadOn, ApproachToADenseRegionIsReversedWithRestitution) {
  const double e = GetParam(), radius = 0.5e-3, U = 1e-5;
  const Grid g({0, 0, 0}, {0.02, 0.01, 0.01}, {4, 2, 2});   // 5 mm cells
  test::Particles p;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b)
      for (int c = 0; c < 10; ++c)   // symmetric about y = z = 5 mm: no transverse push
        p.add(Vec3(0.010475 + 0.00095 * a, 0.000725 + 0.00095 * b, 0.000725 + 0.00095 * c), Vec3::Zero(), radius);
  const std::size_t probe = p.size();
  p.add(Vec3(0.009, 0.005, 0.005), Vec3(U, 0, 0), radius);
  StepperOptions o;
  o.stressModel = "hc";
  o.collision.restitution = e;
  Stepper stepper(g, o);
  const StepReport r = stepper.step(p.view(), ParticleForcing{});
  EXPECT_GE(r.limitedCorrections, 1u);   // the probe (block particles at rest get a limit of 0)
  EXPECT_NEAR(p.velocity(probe)[0], -e * U, 1e-9 * U);
  EXPECT_NEAR(p.velocity(probe)[1], 0.0, 1e-9 * U);
  EXPECT_NEAR(p.velocity(probe)[2], 0.0, 1e-9 * U);
  for (std::size_t i = 0; i < probe; ++i) ASSERT_EQ(p.velocity(i).norm(), 0.0) << i;
}

INSTANTIATE_TEST_SUITE_P(Restitution, HeadOn, ::testing::Values(0.97, 0.5));

// A dense sheared bed (SS, eps_s ~ 0.6, u_y = gamma (x - x_mid) plus noise)
// with only the viscous part, zero stress on the wall faces and no gravity:
// one step changes each velocity by eq. 30's du_II = dt V_i / m_i sum_c w_ic
// F_c / (eps_s,c V_cell), and the sum of m_i du_II is dt sum_c F_c = 0 (the
// face stresses cancel between neighbours).
TEST(StepperPhysics, ViscousPartIsEq30AndConservesMomentum) {
  const Grid g({0, 0, 0}, {0.04, 0.04, 0.04}, {4, 4, 4});   // 10 mm cells
  const double radius = 0.5 * test::kDiameter, margin = radius + 5e-4, gamma = 2.0;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  test::Particles p;
  for (int i = 0; i < 4600; ++i) {
    const Vec3 x = test::uniformPoint(rng, Vec3::Constant(margin), Vec3::Constant(0.04 - margin));
    p.add(x, Vec3(noise(rng), gamma * (x[0] - 0.02) + noise(rng), noise(rng)));
  }
  const test::Particles start = p;
  StepperOptions o;
  o.collision.pressurePart = false;
  o.collision.wallStress = WallFaceStress::Zero;
  Stepper stepper(g, o);
  const StepReport r = stepper.step(p.view(), ParticleForcing{});
  ASSERT_EQ(r.wallCollisions, 0u);
  // eq. 30 at the drifted positions (those the step mapped), from the finalised cell fields
  const CellFields& cells = stepper.cells();
  std::vector<double> perVolume(3 * g.numCells(), 0.0);
  for (std::size_t c = 0; c < g.numCells(); ++c)
    for (int a = 0; a < 3; ++a)
      perVolume[3 * c + a] = cells.epsS[c] > 0 ? cells.viscousForce[3 * c + a] / (cells.epsS[c] * g.cellVolume()) : 0.0;
  Vec3 momentumChange = Vec3::Zero(), sizeOfChanges = Vec3::Zero();
  double worst = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 drifted = start.position(i) + o.dt * start.velocity(i);
    const Vec3 f = interpolateVec3(g, computeStencil(g, drifted.data()), perVolume.data());
    const double m = p.mass[i], V = sphereVolume(p.radius[i]);
    const Vec3 expected = o.dt * V / m * f, got = p.velocity(i) - start.velocity(i);
    worst = std::max(worst, (got - expected).norm());
    largest = std::max(largest, expected.norm());
    momentumChange += m * got;
    sizeOfChanges += m * got.cwiseAbs();
  }
  ASSERT_GT(largest, 1e-6) << "the viscous part should act on this bed";
  EXPECT_LT(worst, 1e-9 * largest);
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(momentumChange[a]), 1e-9 * sizeOfChanges.sum()) << a;
}

// A dense bed on a lattice commensurate with the cells (eps_s = 0.624 in
// every cell, SS, p_c about 170 Pa) sheared as u_y = U sin(2 pi z / L),
// viscous part only, no gravity: the shear's kinetic energy after 0.04 s
// must not depend on dt over 1e-4 to 4e-4 s (the Table 3 step is 2e-4),
// because nothing in the default viscous part scales with dt. With the
// former cap (viscous_cap 0.0025, which scales with 1/dt) it does.
double shearEnergyAfter(double dt, double viscousCap) {
  const Grid g({0, 0, 0}, {0.015, 0.02, 0.1}, {3, 2, 10});   // Table 3 cells, 5 x 10 x 10 mm
  const double d = 2.46e-3, U = 0.05, L = 0.1, T = 0.04;
  test::Particles p;
  for (int i = 0; i < 6; ++i)          // 2.5 mm in x
    for (int j = 0; j < 8; ++j)        // 2.5 mm in y
      for (int k = 0; k < 50; ++k) {   // 2 mm in z: 40 particles per cell
        const Vec3 x((i + 0.5) * 2.5e-3, (j + 0.5) * 2.5e-3, (k + 0.5) * 2e-3);
        p.add(x, Vec3(0, U * std::sin(2 * M_PI * x[2] / L), 0), 0.5 * d);
      }
  StepperOptions o;
  o.dt = dt;
  o.collision.pressurePart = false;
  o.collision.maxViscousDiffusionNumber = viscousCap;
  o.collision.wallStress = WallFaceStress::Zero;   // the model issue's choices (docs/cpm-core.md choice 12)
  o.collision.viscousLimit = viscousCap > 0.0 ? ViscousLimit::None : ViscousLimit::Stick;
  o.statisticsVelocity = StatisticsVelocity::FullStep;
  Stepper stepper(g, o);
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int s = 0; s < steps; ++s) stepper.step(p.view(), ParticleForcing{});
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) energy += 0.5 * p.mass[i] * p.velocity(i).squaredNorm();
  return energy;
}

TEST(StepperPhysics, ShearDecayDoesNotDependOnTheTimeStep) {
  double initial = 0.0;
  {
    const double m = test::kDensity * sphereVolume(1.23e-3);
    for (int k = 0; k < 50; ++k) initial += 48 * 0.5 * m * std::pow(0.05 * std::sin(2 * M_PI * (k + 0.5) * 2e-3 / 0.1), 2);
  }
  const double e1 = shearEnergyAfter(1e-4, 0.0), e2 = shearEnergyAfter(2e-4, 0.0), e4 = shearEnergyAfter(4e-4, 0.0);
  EXPECT_LT(e2, 0.9 * initial) << "the viscous part should dissipate this shear";
  EXPECT_NEAR(e1 / e2, 1.0, 0.05);
  EXPECT_NEAR(e4 / e2, 1.0, 0.05);
  // The former cap nearly switches the stress off (measured: 7% of the
  // energy gone at dt = 2e-4 against 46% without), and how much it leaves
  // depends on dt (5% more energy left at 4e-4 than at 1e-4)
  const double c1 = shearEnergyAfter(1e-4, 0.0025), c2 = shearEnergyAfter(2e-4, 0.0025),
               c4 = shearEnergyAfter(4e-4, 0.0025);
  EXPECT_GT(c2, 0.85 * initial);
  EXPECT_GT(c4 / c1 - 1.0, 0.03);
}

// A packed bed under gravity, both corrections on: after a step every
// particle off the walls sits at r^n + dt u^{n+1} with its corrected
// velocity (eq. 20), not at the Verlet position r^n + dt v(t + dt/2).
TEST(StepperPhysics, PositionUpdateIsEq20WithTheCorrectedVelocity) {
  const Grid g({0, 0, 0}, {0.04, 0.04, 0.08}, {4, 4, 8});
  const double radius = 0.5 * test::kDiameter;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  test::Particles p;
  for (int i = 0; i < 4000; ++i)
    p.add(test::uniformPoint(rng, Vec3::Constant(radius), Vec3(0.04 - radius, 0.04 - radius, 0.035)),
          Vec3(noise(rng), noise(rng), noise(rng)));
  const test::Particles start = p;
  Stepper stepper(g, StepperOptions{});
  const StepReport r = stepper.step(p.view(), gravity(kG));
  ASSERT_GT(r.limitedCorrections, 100u);
  const double dt = stepper.options().dt, clear = radius + 1e-4;   // no wall reached in one step
  double worst = 0.0, correction = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x0 = start.position(i);
    bool nearWall = false;
    for (int a = 0; a < 3; ++a) nearWall = nearWall || x0[a] < g.lo(a) + clear || x0[a] > g.hi(a) - clear;
    if (nearWall) continue;
    ++checked;
    worst = std::max(worst, (p.position(i) - (x0 + dt * p.velocity(i))).norm());
    const Vec3 halfStep = start.velocity(i) + Vec3(0, 0, -0.5 * kG * dt);
    correction = std::max(correction, (p.velocity(i) - halfStep).norm());
  }
  ASSERT_GT(checked, 1000u);
  ASSERT_GT(correction, 1e-3);   // u^{n+1} differs from v(t+dt/2): the test can tell
  EXPECT_LT(worst, 1e-15);
}

}  // namespace
}  // namespace cpm
