// The implicit packing correction (docs/model.md section 7c, issue 22 lead
// 7): the correction velocity transports exactly the solve's relaxation
// (solids volume conserved), over-packing relaxes down its gradient, nothing
// moves below the frictional threshold, and the mean-flux limit adds only
// what the mean motion does not already do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cpm/packing.hpp"
#include "test_helpers.hpp"

namespace cpm {
namespace {

constexpr double kDt = 2e-4;   // Table 3

struct Lump {
  Grid grid = test::table3Grid();
  std::vector<double> eps, derivative, density, velocity;
  explicit Lump(double peak) {
    const std::size_t n = grid.numCells();
    eps.assign(n, 0.55);
    density.assign(n, test::kDensity);
    velocity.assign(3 * n, 0.0);
    for (int k = 10; k < 14; ++k)
      for (int j = 6; j < 9; ++j)
        for (int i = 0; i < 3; ++i) eps[grid.index(i, j, k)] = peak;   // an over-packed block in a dense bed
    derivative.resize(n);
    const auto model = makeStressModel("ss");
    const std::vector<double> theta(n, 0.0);
    stressDerivative(*model, eps.data(), theta.data(), n, derivative.data());
  }
};

// The solve without the mean-flux limit: the relaxation alone.
ImplicitPackingReport solveUnlimited(ImplicitPacking& solver, const Lump& lump, FaceVectorField& u) {
  return solver.solve(lump.eps.data(), lump.derivative.data(), lump.density.data(), lump.velocity.data(), kDt, u);
}

ImplicitPackingOptions unlimited() {
  ImplicitPackingOptions options;
  options.limitByMeanFlux = false;
  return options;
}

// eps_s - dt div(alpha*_f u_f), the solids fraction the face velocities leave behind.
std::vector<double> transported(const Grid& g, const std::vector<double>& eps, const std::vector<double>& alpha,
                                const FaceVectorField& u) {
  std::vector<double> out = eps;
  for (int k = 0; k < g.cells(2); ++k)
    for (int j = 0; j < g.cells(1); ++j)
      for (int i = 0; i < g.cells(0); ++i) {
        const int ijk[3] = {i, j, k};
        const std::size_t c = g.index(i, j, k);
        for (int a = 0; a < 3; ++a) {
          const std::size_t low = g.faceIndex(a, i, j, k);
          const std::size_t high = g.faceIndex(a, i + (a == 0), j + (a == 1), k + (a == 2));
          const std::size_t stride = a == 0 ? 1 : a == 1 ? g.cells(0) : std::size_t(g.cells(0)) * g.cells(1);
          const double aLow = ijk[a] > 0 ? 0.5 * (alpha[c] + alpha[c - stride]) : 0.0;
          const double aHigh = ijk[a] < g.cells(a) - 1 ? 0.5 * (alpha[c] + alpha[c + stride]) : 0.0;
          out[c] -= kDt / g.spacing(a) * (aHigh * u.component[a][high] - aLow * u.component[a][low]);
        }
      }
  return out;
}

TEST(ImplicitPacking, TheFaceVelocitiesTransportExactlyTheRelaxedFraction) {
  Lump lump(0.639);
  ImplicitPacking solver(lump.grid, unlimited());
  FaceVectorField u;
  const ImplicitPackingReport report = solveUnlimited(solver, lump, u);
  EXPECT_LT(report.relativeResidual, 1e-9);
  const std::vector<double>& alpha = solver.relaxedFraction();
  const std::vector<double> moved = transported(lump.grid, lump.eps, alpha, u);
  for (std::size_t c = 0; c < alpha.size(); ++c) ASSERT_NEAR(moved[c], alpha[c], 1e-9) << "cell " << c;
  // solids volume is conserved: zero flux through the walls
  EXPECT_NEAR(std::accumulate(alpha.begin(), alpha.end(), 0.0), std::accumulate(lump.eps.begin(), lump.eps.end(), 0.0),
              1e-9);
}

TEST(ImplicitPacking, OverPackingRelaxesDownItsGradient) {
  Lump lump(0.639);
  ImplicitPacking solver(lump.grid, unlimited());
  FaceVectorField u;
  solveUnlimited(solver, lump, u);
  const std::vector<double>& alpha = solver.relaxedFraction();
  const Grid& g = lump.grid;
  EXPECT_LT(alpha[g.index(1, 7, 12)], 0.639 - 1e-3);   // the block loses solids ...
  EXPECT_GT(alpha[g.index(1, 5, 12)], 0.55 + 1e-4);    // ... to its neighbours
  // the face above the block's top pushes up, the one below its bottom down, its sides outwards
  EXPECT_GT(u.component[2][g.faceIndex(2, 1, 7, 14)], 0.0);
  EXPECT_LT(u.component[2][g.faceIndex(2, 1, 7, 10)], 0.0);
  EXPECT_LT(u.component[1][g.faceIndex(1, 1, 6, 12)], 0.0);
  EXPECT_GT(u.component[1][g.faceIndex(1, 1, 9, 12)], 0.0);
  for (int a = 0; a < 3; ++a)   // and the walls pass nothing
    for (int j = 0; j < g.cells(1); ++j) {
      EXPECT_EQ(u.component[0][g.faceIndex(0, 0, j, 12)], 0.0);
      EXPECT_EQ(u.component[0][g.faceIndex(0, 3, j, 12)], 0.0);
    }
}

TEST(ImplicitPacking, NothingMovesBelowTheFrictionalThreshold) {
  Lump lump(0.45);   // SS: p_s = 0 at and below eps_min = 0.5
  std::fill(lump.eps.begin(), lump.eps.end(), 0.45);
  const auto model = makeStressModel("ss");
  const std::vector<double> theta(lump.eps.size(), 0.0);
  stressDerivative(*model, lump.eps.data(), theta.data(), lump.eps.size(), lump.derivative.data());
  ImplicitPacking solver(lump.grid);
  FaceVectorField u;
  const ImplicitPackingReport report =
      solver.solve(lump.eps.data(), lump.derivative.data(), lump.density.data(), lump.velocity.data(), kDt, u);
  EXPECT_EQ(report.activeFaces, 0u);
  for (int a = 0; a < 3; ++a)
    for (double v : u.component[a]) EXPECT_EQ(v, 0.0);
}

TEST(ImplicitPacking, TheMeanFluxLimitAddsOnlyWhatTheMeanMotionDoesNot) {
  Lump lump(0.639);
  const Grid& g = lump.grid;
  FaceVectorField free, limited;
  ImplicitPacking solver(g, unlimited());
  solveUnlimited(solver, lump, free);
  const std::size_t top = g.faceIndex(2, 1, 7, 14), bottom = g.faceIndex(2, 1, 7, 10);
  const double up = free.component[2][top];
  ASSERT_GT(up, 0.0);
  // the whole bed moves up at 0.4 of the top face's correction
  for (std::size_t c = 0; c < g.numCells(); ++c) lump.velocity[3 * c + 2] = 0.4 * up;
  ImplicitPacking(g).solve(lump.eps.data(), lump.derivative.data(), lump.density.data(), lump.velocity.data(), kDt,
                           limited);
  EXPECT_NEAR(limited.component[2][top], 0.6 * up, 1e-12 * up);                   // same way: the excess only
  EXPECT_DOUBLE_EQ(limited.component[2][bottom], free.component[2][bottom]);      // against it: all of it
  for (std::size_t c = 0; c < g.numCells(); ++c) lump.velocity[3 * c + 2] = 2.0 * up;
  ImplicitPacking(g).solve(lump.eps.data(), lump.derivative.data(), lump.density.data(), lump.velocity.data(), kDt,
                           limited);
  EXPECT_EQ(limited.component[2][top], 0.0);   // the mean motion already does more
}

TEST(ImplicitPacking, TheStepperGivesEachParticleTheInterpolatedFaceVelocity) {
  const Grid g({0, 0, 0}, {0.015, 0.015, 0.015}, {3, 3, 3});
  test::Particles p;
  std::mt19937_64 rng(7);
  // an over-packed centre cell in a dense shell, particles at rest
  for (int i = 0; i < 2400; ++i)
    p.add(test::uniformPoint(rng, Vec3(0.005, 0.005, 0.005), Vec3(0.01, 0.01, 0.01)), Vec3::Zero());
  for (int i = 0; i < 3000; ++i) p.add(test::uniformPoint(rng, Vec3(0.0015, 0.0015, 0.0015), Vec3(0.0135, 0.0135, 0.0135)), Vec3::Zero());
  StepperOptions options;
  options.collision.packing = PackingCorrection::Implicit;
  options.collision.viscousPart = false;
  Stepper stepper(g, options);
  test::stepUpToCollisions(stepper, p);
  ASSERT_GT(stepper.cells().epsS[g.index(1, 1, 1)], 0.64);
  const std::vector<Vec3> before = [&] {
    std::vector<Vec3> v;
    for (std::size_t i = 0; i < p.size(); ++i) v.push_back(p.velocity(i));
    return v;
  }();
  const FaceVectorField& face = stepper.packingVelocity();
  const double* faces[3] = {face.component[0].data(), face.component[1].data(), face.component[2].data()};
  std::vector<Vec3> expected;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 r = p.position(i);
    expected.push_back(before[i] + interpolateFaceVector(g, computeStencil(g, r.data()), faces));
  }
  stepper.applyCollisions(p.view());
  double outward = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LT((p.velocity(i) - expected[i]).norm(), 1e-12) << "particle " << i;
    outward += (p.velocity(i) - before[i]).dot(p.position(i) - Vec3(0.0075, 0.0075, 0.0075));
  }
  EXPECT_GT(outward, 0.0);   // out of the over-packed centre
}

}  // namespace
}  // namespace cpm
