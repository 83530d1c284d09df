// Part 2: per-cell statistics (docs/model.md section 5): M, R_cm, V_cm, G, C, grad u_s = G^-1 C, Theta.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "test_helpers.hpp"

namespace cpm {
namespace {

using test::Particles;

Mat3 randomMatrix(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  Mat3 a;
  for (int i = 0; i < 9; ++i) a.data()[i] = n(rng);
  return a;
}

// Particles with centres uniformly inside cell c (at least one radius from its faces where the
// cell allows), velocities v = V + A (r - R) + noise, random masses when polydisperse.
Particles fillCell(const Grid& g, std::size_t c, std::size_t n, const Vec3& V, const Mat3& A, const Vec3& R,
                   double noise, bool polydisperse, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> radius(0.8e-3, 1.25e-3);
  const Vec3 centre = g.cellCentre(c);
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double half = 0.5 * g.spacing(a), margin = std::min(test::kDiameter / 2, 0.5 * half);
    lo[a] = centre[a] - half + margin;
    hi[a] = centre[a] + half - margin;
  }
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r = test::uniformPoint(rng, lo, hi);
    const Vec3 u = V + A * (r - R) + noise * Vec3(gauss(rng), gauss(rng), gauss(rng));
    p.add(r, u, polydisperse ? radius(rng) : 0.5 * test::kDiameter);
  }
  return p;
}

CellFields statistics(const Grid& g, Particles& p, const StatisticsOptions& opt = {}) {
  std::vector<ParticleStencil> st(p.size());
  computeStencils(g, asConst(p.view().position), st.data());
  std::vector<double> volume(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) volume[i] = sphereVolume(p.radius[i]);
  std::vector<double> sums(kCellSumStride * g.numCells());
  accumulateCellSums(g, st.data(), p.view(), {volume.data(), volume.size()}, sums.data());
  CellFields cells(g.numCells());
  finaliseCellStatistics(g, sums.data(), opt, cells);
  return cells;
}

Mat3 gradientOf(const CellFields& cells, std::size_t c) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&cells.velocityGradient[9 * c]);
}

void expectLinearFieldRecovered(const Grid& g, std::size_t n, bool polydisperse, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t c = g.numCells() / 2;
  const Mat3 A = randomMatrix(rng, 50.0);   // [1/s]
  const Vec3 V(0.3, -1.2, 2.0), R = g.cellCentre(c) + Vec3(1e-3, -2e-3, 0.5e-3);
  Particles p = fillCell(g, c, n, V, A, R, 0.0, polydisperse, seed + 1);
  const CellFields cells = statistics(g, p);

  // reference values, computed directly (two-pass)
  double M = 0.0;
  Vec3 rcm = Vec3::Zero(), vcm = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    M += p.mass[i];
    rcm += p.mass[i] * p.position(i);
    vcm += p.mass[i] * p.velocity(i);
  }
  rcm /= M;
  vcm /= M;
  EXPECT_NEAR(cells.mass[c], M, 1e-14 * M);
  EXPECT_EQ(cells.count[c], static_cast<double>(n));
  EXPECT_TRUE(Eigen::Map<const Vec3>(&cells.centreOfMass[3 * c]).isApprox(rcm, 1e-13));
  EXPECT_TRUE(Eigen::Map<const Vec3>(&cells.meanVelocity[3 * c]).isApprox(vcm, 1e-12));
  const Mat3 gradU = gradientOf(cells, c);
  EXPECT_LT((gradU - A.transpose()).norm(), 1e-9 * A.norm()) << "grad u_s =\n" << gradU << "\nA^T =\n" << A.transpose();
  EXPECT_TRUE(std::isfinite(cells.theta[c]));
}

TEST(CellStatistics, RecoversLinearFieldInCubicCells) {
  const Grid g({0, 0, 0}, {0.03, 0.03, 0.03}, {3, 3, 3});
  expectLinearFieldRecovered(g, 50, false, 11);
  expectLinearFieldRecovered(g, 50, true, 12);
}

TEST(CellStatistics, RecoversLinearFieldInOneTwoTwoCells) {
  const Grid g({0, 0, 0}, {0.015, 0.06, 0.06}, {3, 3, 3});   // 5 x 20 x 20 mm
  expectLinearFieldRecovered(g, 60, false, 21);
  expectLinearFieldRecovered(g, 60, true, 22);
}

TEST(CellStatistics, RecoversLinearFieldInPseudo2DCellTwoDiametersDeep) {
  // Table 3 cells are 5 mm = 2 d deep: centres span only one diameter in x.
  const Grid g = test::table3Grid();
  expectLinearFieldRecovered(g, 45, false, 31);
  expectLinearFieldRecovered(g, 45, true, 32);
}

TEST(CellStatistics, RecoversLinearFieldFarFromTheOrigin) {
  // Moments are taken about the cell centre, so a box 1 km away loses nothing.
  const Grid g({1000.0, -2000.0, 500.0}, {1000.015, -1999.85, 500.45}, {3, 15, 45});
  expectLinearFieldRecovered(g, 45, true, 41);
}

TEST(CellStatistics, GyrationAndCorrelationMatchTheirDefinitions) {
  const Grid g = test::table3Grid();
  const std::size_t c = g.index(1, 5, 9);
  std::mt19937_64 rng(5);
  Particles p = fillCell(g, c, 30, Vec3(0, 0, 1), randomMatrix(rng, 10.0), g.cellCentre(c), 0.05, true, 6);
  std::vector<double> sums(kCellSumStride * g.numCells());
  std::vector<ParticleStencil> st(p.size());
  computeStencils(g, asConst(p.view().position), st.data());
  std::vector<double> volume(p.size(), 1.0);
  accumulateCellSums(g, st.data(), p.view(), {volume.data(), volume.size()}, sums.data());
  const CellStatistics s = finaliseCell(&sums[kCellSumStride * c], g.cellCentre(c), g.minSpacing(), {});
  Mat3 G = Mat3::Zero(), C = Mat3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {   // eqs. 16, 17
    const Vec3 dr = p.position(i) - s.centreOfMass, dv = p.velocity(i) - s.meanVelocity;
    G += p.mass[i] * dr * dr.transpose() / s.mass;
    C += p.mass[i] * dr * dv.transpose() / s.mass;
  }
  EXPECT_LT((s.gyration - G).norm(), 1e-12 * G.norm());
  EXPECT_LT((s.correlation - C).norm(), 1e-11 * C.norm());
  EXPECT_EQ(s.resolvedDirections, 3);
}

TEST(CellStatistics, ThetaMatchesVarianceOfAddedNoise) {
  const Grid g({0, 0, 0}, {0.05, 0.05, 0.05}, {1, 1, 1});
  const double sigma = 0.1;
  const std::size_t n = 4000;
  Particles p = fillCell(g, 0, n, Vec3(1, 2, 3), Mat3::Zero(), g.cellCentre(0), sigma, false, 77);
  const double theta = statistics(g, p).theta[0];
  // Theta-hat ~ sigma^2 chi^2_{3(N-1)} / (3N): mean sigma^2 (N-1)/N, sd sigma^2 sqrt(2/(3N))
  const double sd = sigma * sigma * std::sqrt(2.0 / (3.0 * n));
  EXPECT_NEAR(theta, sigma * sigma * (n - 1.0) / n, 4.0 * sd);
}

TEST(CellStatistics, ThetaAboutLinearFitRemovesTheResolvedShear) {
  const Grid g({0, 0, 0}, {0.05, 0.05, 0.05}, {1, 1, 1});
  const double sigma = 0.05;
  const std::size_t n = 4000;
  Mat3 A = Mat3::Zero();
  A(0, 2) = 40.0;   // u_x = 40 z: shear, not temperature
  Particles p = fillCell(g, 0, n, Vec3::Zero(), A, g.cellCentre(0), sigma, false, 78);
  StatisticsOptions fit;
  fit.theta = ThetaDefinition::AboutLinearFit;
  const double sd = sigma * sigma * std::sqrt(2.0 / (3.0 * n));
  EXPECT_NEAR(statistics(g, p, fit).theta[0], sigma * sigma * (n - 4.0) / n, 4.0 * sd);
  // the model's (docs/model.md) default counts the shear: 1/3 40^2 var(z) on top
  const double shear = 40.0 * 40.0 * std::pow(0.05 - test::kDiameter, 2) / 12.0 / 3.0;
  EXPECT_NEAR(statistics(g, p).theta[0], sigma * sigma + shear, 0.05 * shear);
}

TEST(CellStatistics, SumsOfTwoHalvesEqualSumsOfAll) {
  // What an MPI_Allreduce of the raw sums relies on: they add over particle subsets.
  const Grid g = test::table3Grid();
  std::mt19937_64 rng(9);
  Particles all;
  for (int i = 0; i < 2000; ++i) all.add(test::uniformPoint(rng, test::gridLo(g), test::gridHi(g)), Vec3(i, -i, 1));
  auto sumsOf = [&](std::size_t begin, std::size_t end) {
    std::vector<double> sums(kCellSumStride * g.numCells());
    ParticleArrays v = all.view();
    ParticleArrays part{{v.position.data + 3 * begin, end - begin}, {v.velocity.data + 3 * begin, end - begin},
                        {v.radius.data + begin, end - begin}, {v.mass.data + begin, end - begin}};
    std::vector<ParticleStencil> st(end - begin);
    computeStencils(g, asConst(part.position), st.data());
    std::vector<double> volume(end - begin, 1e-8);
    accumulateCellSums(g, st.data(), part, {volume.data(), volume.size()}, sums.data());
    return sums;
  };
  const auto whole = sumsOf(0, 2000), first = sumsOf(0, 700), second = sumsOf(700, 2000);
  for (std::size_t k = 0; k < whole.size(); ++k)
    EXPECT_NEAR(first[k] + second[k], whole[k], 1e-12 * (std::abs(whole[k]) + 1e-300)) << "entry " << k;
}

bool allFinite(const CellFields& c) {
  for (const auto* f : {&c.epsS, &c.solidsVelocity, &c.mass, &c.count, &c.centreOfMass, &c.meanVelocity,
                        &c.velocityGradient, &c.theta})
    for (double x : *f)
      if (!std::isfinite(x)) return false;
  return true;
}

class DegenerateCell : public ::testing::TestWithParam<ThetaDefinition> {};

TEST_P(DegenerateCell, FewerThanFourParticlesGiveZeroGradientAndFiniteValues) {
  const Grid g = test::table3Grid();
  StatisticsOptions opt;
  opt.theta = GetParam();
  const std::size_t c = g.index(1, 7, 7);
  for (std::size_t n = 0; n < 4; ++n) {
    Particles p = fillCell(g, c, n, Vec3(0, 1, 0), Mat3::Identity() * 30.0, g.cellCentre(c), 0.1, true, 100 + n);
    const CellFields cells = statistics(g, p, opt);
    EXPECT_TRUE(allFinite(cells)) << n << " particles";
    EXPECT_EQ(gradientOf(cells, c), Mat3::Zero()) << n << " particles";
    EXPECT_GE(cells.theta[c], 0.0);
    if (n == 0) EXPECT_TRUE(Eigen::Map<const Vec3>(&cells.centreOfMass[3 * c]).isApprox(g.cellCentre(c)));
    if (n == 1) EXPECT_EQ(cells.theta[c], 0.0);
  }
}

TEST_P(DegenerateCell, AllParticlesAtOnePointGiveZeroGradient) {
  const Grid g = test::table3Grid();
  StatisticsOptions opt;
  opt.theta = GetParam();
  const std::size_t c = g.index(2, 3, 4);
  Particles p;
  for (int i = 0; i < 10; ++i) p.add(g.cellCentre(c), Vec3(i, 0, -i));
  const CellFields cells = statistics(g, p, opt);
  EXPECT_TRUE(allFinite(cells));
  EXPECT_EQ(gradientOf(cells, c), Mat3::Zero());
}

TEST_P(DegenerateCell, CollinearParticlesResolveOnlyTheirLine) {
  const Grid g = test::table3Grid();
  StatisticsOptions opt;
  opt.theta = GetParam();
  const std::size_t c = g.index(1, 7, 7);
  const Vec3 centre = g.cellCentre(c), along = Vec3(1, 2, 2).normalized();
  std::mt19937_64 rng(3);
  const Mat3 A = randomMatrix(rng, 20.0);
  Particles p;
  for (int i = 0; i < 12; ++i) {
    const Vec3 r = centre + (i - 5.5) * 2e-4 * along;
    p.add(r, A * (r - centre));
  }
  const CellFields cells = statistics(g, p, opt);
  EXPECT_TRUE(allFinite(cells));
  const Mat3 gradU = gradientOf(cells, c);
  // along the line: d u / d s = A along is recovered; across it: nothing (projection onto the line)
  const Mat3 projector = along * along.transpose();
  EXPECT_LT((gradU - projector * A.transpose()).norm(), 1e-9 * A.norm());
}

TEST_P(DegenerateCell, PlanarParticlesResolveTheirPlane) {
  const Grid g = test::table3Grid();
  StatisticsOptions opt;
  opt.theta = GetParam();
  const std::size_t c = g.index(1, 7, 7);
  const Vec3 centre = g.cellCentre(c);
  std::mt19937_64 rng(4);
  const Mat3 A = randomMatrix(rng, 20.0);
  Particles p;
  std::uniform_real_distribution<double> u(-4e-3, 4e-3);
  for (int i = 0; i < 30; ++i) {   // all in the plane x = x_c (a one-particle-deep layer)
    const Vec3 r = centre + Vec3(0.0, u(rng), u(rng));
    p.add(r, A * (r - centre));
  }
  const CellFields cells = statistics(g, p, opt);
  EXPECT_TRUE(allFinite(cells));
  const Mat3 gradU = gradientOf(cells, c);
  Mat3 inPlane = Mat3::Identity();
  inPlane(0, 0) = 0.0;
  EXPECT_LT((gradU - inPlane * A.transpose()).norm(), 1e-9 * A.norm());
  EXPECT_EQ(gradU.row(0).norm(), 0.0);
}

TEST_P(DegenerateCell, NearlyPlanarNoisyParticlesStayBounded) {
  // Spread across the layer of 1e-6 m (far below 1% of the cell) must not amplify noise.
  const Grid g = test::table3Grid();
  StatisticsOptions opt;
  opt.theta = GetParam();
  const std::size_t c = g.index(1, 7, 7);
  const Vec3 centre = g.cellCentre(c);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-4e-3, 4e-3), thin(-1e-6, 1e-6);
  std::normal_distribution<double> noise(0.0, 0.1);
  Particles p;
  for (int i = 0; i < 30; ++i)
    p.add(centre + Vec3(thin(rng), u(rng), u(rng)), Vec3(noise(rng), noise(rng), noise(rng)));
  const CellFields cells = statistics(g, p, opt);
  EXPECT_TRUE(allFinite(cells));
  const Mat3 gradU = gradientOf(cells, c);
  EXPECT_LT(gradU.row(0).norm(), 1e-2 * gradU.norm());   // the unresolved direction is dropped
  EXPECT_LT(gradU.norm(), 0.1 / 1e-3 * 10);   // noise / spread-scale, not noise / 1e-6
}

INSTANTIATE_TEST_SUITE_P(BothThetaDefinitions, DegenerateCell,
                         ::testing::Values(ThetaDefinition::AboutMean, ThetaDefinition::AboutLinearFit));

TEST(RegularisedInverse, InvertsFullRankAndDropsNullDirections) {
  Mat3 g = Mat3::Zero();
  g(0, 0) = 4.0;
  g(1, 1) = 1e-20;
  g(2, 2) = 2.0;
  int rank = -1;
  const Mat3 inv = regularisedInverse(g, 1e-12, 1e8, &rank);
  EXPECT_EQ(rank, 2);
  EXPECT_NEAR(inv(0, 0), 0.25, 1e-15);
  EXPECT_NEAR(inv(2, 2), 0.5, 1e-15);
  EXPECT_EQ(inv(1, 1), 0.0);
  Mat3 spd;
  spd << 2, 0.3, 0.1, 0.3, 1, 0.2, 0.1, 0.2, 3;
  EXPECT_TRUE((regularisedInverse(spd, 0.0, 1e8, &rank) * spd).isApprox(Mat3::Identity(), 1e-14));
  EXPECT_EQ(rank, 3);
}

TEST(CellSums, OrderOnlyChangesTheSummationOrder) {
  // accumulateCellSums with a permutation (the stepper's home-cell order) gives the sums of the plain order.
  const Grid g = test::table3Grid();
  std::mt19937_64 rng(11);
  Particles p;
  for (int i = 0; i < 500; ++i) p.add(test::uniformPoint(rng, test::gridLo(g), test::gridHi(g)), Vec3(0.1 * i, -0.2, 0.3));
  std::vector<ParticleStencil> st(p.size());
  computeStencils(g, asConst(p.view().position), st.data());
  std::vector<double> volume(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) volume[i] = sphereVolume(p.radius[i]);
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(order.size() - 1 - i);
  std::vector<double> plain(kCellSumStride * g.numCells()), permuted(plain.size(), 1.0);
  accumulateCellSums(g, st.data(), p.view(), {volume.data(), volume.size()}, plain.data());
  accumulateCellSums(g, st.data(), p.view(), {volume.data(), volume.size()}, permuted.data(), order.data());
  for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_NEAR(permuted[k], plain[k], 1e-12 * (1.0 + std::abs(plain[k])));
}

TEST(CellSums, OnTheFlyStencilsEqualStoredOnesBitForBitInHomeCellOrder) {
  // The stepper's overload (stencils and volumes computed in the loop, a
  // cell's statistics kept in locals while its particles come in a row)
  // against accumulateParticle with stored stencils: identical in
  // home-cell order, the same sums to round-off in any other order.
  const Grid g = test::table3Grid();
  std::mt19937_64 rng(12);
  Particles p;
  for (int i = 0; i < 2000; ++i)
    p.add(test::uniformPoint(rng, test::gridLo(g), Vec3(g.hi(0), g.hi(1), 0.1)), Vec3(0.01 * (i % 7), -0.2, 0.003 * i));
  std::vector<ParticleStencil> st(p.size());
  computeStencils(g, asConst(p.view().position), st.data());
  std::vector<double> volume(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) volume[i] = sphereVolume(p.radius[i]);
  std::vector<std::uint32_t> byCell(p.size()), reversed(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) byCell[i] = reversed[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(byCell.begin(), byCell.end(), [&](std::uint32_t a, std::uint32_t b) { return st[a].homeCell < st[b].homeCell; });
  std::reverse(reversed.begin(), reversed.end());
  std::vector<double> stored(kCellSumStride * g.numCells()), onTheFly(stored.size(), 7.0);
  accumulateCellSums(g, st.data(), p.view(), {volume.data(), volume.size()}, stored.data(), byCell.data());
  accumulateCellSums(g, p.view(), onTheFly.data(), byCell.data());
  for (std::size_t k = 0; k < stored.size(); ++k) ASSERT_EQ(onTheFly[k], stored[k]) << k;
  accumulateCellSums(g, p.view(), onTheFly.data(), reversed.data());   // cells revisited: runs flushed many times
  for (std::size_t k = 0; k < stored.size(); ++k) EXPECT_NEAR(onTheFly[k], stored[k], 1e-12 * (1.0 + std::abs(stored[k])));
  accumulateCellSums(g, p.view(), onTheFly.data(), nullptr);
  for (std::size_t k = 0; k < stored.size(); ++k) EXPECT_NEAR(onTheFly[k], stored[k], 1e-12 * (1.0 + std::abs(stored[k])));
}

}  // namespace
}  // namespace cpm
