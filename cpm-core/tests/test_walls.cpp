// Part 6: hard-sphere walls (docs/model.md section 9, eqs. 31-32).
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

namespace cpm {
namespace {

const Vec3 kUp(0, 0, 1);   // inward normal of the zlo wall

TEST(Walls, DefaultsAreTable3) {
  const WallParameters w;
  EXPECT_EQ(w.restitution, 0.97);
  EXPECT_EQ(w.friction, 0.35);
  EXPECT_EQ(w.tangentialRestitution, 0.0);
}

TEST(Walls, NormalImpactReboundsWithRestitution) {
  const Vec3 after = wallCollisionVelocity(Vec3(0, 0, -2.0), kUp, WallParameters{});
  EXPECT_NEAR(after[2], 0.97 * 2.0, 1e-15);
  EXPECT_EQ(after[0], 0.0);
  EXPECT_EQ(after[1], 0.0);
}

TEST(Walls, StickingBelowAndSlidingAboveTheThreshold) {
  const WallParameters w;
  const double vn = 1.0;
  const double threshold = w.friction * (1 + w.restitution) * vn / (2.0 / 7.0);   // |v_t| where regimes meet
  // sticking: |v_t| just below the threshold -> v_t' = (1 - 2/7) v_t
  const Vec3 stick = wallCollisionVelocity(Vec3(0.999 * threshold, 0, -vn), kUp, w);
  EXPECT_NEAR(stick[0], 5.0 / 7.0 * 0.999 * threshold, 1e-12);
  // sliding: just above -> v_t' = v_t - mu (1+e)|v_n| t_hat
  const Vec3 slide = wallCollisionVelocity(Vec3(0, 1.001 * threshold, -vn), kUp, w);
  EXPECT_NEAR(slide[1], 1.001 * threshold - w.friction * (1 + w.restitution) * vn, 1e-12);
  EXPECT_NEAR(slide[2], w.restitution * vn, 1e-15);
  // far into each regime
  EXPECT_NEAR(wallCollisionVelocity(Vec3(0.5, 0, -1.0), kUp, w)[0], 0.5 * 5.0 / 7.0, 1e-15);
  EXPECT_NEAR(wallCollisionVelocity(Vec3(2.0, 0, -0.1), kUp, w)[0], 2.0 - 0.35 * 1.97 * 0.1, 1e-15);
  // the two regimes meet continuously at the threshold
  const double below = wallCollisionVelocity(Vec3(std::nextafter(threshold, 0.0), 0, -vn), kUp, w)[0];
  const double above = wallCollisionVelocity(Vec3(std::nextafter(threshold, 10.0), 0, -vn), kUp, w)[0];
  EXPECT_NEAR(below, above, 1e-12);
}

TEST(Walls, TangentialRestitutionScalesSticking) {
  WallParameters w;
  w.tangentialRestitution = 0.4;
  EXPECT_NEAR(wallCollisionVelocity(Vec3(0.1, 0, -1.0), kUp, w)[0], 0.1 * (1 - 2.0 / 7.0 * 1.4), 1e-15);
}

TEST(Walls, KineticEnergyNeverIncreases) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100000; ++trial) {
    WallParameters w;
    w.restitution = u(rng);
    w.friction = 2.0 * u(rng);
    w.tangentialRestitution = u(rng);
    const Vec3 normal = Vec3(n(rng), n(rng), n(rng)).normalized();
    Vec3 v(n(rng), n(rng), n(rng));
    if (v.dot(normal) > 0) v -= 2 * v.dot(normal) * normal;   // moving into the wall
    const Vec3 after = wallCollisionVelocity(v, normal, w);
    ASSERT_LE(after.squaredNorm(), v.squaredNorm() * (1 + 1e-14)) << trial;
    ASSERT_GE(after.dot(normal), 0.0);   // leaves the wall
  }
}

TEST(Walls, ApplyWallsCollidesApproachingParticlesAndKeepsAllInside) {
  const Grid g = test::table3Grid();
  WallSet walls{};
  test::Particles p;
  const double r = 0.5 * test::kDiameter;
  p.add(Vec3(0.007, 0.07, 0.5 * r), Vec3(0.1, 0, -1.0));           // into zlo: collision
  p.add(Vec3(0.007, 0.07, 0.5 * r), Vec3(0.0, 0, 1.0));            // overlapping but leaving: no collision
  p.add(Vec3(0.015 + 1e-4, 0.07, 0.2), Vec3(2.0, 0, 0));           // beyond xhi: collision
  p.add(Vec3(0.2 * r, 0.149, 0.2), Vec3(-1.0, 1.0, 0));            // xlo and yhi corner: two collisions
  p.add(Vec3(0.007, 0.07, 0.2), Vec3(1.0, 1.0, 1.0));              // interior: untouched
  EXPECT_EQ(applyWalls(g, walls, p.view()), 4u);
  EXPECT_NEAR(p.position(0)[2], r, 1e-15);
  EXPECT_NEAR(p.velocity(0)[2], 0.97, 1e-15);
  EXPECT_NEAR(p.velocity(1)[2], 1.0, 1e-15);
  EXPECT_NEAR(p.position(1)[2], r, 1e-15);
  EXPECT_NEAR(p.position(2)[0], 0.015 - r, 1e-15);
  EXPECT_LT(p.velocity(2)[0], 0.0);
  EXPECT_GT(p.velocity(3)[0], 0.0);
  EXPECT_LT(p.velocity(3)[1], 0.0);
  EXPECT_EQ(p.velocity(4), Vec3(1.0, 1.0, 1.0));
  walls[4].enabled = false;   // zlo off
  p.add(Vec3(0.007, 0.07, 0.5 * r), Vec3(0.0, 0, -1.0));
  EXPECT_EQ(applyWalls(g, walls, p.view()), 0u);
}

}  // namespace
}  // namespace cpm
