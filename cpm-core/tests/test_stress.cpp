// Part 3: particle stress models (docs/model.md section 6, Table 1, Table 3 defaults).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_helpers.hpp"

namespace cpm {
namespace {

TEST(StressModels, DefaultsAreTable3) {
  const StressParameters p;
  EXPECT_EQ(p.epsMax, 0.64);
  EXPECT_EQ(p.delta, 1e-7);
  EXPECT_EQ(p.hc.pStar, 10.0);
  EXPECT_EQ(p.hc.beta, 2.0);
  EXPECT_EQ(p.ss.fr, 0.05);
  EXPECT_EQ(p.ss.r, 2.0);
  EXPECT_EQ(p.ss.s, 3.0);
  EXPECT_EQ(p.ss.epsMin, 0.5);
  EXPECT_EQ(p.ss.phiDeg, 28.0);
  EXPECT_EQ(p.ss.particleDiameter, 2.5e-3);
  EXPECT_EQ(StepperOptions().stressModel, "ss");
}

TEST(StressModels, SelectableByNameAndUnknownNamesListTheValidOnes) {
  for (const std::string& name : stressModelNames()) EXPECT_EQ(makeStressModel(name)->name(), name);
  EXPECT_STREQ(makeStressModel("SS")->name(), "ss");
  try {
    makeStressModel("kinetic");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kinetic"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ss, hc, lun"), std::string::npos) << e.what();
  }
}

TEST(HarrisCrighton, MatchesHandComputedValues) {
  const auto hc = makeStressModel("hc");
  EXPECT_NEAR(hc->pressure(0.3, 0.0), 0.9 / 0.34, 1e-12);                 // 10 * 0.3^2 / (0.64 - 0.3)
  EXPECT_NEAR(hc->pressure(0.5, 0.0), 2.5 / 0.14, 1e-12);                 // 10 * 0.25 / 0.14
  EXPECT_NEAR(hc->pressure(0.6, 0.0), 90.0, 1e-9);                        // 10 * 0.36 / 0.04
  EXPECT_NEAR(hc->pressure(0.64, 0.0), 4.096 / 3.6e-8, 1e-6 * 1.14e8);    // delta (1 - eps) branch
  EXPECT_EQ(hc->viscousCoefficient(90.0, 100.0, 1.0), 0.0);               // pressure only
}

TEST(SrivastavaSundaresan, MatchesHandComputedValues) {
  const auto ss = makeStressModel("ss");
  EXPECT_NEAR(ss->pressure(0.55, 0.0), 0.05 * 0.0025 / 0.000729, 1e-12);  // Fr (0.05)^2 / 0.09^3
  EXPECT_NEAR(ss->pressure(0.6, 0.0), 7.8125, 1e-10);                     // 0.05 * 0.01 / 0.04^3
  EXPECT_NEAR(ss->pressure(0.62, 0.0), 90.0, 1e-9);                       // 0.05 * 0.0144 / 0.02^3
  // 2 eps mu = p_c sqrt(2) sin(28 deg) / sqrt(S:S + Theta/d^2) = 7.8125 * 0.66393 / sqrt(100 + 16)
  EXPECT_NEAR(ss->viscousCoefficient(7.8125, 100.0, 1e-4), 0.48159872061323755, 1e-12);
}

TEST(Lun, MatchesHandComputedValues) {
  const auto lun = makeStressModel("lun");
  // [1 + 2 (1.97) eps g0] eps 2526 Theta, g0 = 1 / (1 - (eps/0.64)^(1/3))
  EXPECT_NEAR(lun->pressure(0.1, 0.01), 4.683049646792925, 1e-10);
  EXPECT_NEAR(lun->pressure(0.3, 0.01), 47.710267627284665, 1e-9);
  EXPECT_NEAR(lun->pressure(0.5, 0.01), 327.6120300813096, 1e-8);
  EXPECT_EQ(lun->pressure(0.5, 0.0), 0.0);
}

TEST(SrivastavaSundaresan, CriticalPressureIsZeroAtAndBelowEpsMin) {
  const auto ss = makeStressModel("ss");
  for (double eps : {0.5, 0.4999999, 0.3, 0.0, -0.1}) EXPECT_EQ(ss->pressure(eps, 1.0), 0.0) << eps;
  EXPECT_GT(ss->pressure(0.5000001, 0.0), 0.0);
}

TEST(StressModels, FiniteAtAndBeyondEpsMax) {
  for (const std::string& name : stressModelNames()) {
    const auto m = makeStressModel(name);
    for (double eps : {0.64, 0.640001, 0.65, 0.9, 0.9999999, 1.0, 1.2, 3.0}) {
      const double p = m->pressure(eps, 0.01);
      EXPECT_TRUE(std::isfinite(p)) << name << " eps " << eps;
      EXPECT_GT(p, 0.0) << name << " eps " << eps;
      EXPECT_TRUE(std::isfinite(m->viscousCoefficient(p, 0.0, 0.0)));
      EXPECT_TRUE(std::isfinite(m->viscousCoefficient(p, 1e4, 0.0)));
    }
  }
}

TEST(StressModels, PressureIsMonotoneInEpsS) {
  for (const std::string& name : stressModelNames()) {
    const auto m = makeStressModel(name);
    double previous = m->pressure(0.0, 0.01);
    for (int k = 1; k <= 15000; ++k) {
      const double eps = 1.5 * k / 15000.0;
      const double p = m->pressure(eps, 0.01);
      ASSERT_GE(p, previous) << name << " at eps " << eps;
      previous = p;
    }
  }
}

TEST(StressModels, StrainRateDeviatorIsSymmetricAndTraceless) {
  Mat3 gradU;
  gradU << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  const Mat3 s = strainRateDeviator(gradU);
  EXPECT_NEAR(s.trace(), 0.0, 1e-14);
  EXPECT_TRUE(s.isApprox(s.transpose()));
  EXPECT_NEAR(s(0, 1), 3.0, 1e-14);
  EXPECT_NEAR(s(0, 0), 1.0 - 16.0 / 3.0, 1e-14);
}

TEST(StressModels, CellStressFillsPressureStrainRateAndViscousStress) {
  CellFields cells(2);
  cells.epsS = {0.6, 0.3};
  cells.theta = {1e-4, 1e-4};
  Mat3 gradU = Mat3::Zero();
  gradU(0, 1) = 20.0;   // du_y/dx = 20: simple shear, S:S = 2 * 10^2 = 200
  for (std::size_t c = 0; c < 2; ++c)
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&cells.velocityGradient[9 * c]) = gradU;
  evaluateCellStress(*makeStressModel("ss"), cells);
  EXPECT_NEAR(cells.pressure[0], 7.8125, 1e-10);
  EXPECT_EQ(cells.pressure[1], 0.0);
  EXPECT_NEAR(cells.strainRate[0], std::sqrt(200.0), 1e-12);
  const double coefficient = 7.8125 * std::sqrt(2.0) * std::sin(28.0 * M_PI / 180.0) / std::sqrt(200.0 + 16.0);
  EXPECT_NEAR(cells.viscousStress[1], coefficient * 10.0, 1e-12);   // tau_xy = coef S_xy
  EXPECT_NEAR(cells.viscousStress[3], coefficient * 10.0, 1e-12);   // symmetric
  EXPECT_EQ(cells.viscousStress[9 + 1], 0.0);                       // p_c = 0 in cell 1
}

}  // namespace
}  // namespace cpm
