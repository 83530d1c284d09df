// Part 5: drag laws (docs/model.md section 3). Reference numbers: air (rho_f 1.2, mu_f 1.8e-5), d = 2.5 mm;
// the Ergun ones are worked out in the comments, the others evaluated term by term from the
// published formulas independently of this implementation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_helpers.hpp"

namespace cpm {
namespace {

DragInput at(double epsF, double slip) { return DragInput{epsF, slip, 2.5e-3, FluidProperties{1.2, 1.8e-5}}; }

double betaOverEpsS(const std::string& law, double epsF, double slip) {
  return makeDragLaw(law)->betaOverEpsS(at(epsF, slip));
}

TEST(DragLaws, GidaspowIsTheDefaultAndAllAreSelectableByName) {
  EXPECT_STREQ(makeDragLaw()->name(), "gidaspow");
  for (const std::string& name : dragLawNames()) EXPECT_EQ(makeDragLaw(name)->name(), name);
  EXPECT_STREQ(makeDragLaw("Wen-Yu")->name(), "wenyu");
  EXPECT_STREQ(makeDragLaw("Koch_Hill")->name(), "kochhill");
  EXPECT_STREQ(makeDragLaw("DiFelice")->name(), "difelice");
  try {
    makeDragLaw("SchillerNaumann");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gidaspow, wenyu, ergun, difelice, kochhill, beetstra"), std::string::npos)
        << e.what();
  }
}

TEST(DragLaws, ErgunMatchesHandComputedValues) {
  // 150 eps_s mu/(eps_f d^2) + 1.75 rho |u| / d
  EXPECT_NEAR(betaOverEpsS("ergun", 0.6, 1.0), 288.0 + 840.0, 1e-9);   // 1.08e-3/3.75e-6 + 2.1/2.5e-3
  EXPECT_NEAR(betaOverEpsS("ergun", 0.45, 0.3), 528.0 + 252.0, 1e-9);  // 1.485e-3/2.8125e-6 + 0.63/2.5e-3
  EXPECT_NEAR(makeDragLaw("ergun")->beta(at(0.6, 1.0)), 0.4 * 1128.0, 1e-9);
}

TEST(DragLaws, WenYuMatchesHandComputedValues) {
  EXPECT_NEAR(betaOverEpsS("wenyu", 0.9, 0.5), 268.14582878339877, 1e-9);   // Re = 75
  EXPECT_NEAR(betaOverEpsS("wenyu", 0.6, 1.0), 912.9954564579231, 1e-9);    // Re = 100
  EXPECT_NEAR(betaOverEpsS("wenyu", 0.95, 10.0), 1723.8966611759458, 1e-9); // Re = 1583: Cd = 0.44
}

TEST(DragLaws, DiFeliceKochHillBeetstraMatchReferenceValues) {
  const struct { const char* law; double epsF, slip, expected; } cases[] = {
      {"difelice", 0.45, 0.3, 677.1868351791118},  {"difelice", 0.9, 0.5, 283.28874268295925},
      {"difelice", 0.95, 10.0, 2195.8775391113627}, {"kochhill", 0.45, 0.3, 803.7982222},
      {"kochhill", 0.6, 1.0, 765.927552},           {"kochhill", 0.9, 0.5, 319.77083123376104},
      {"beetstra", 0.45, 0.3, 843.3564791791545},   {"beetstra", 0.6, 1.0, 956.1852506497956},
      {"beetstra", 0.95, 10.0, 2815.0774473165457},
  };
  for (const auto& c : cases)
    EXPECT_NEAR(betaOverEpsS(c.law, c.epsF, c.slip), c.expected, 1e-9 * c.expected) << c.law << " " << c.epsF;
}

TEST(DragLaws, GidaspowSwitchesFromErgunToWenYuAtEpsF08) {
  const double below = std::nextafter(0.8, 0.0);
  for (double slip : {0.05, 0.5, 3.0}) {
    EXPECT_EQ(betaOverEpsS("gidaspow", below, slip), betaOverEpsS("ergun", below, slip));
    EXPECT_EQ(betaOverEpsS("gidaspow", 0.8, slip), betaOverEpsS("wenyu", 0.8, slip));
    EXPECT_EQ(betaOverEpsS("gidaspow", 0.45, slip), betaOverEpsS("ergun", 0.45, slip));
    EXPECT_EQ(betaOverEpsS("gidaspow", 0.95, slip), betaOverEpsS("wenyu", 0.95, slip));
  }
}

TEST(DragLaws, WenYuDragCoefficientIsContinuousAtRe1000) {
  const double below = wenYuDragCoefficient(std::nextafter(1000.0, 0.0)), above = wenYuDragCoefficient(1000.0);
  EXPECT_EQ(above, 0.44);
  EXPECT_NEAR(below, 0.4382881400201507, 1e-12);
  EXPECT_LT(std::abs(above - below) / above, 0.005);   // the correlation's own 0.4 % step
  EXPECT_NEAR(wenYuDragCoefficient(1.0), 24.0 * 1.15, 1e-12);
}

TEST(DragLaws, DiluteLawsTendToStokesDrag) {
  // eps_f = 1, slip -> 0: K = 3 pi mu d, i.e. beta/eps_s = 18 mu / d^2.
  const double stokes = 18.0 * 1.8e-5 / (2.5e-3 * 2.5e-3);
  for (const char* law : {"gidaspow", "wenyu", "kochhill", "beetstra"})
    EXPECT_NEAR(betaOverEpsS(law, 1.0, 0.0), stokes, 1e-12 * stokes) << law;
  EXPECT_NEAR(betaOverEpsS("difelice", 1.0, 0.0), stokes, 0.05 * stokes);   // (4.8)^2 / 24 = 0.96
  const double k = makeDragLaw()->particleCoefficient(sphereVolume(1.25e-3), at(1.0, 0.0));
  EXPECT_NEAR(k, 3.0 * M_PI * 1.8e-5 * 2.5e-3, 1e-12 * k);
}

TEST(DragLaws, FiniteForEveryStateAndClampedGasFraction) {
  for (const std::string& law : dragLawNames())
    for (double epsF : {-0.5, 0.0, 0.3, 0.36, 0.8, 1.0, 1.5})
      for (double slip : {0.0, 1e-12, 1.0, 100.0}) {
        const double b = betaOverEpsS(law, epsF, slip);
        EXPECT_TRUE(std::isfinite(b) && b >= 0.0) << law << " " << epsF << " " << slip;
      }
  EXPECT_EQ(betaOverEpsS("ergun", 0.1, 1.0), betaOverEpsS("ergun", 0.3, 1.0));   // [choice] clamp
}

TEST(DragLaws, ParticleCoefficientsForArrays) {
  const auto law = makeDragLaw();
  const std::vector<double> eps = {1.0, 0.6}, uf = {0, 0, 1, 0, 0, 2}, up = {0, 0, 0, 0, 0, 1}, r = {1.25e-3, 1.25e-3};
  std::vector<double> k(2);
  computeDragCoefficients(*law, FluidProperties{1.2, 1.8e-5}, {eps.data(), 2}, {uf.data(), 2}, {up.data(), 2},
                          {r.data(), 2}, {k.data(), 2});
  EXPECT_NEAR(k[1], sphereVolume(1.25e-3) * 1128.0, 1e-12);   // Ergun, slip 1
  EXPECT_NEAR(k[0], sphereVolume(1.25e-3) * betaOverEpsS("wenyu", 1.0, 1.0), 1e-15);
}

}  // namespace
}  // namespace cpm
