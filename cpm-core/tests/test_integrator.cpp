// Part 7: velocity Verlet with implicit drag (docs/model.md section 8, paper Table 2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "test_helpers.hpp"

namespace cpm {
namespace {

constexpr double kG = 9.81;
const FluidProperties kAir{1.2, 1.8e-5};

// One particle in a uniform upward gas stream; K from the drag law at the half-step slip
// (Table 2 step 4). Returns the final slip velocity u_f - v_z.
double settleInStream(const DragLaw& law, double epsF, double diameter, double gasVelocity, int steps, double dt) {
  test::Particles p;
  p.add(Vec3(0, 0, 0), Vec3::Zero(), 0.5 * diameter);
  const double volume = sphereVolume(0.5 * diameter), m = p.mass[0];
  const std::vector<double> uf = {0.0, 0.0, gasVelocity};
  const std::vector<double> buoyancy = {0.0, 0.0, kAir.density * volume * kG};   // -V grad p, hydrostatic gas
  std::vector<double> k(1);
  ParticleForcing forcing;
  forcing.gravity = Vec3(0, 0, -kG);
  forcing.nonDragForce = {buoyancy.data(), 1};
  forcing.dragCoefficient = {k.data(), 1};
  forcing.fluidVelocity = {uf.data(), 1};
  auto updateK = [&] {
    k[0] = law.particleCoefficient(volume, DragInput{epsF, std::abs(gasVelocity - p.v[2]), diameter, kAir});
  };
  ParticleArrays view = p.view();
  updateK();
  for (int s = 0; s < steps; ++s) {
    halfKick(view, forcing, dt);   // Table 2 step 1
    drift(view.position, asConst(view.velocity), dt);
    updateK();                     // step 4 at v(t + dt/2)
    halfKick(view, forcing, dt);   // step 5
  }
  (void)m;
  return gasVelocity - p.v[2];
}

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Integrator, ReachesTerminalSlipOfGidaspowInNewtonRegime) {
  // eps_f = 1: Wen-Yu branch, Re > 1000 so Cd = 0.44 and 0.75 Cd rho_f s^2 / d = (rho_p - rho_f) g.
  const double d = 2.5e-3, drho = test::kDensity - kAir.density;
  const double terminal = std::sqrt(drho * kG * d / (0.75 * 0.44 * kAir.density));
  ASSERT_GT(kAir.density * terminal * d / kAir.viscosity, 1000.0);
  const double slip = settleInStream(*makeDragLaw("gidaspow"), 1.0, d, terminal + 1.0, 100000, 2e-4);
  EXPECT_NEAR(slip, terminal, 1e-3 * terminal);
}

TEST(Integrator, ReachesTerminalSlipOfErgunInADenseBed) {
  // (A + B s) s = (rho_p - rho_f) g with A = 150 eps_s mu/(eps_f d^2), B = 1.75 rho_f / d.
  const double d = 2.5e-3, epsF = 0.5, drho = test::kDensity - kAir.density;
  const double A = 150.0 * (1 - epsF) * kAir.viscosity / (epsF * d * d), B = 1.75 * kAir.density / d;
  const double terminal = (-A + std::sqrt(A * A + 4.0 * B * drho * kG)) / (2.0 * B);
  const double slip = settleInStream(*makeDragLaw("ergun"), epsF, d, 0.5 * terminal, 20000, 2e-4);
  EXPECT_NEAR(slip, terminal, 1e-3 * terminal);
}

TEST(Integrator, ReachesTerminalSlipOfWenYuAtLowRe) {
  // 50 um particle: intermediate regime, 18 mu/d^2 (1 + 0.15 Re^0.687) eps_f^-1.65 s = (rho_p - rho_f) g.
  const double d = 50e-6, epsF = 0.9, drho = test::kDensity - kAir.density;
  const auto balance = [&](double s) {
    const double re = epsF * kAir.density * s * d / kAir.viscosity;
    return 18.0 * kAir.viscosity / (epsF * d * d) * (1 + 0.15 * std::pow(re, 0.687)) * std::pow(epsF, -1.65) * s -
           drho * kG;
  };
  const double terminal = bisect(balance, 1e-6, 10.0);
  const double slip = settleInStream(*makeDragLaw("wenyu"), epsF, d, 1.0, 2000, 2e-4);
  EXPECT_NEAR(slip, terminal, 1e-3 * terminal);
}

TEST(Integrator, StableAndAccurateAtKdtOverMOf1000) {
  test::Particles p;
  p.add(Vec3::Zero(), Vec3::Zero());
  const double m = p.mass[0], dt = 2e-4, k = 1000.0 * m / dt;
  std::vector<double> kv = {k};
  ParticleForcing forcing;
  forcing.gravity = Vec3(0, 0, -kG);
  forcing.dragCoefficient = {kv.data(), 1};
  const double terminal = -m * kG / k;   // u_f = 0
  ParticleArrays view = p.view();
  for (int s = 0; s < 1000; ++s) {
    halfKick(view, forcing, dt);
    drift(view.position, asConst(view.velocity), dt);
    halfKick(view, forcing, dt);
    const double vz = p.v[2];
    ASSERT_TRUE(std::isfinite(vz));
    ASSERT_LE(std::abs(vz), std::abs(terminal) * (1 + 1e-12)) << "overshoot at step " << s;   // monotone, no ringing
    if (s == 0) EXPECT_NEAR(vz, terminal, 1e-5 * std::abs(terminal));   // exact: relaxed within one step
  }
  EXPECT_NEAR(p.v[2], terminal, 1e-12 * std::abs(terminal));
  EXPECT_NEAR(p.x[2], 1000 * dt * terminal, 1e-3 * std::abs(1000 * dt * terminal));
}

TEST(Integrator, ConvergesToTheExactRelaxationAsKdtOverMShrinks) {
  // v(t) = v_term (1 - exp(-K t / m)) after one relaxation time. The implicit half kicks are
  // backward-Euler in the drag, so the error is first order in K dt / m and vanishes with it.
  double previousError = 0.0;
  for (double ratio : {0.04, 0.02, 0.01}) {
    test::Particles p;
    p.add(Vec3::Zero(), Vec3::Zero());
    const double m = p.mass[0], dt = 2e-4, k = ratio * m / dt;
    std::vector<double> kv = {k};
    ParticleForcing forcing;
    forcing.gravity = Vec3(0, 0, -kG);
    forcing.dragCoefficient = {kv.data(), 1};
    const int steps = static_cast<int>(std::lround(1.0 / ratio));   // one relaxation time
    ParticleArrays view = p.view();
    for (int s = 0; s < steps; ++s) {
      halfKick(view, forcing, dt);
      halfKick(view, forcing, dt);
    }
    const double exact = -m * kG / k * (1 - std::exp(-1.0));
    const double error = std::abs(p.v[2] - exact) / std::abs(exact);
    EXPECT_LT(error, 0.25 * ratio) << ratio;
    if (previousError > 0.0) EXPECT_NEAR(error / previousError, 0.5, 0.05) << ratio;   // first order
    previousError = error;
  }
}

TEST(Integrator, HalfKickIsTheTable2Formula) {
  const Vec3 v(1, 2, 3), f(0.1, 0.2, -0.3), uf(0.5, 0, 1);
  const double k = 0.7, m = 0.01, dt = 1e-3;
  const Vec3 expected = (v + dt / (2 * m) * (f + k * uf)) / (1 + k * dt / (2 * m));
  EXPECT_TRUE(implicitDragHalfKick(v, f, k, uf, m, dt).isApprox(expected, 1e-15));
}

}  // namespace
}  // namespace cpm
