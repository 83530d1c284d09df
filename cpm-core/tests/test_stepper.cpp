// The stepper: phase split, cross-rank summation hook, no allocation per step, a packed bed.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "test_helpers.hpp"

// Counts heap allocations so a test can check that a step makes none.
namespace {
std::atomic<long> gAllocations{0};
}
void* operator new(std::size_t n) {
  ++gAllocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cpm {
namespace {

// A Table 3 bed: n particles uniformly in the bottom `height` of the box, small random velocities.
test::Particles packedBed(const Grid& g, std::size_t n, double height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double r = 0.5 * test::kDiameter;
  test::Particles p;
  for (std::size_t i = 0; i < n; ++i)
    p.add(test::uniformPoint(rng, Vec3(r, r, r), Vec3(g.hi(0) - r, g.hi(1) - r, height)),
          Vec3(noise(rng), noise(rng), noise(rng)));
  return p;
}

ParticleForcing gravityOnly() {
  ParticleForcing f;
  f.gravity = Vec3(0, 0, -9.81);
  return f;
}

TEST(Stepper, DefaultsAndOptionErrors) {
  const StepperOptions o;
  EXPECT_EQ(o.dt, 2e-4);
  EXPECT_EQ(o.stressModel, "ss");
  EXPECT_EQ(o.positionUpdate, PositionUpdate::Corrected);
  EXPECT_EQ(o.collision.limiter, LimiterVariant::Absolute);
  EXPECT_EQ(o.collision.restitution, 0.97);
  StepperOptions bad;
  bad.stressModel = "granular";
  EXPECT_THROW(Stepper(test::table3Grid(), bad), std::invalid_argument);
  bad = StepperOptions();
  bad.dt = 0.0;
  EXPECT_THROW(Stepper(test::table3Grid(), bad), std::invalid_argument);
}

TEST(Stepper, PhasesCalledOneByOneEqualStep) {
  const Grid g = test::table3Grid();
  test::Particles a = packedBed(g, 3000, 0.05, 1), b = a;
  Stepper sa(g, StepperOptions{}), sb(g, StepperOptions{});
  for (int s = 0; s < 5; ++s) {
    const StepReport ra = sa.step(a.view(), gravityOnly());
    sb.beginStep(b.view(), gravityOnly());
    sb.finishVerlet(b.view(), gravityOnly());
    sb.accumulate(b.view());
    sb.finalise();
    const StepReport rb = sb.endStep(b.view());
    EXPECT_EQ(ra.limitedCorrections, rb.limitedCorrections);
    EXPECT_EQ(ra.wallCollisions, rb.wallCollisions);
  }
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
}

TEST(Stepper, ReorderingBetweenPhases) {
  // LIGGGHTS may sort or migrate atoms between initial_integrate and final_integrate.
  const Grid g = test::table3Grid();
  test::Particles a = packedBed(g, 2000, 0.05, 5);
  Stepper sa(g, StepperOptions{}), sb(g, StepperOptions{});
  test::Particles b = a;
  sa.step(a.view(), gravityOnly());
  sb.beginStep(b.view(), gravityOnly());
  test::Particles reversed;   // the adaptor's atoms after a re-sort, each with its v(t+dt/2)
  for (std::size_t i = b.size(); i-- > 0;) reversed.add(b.position(i), b.velocity(i), b.radius[i]);
  sb.finishVerlet(reversed.view(), gravityOnly());
  sb.accumulate(reversed.view());
  sb.finalise();
  sb.endStep(reversed.view());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (a.position(i) - reversed.position(a.size() - 1 - i)).norm());
  EXPECT_LT(worst, 1e-12);
}

TEST(Stepper, CountsCellsWithNonFiniteSums) {
  // A NaN position is clamped into the grid by the stencil, so eps_s and U_s
  // stay finite; the raw sums (mass times position) are not.
  const Grid g = test::table3Grid();
  test::Particles p = packedBed(g, 500, 0.05, 11);
  Stepper s(g, StepperOptions{});
  s.beginStep(p.view(), gravityOnly());
  s.accumulate(p.view());
  s.finalise();
  EXPECT_EQ(s.cells().nonFiniteCells, 0u);
  p.x[3 * 7] = std::nan("");
  s.accumulate(p.view());
  s.finalise();
  EXPECT_GT(s.cells().nonFiniteCells, 0u);
  EXPECT_TRUE(std::isfinite(s.cells().epsS[s.cells().firstNonFiniteCell]));
}

TEST(Stepper, SummingCellSumsOfTwoRanksEqualsOneRank) {
  // What fix cpm does with MPI_Allreduce between accumulate() and finalise().
  const Grid g = test::table3Grid();
  test::Particles all = packedBed(g, 4000, 0.06, 2);
  test::Particles left, right;
  for (std::size_t i = 0; i < all.size(); ++i)
    (all.position(i)[1] < 0.075 ? left : right).add(all.position(i), all.velocity(i), all.radius[i]);
  Stepper one(g, StepperOptions{}), rank0(g, StepperOptions{}), rank1(g, StepperOptions{});
  for (int s = 0; s < 3; ++s) {
    one.step(all.view(), gravityOnly());
    rank0.beginStep(left.view(), gravityOnly());
    rank1.beginStep(right.view(), gravityOnly());
    rank0.finishVerlet(left.view(), gravityOnly());
    rank1.finishVerlet(right.view(), gravityOnly());
    rank0.accumulate(left.view());
    rank1.accumulate(right.view());
    for (std::size_t k = 0; k < rank0.cellSumCount(); ++k) {   // the allreduce
      const double total = rank0.cellSums()[k] + rank1.cellSums()[k];
      rank0.cellSums()[k] = rank1.cellSums()[k] = total;
    }
    rank0.finalise();
    rank1.finalise();
    rank0.endStep(left.view());
    rank1.endStep(right.view());
  }
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    EXPECT_NEAR(one.cells().epsS[c], rank0.cells().epsS[c], 1e-12);
    EXPECT_NEAR(one.cells().pressure[c], rank1.cells().pressure[c], 1e-9 * (1 + one.cells().pressure[c]));
  }
  // particles keep their order within each rank
  std::size_t l = 0, r = 0;
  double worst = 0.0;
  test::Particles initial = packedBed(g, 4000, 0.06, 2);
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const test::Particles& side = initial.position(i)[1] < 0.075 ? left : right;
    std::size_t& j = initial.position(i)[1] < 0.075 ? l : r;
    worst = std::max(worst, (all.position(i) - side.position(j)).norm());
    worst = std::max(worst, (all.velocity(i) - side.velocity(j)).norm() * 2e-4);
    ++j;
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Stepper, StepMakesNoHeapAllocation) {
  const Grid g = test::table3Grid();
  test::Particles p = packedBed(g, 5000, 0.05, 3);
  Stepper stepper(g, StepperOptions{}, p.size());
  const ParticleArrays view = p.view();
  const ParticleForcing forcing = gravityOnly();
  stepper.step(view, forcing);   // warm-up
  const long before = gAllocations.load();
  for (int s = 0; s < 3; ++s) stepper.step(view, forcing);
  EXPECT_EQ(gAllocations.load() - before, 0);
}

TEST(Stepper, PackedBedStaysInsideTheBoxAndRelaxesOverPacking) {
  // A Table 3 bed at packed density (bottom third, eps_s ~ 0.6, random so some cells start
  // near 0.9) under gravity for 150 steps (0.03 s): the collision update must spread the
  // over-packed cells out to about close packing without blowing up.
  const Grid g = test::table3Grid();
  test::Particles p = packedBed(g, 24750, 0.15, 4);
  Stepper stepper(g, StepperOptions{});
  StepReport total;
  double initialMaxEps = 0.0;
  for (int s = 0; s < 150; ++s) {
    const StepReport r = stepper.step(p.view(), gravityOnly());
    if (s == 0) initialMaxEps = *std::max_element(stepper.cells().epsS.begin(), stepper.cells().epsS.end());
    total.limitedCorrections += r.limitedCorrections;
    total.wallCollisions += r.wallCollisions;
  }
  const double r = 0.5 * test::kDiameter;
  double top = 0.0, fastest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = p.position(i), v = p.velocity(i);
    ASSERT_TRUE(x.allFinite() && v.allFinite()) << i;
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(x[a], g.lo(a) + r - 1e-12);
      ASSERT_LE(x[a], g.hi(a) - r + 1e-12);
    }
    top = std::max(top, x[2]);
    fastest = std::max(fastest, v.norm());
  }
  EXPECT_GT(total.wallCollisions, 0u);
  EXPECT_GT(total.limitedCorrections, 0u);
  const auto& eps = stepper.cells().epsS;
  const double maxEps = *std::max_element(eps.begin(), eps.end());
  EXPECT_GT(initialMaxEps, 0.8);
  EXPECT_LT(maxEps, 0.7) << "over-packing not relaxed";
  for (double x : stepper.cells().pressure) ASSERT_TRUE(std::isfinite(x));
  EXPECT_LT(top, 0.2);        // the bed did not explode
  EXPECT_LT(fastest, 2.0);    // m/s
}

}  // namespace
}  // namespace cpm
