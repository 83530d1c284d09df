// Part 4: collision velocity update (docs/model.md section 7): face gradients, MinMod limiter, direction
// condition, Gauss-theorem viscous cell force shared to particles by volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <tuple>

#include "test_helpers.hpp"

namespace cpm {
namespace {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

void setStress(std::vector<double>& tau, std::size_t c, const Mat3& t) { Eigen::Map<RowMat3> m(&tau[9 * c]); m = t; }
Vec3 cellForce(const std::vector<double>& f, std::size_t c) { return Eigen::Map<const Vec3>(&f[3 * c]); }

bool interior(const Grid& g, std::size_t c) {
  const auto ijk = g.ijk(c);
  for (int a = 0; a < 3; ++a)
    if (ijk[a] == 0 || ijk[a] == g.cells(a) - 1) return false;
  return true;
}

Grid cubeGrid() { return Grid({0, 0, 0}, {0.05, 0.06, 0.07}, {5, 6, 7}); }

TEST(FaceGradient, DifferencesNeighboursAndIsZeroOnWalls) {
  const Grid g = cubeGrid();
  std::vector<double> f(g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) f[c] = std::pow(g.cellCentre(c)[0], 2) + 3 * g.cellCentre(c)[2];
  FaceVectorField grad;
  grad.resize(g);
  faceGradient(g, f.data(), grad);
  EXPECT_EQ(grad.component[0][g.faceIndex(0, 0, 2, 3)], 0.0);
  EXPECT_EQ(grad.component[0][g.faceIndex(0, 5, 2, 3)], 0.0);
  EXPECT_EQ(grad.component[2][g.faceIndex(2, 1, 1, 7)], 0.0);
  EXPECT_NEAR(grad.component[0][g.faceIndex(0, 2, 2, 3)], (f[g.index(2, 2, 3)] - f[g.index(1, 2, 3)]) / 0.01, 1e-12);
  EXPECT_NEAR(grad.component[2][g.faceIndex(2, 1, 1, 4)], 3.0, 1e-12);
  EXPECT_NEAR(grad.component[1][g.faceIndex(1, 1, 3, 4)], 0.0, 1e-12);
}

// cpmFoam's grad p at the particles (pressureGradientAtParticles face): a
// linear p has its exact gradient at every particle, in the boundary cells
// too (the inlet's layer, where the Gauss gradient of a zero-gradient patch
// gives half the normal component), once the boundary faces are extrapolated.
TEST(FaceGradient, ExtrapolatedBoundaryFacesGiveALinearFieldsGradientEverywhere) {
  const Grid g = test::table3Grid();
  const Vec3 slope(3.0, -2.0, -14000.0);   // Pa/m: about a fluidised bed's -dp/dz
  std::vector<double> p(g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) p[c] = 2200.0 + slope.dot(g.cellCentre(c));
  FaceVectorField grad;
  grad.resize(g);
  faceGradient(g, p.data(), grad);
  extrapolateToBoundaryFaces(g, grad);
  const double* faces[3];
  grad.pointers(faces);
  std::mt19937_64 rng(4);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 x = test::uniformPoint(rng, test::gridLo(g), test::gridHi(g));
    worst = std::max(worst, (interpolateFaceVector(g, computeStencil(g, x.data()), faces) - slope).norm());
  }
  EXPECT_LT(worst, 1e-9 * slope.norm());
}

// Why the face gradient: p_k = P (-1)^k along z (an odd-even mode) has a
// centred gradient (p_{k+1} - p_{k-1}) / 2h of zero at every interior
// centre, so a particle force interpolated from it cannot see the mode; the
// face differences, +-2P/h, reach the particles between centre and face.
TEST(FaceGradient, SeesTheOddEvenModeThatTheCentredGradientMisses) {
  const Grid g({0, 0, 0}, {0.01, 0.01, 0.1}, {1, 1, 10});
  const double P = 50.0, h = 0.01;
  std::vector<double> p(g.numCells());
  for (int k = 0; k < 10; ++k) p[g.index(0, 0, k)] = k % 2 ? -P : P;
  for (int k = 1; k < 9; ++k) EXPECT_EQ(p[g.index(0, 0, k + 1)] - p[g.index(0, 0, k - 1)], 0.0);
  FaceVectorField grad;
  grad.resize(g);
  faceGradient(g, p.data(), grad);
  const double* faces[3];
  grad.pointers(faces);
  for (int k = 1; k < 9; ++k) {   // a particle a quarter cell above centre k, towards face k+1/2
    const Vec3 x(0.005, 0.005, (k + 0.75) * h);
    const double expected = 0.75 * (p[g.index(0, 0, k + 1)] - p[g.index(0, 0, k)]) / h +
                            0.25 * (p[g.index(0, 0, k)] - p[g.index(0, 0, k - 1)]) / h;
    const double got = interpolateFaceVector(g, computeStencil(g, x.data()), faces)[2];
    EXPECT_NEAR(got, expected, 1e-9 * P / h) << k;
    EXPECT_NEAR(std::abs(got), P / h, 1e-9 * P / h) << k;   // half the face difference 2P/h
  }
}

TEST(MinMod, ZeroForOppositeSignsElseSmallerMagnitude) {
  const Vec3 m = minMod(Vec3(1.0, -2.0, 3.0), Vec3(-1.0, -0.5, 5.0));
  EXPECT_EQ(m, Vec3(0.0, -0.5, 3.0));
  EXPECT_EQ(minMod(Vec3(0.0, 1.0, 1.0), Vec3(1.0, 0.0, 2.0)), Vec3(0.0, 0.0, 1.0));
}

TEST(Limiter, SelectableByName) {
  EXPECT_EQ(limiterFromName("absolute"), LimiterVariant::Absolute);
  EXPECT_EQ(limiterFromName("Relative"), LimiterVariant::Relative);
  try {
    limiterFromName("vanLeer");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("absolute, relative"), std::string::npos);
  }
}

TEST(Limiter, NeverMoreThanReversesTheRelativeVelocityByOnePlusE) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  const double e = 0.97;
  int applied = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 duI = 3.0 * Vec3(n(rng), n(rng), n(rng)), u(n(rng), n(rng), n(rng));
    const Vec3 rel(n(rng), n(rng), n(rng)), gradEps(n(rng), n(rng), n(rng));
    for (LimiterVariant variant : {LimiterVariant::Relative, LimiterVariant::Absolute}) {
      const LimitedCorrection c = limitPressureCorrection(duI, u, rel, gradEps, e, variant);
      if (c.wrongDirection) {
        EXPECT_EQ(c.velocityChange, Vec3::Zero());
        EXPECT_LE(rel.dot(gradEps), 0.0);
        continue;
      }
      ++applied;
      const Vec3 bound = variant == LimiterVariant::Relative ? Vec3((1 + e) * rel.cwiseAbs())
                                                             : Vec3((1 + e) * u.norm() / rel.norm() * rel.cwiseAbs());
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(c.velocityChange[k] * rel[k], 0.0);                           // opposes du_rel
        EXPECT_LE(std::abs(c.velocityChange[k]), bound[k] * (1 + 1e-15));        // at most (1+e) of it
        EXPECT_LE(std::abs(c.velocityChange[k]), std::abs(duI[k]));              // never more than du_I
        if (variant == LimiterVariant::Relative)   // new relative velocity lies in [-e rel, rel]
          EXPECT_GE((rel[k] + c.velocityChange[k]) * rel[k], -e * rel[k] * rel[k] * (1 + 1e-15));
      }
    }
  }
  EXPECT_GT(applied, 10000);
}

TEST(Limiter, AppliesOnlyTowardsDenserPacking) {
  const Vec3 duI(-1.0, 0.0, 0.0), gradEps(1.0, 0.0, 0.0);
  const auto towards = limitPressureCorrection(duI, Vec3(0.5, 0, 0), Vec3(0.5, 0, 0), gradEps, 0.97,
                                               LimiterVariant::Relative);
  EXPECT_FALSE(towards.wrongDirection);
  EXPECT_TRUE(towards.limited);
  EXPECT_NEAR(towards.velocityChange[0], -1.97 * 0.5, 1e-15);
  const auto away = limitPressureCorrection(duI, Vec3(-0.5, 0, 0), Vec3(-0.5, 0, 0), gradEps, 0.97,
                                            LimiterVariant::Relative);
  EXPECT_TRUE(away.wrongDirection);
  EXPECT_EQ(away.velocityChange, Vec3::Zero());
}

TEST(ViscousForce, UniformStressGivesZeroNetForceOnInteriorCells) {
  const Grid g = cubeGrid();
  Mat3 t;
  t << 3, 1, -2, 1, 5, 0.5, -2, 0.5, -8;
  std::vector<double> tau(9 * g.numCells()), eps(g.numCells(), 0.5), f(3 * g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) setStress(tau, c, t);
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::AdjacentCell, f.data());
  for (std::size_t c = 0; c < g.numCells(); ++c) EXPECT_EQ(cellForce(f, c), Vec3::Zero()) << c;
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::Zero, f.data());
  int wallCellsWithForce = 0;
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    if (interior(g, c))
      EXPECT_EQ(cellForce(f, c), Vec3::Zero()) << c;
    else
      wallCellsWithForce += cellForce(f, c).norm() > 0.0;
  }
  EXPECT_GT(wallCellsWithForce, 0);   // traction-free walls: the wall cells feel the stress
}

TEST(ViscousForce, LinearStressGivesItsDivergenceTimesCellVolume) {
  // tau_xy = tau_yx = a x, tau_zz = b z: div tau = (0, a, b); F_c = V_cell div tau (sign: + div tau).
  const Grid g = cubeGrid();
  const double a = 7.0, b = -3.0;
  std::vector<double> tau(9 * g.numCells()), eps(g.numCells(), 0.5), f(3 * g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    const Vec3 x = g.cellCentre(c);
    Mat3 t = Mat3::Zero();
    t(0, 1) = t(1, 0) = a * x[0];
    t(2, 2) = b * x[2];
    setStress(tau, c, t);
  }
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::AdjacentCell, f.data());
  for (std::size_t c = 0; c < g.numCells(); ++c)
    if (interior(g, c)) EXPECT_TRUE(cellForce(f, c).isApprox(g.cellVolume() * Vec3(0.0, a, b), 1e-12)) << c;
}

TEST(ViscousForce, OpposesAShearVelocityProfile) {
  // u_y = sin(k x): tau_xy = mu k cos(k x) and the force must decelerate the flow (dissipation).
  const Grid g({0, 0, 0}, {0.2, 0.01, 0.01}, {20, 1, 1});
  const double k = 2 * M_PI / 0.2, mu = 0.3;
  std::vector<double> tau(9 * g.numCells()), eps(g.numCells(), 0.5), f(3 * g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    Mat3 gradU = Mat3::Zero();
    gradU(0, 1) = k * std::cos(k * g.cellCentre(c)[0]);   // d u_y / d x
    setStress(tau, c, mu * 2.0 * strainRateDeviator(gradU));
  }
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::AdjacentCell, f.data());
  for (std::size_t c = 1; c + 1 < g.numCells(); ++c) {
    const double uy = std::sin(k * g.cellCentre(c)[0]);
    if (std::abs(uy) > 0.1) EXPECT_LT(cellForce(f, c)[1] * uy, 0.0) << c;
  }
}

// The bubbling pattern next to a side wall: a thin wall layer falls fast,
// u_z = -U exp(-d / lambda) with d the distance to the nearer y-wall, under
// the stress of a constant viscosity (the fitted gradient of each cell). The
// power sum_c F_c . U_c of the wall cells must not be positive. With the
// wall cell's own stress on the wall face (AdjacentCell) the wall face pushes
// the falling layer down, along its motion, harder than the inner face holds
// it back: energy is injected.
TEST(ViscousForce, WallFacesOfTheDefaultNeverInjectEnergyIntoAFallingWallLayer) {
  const Grid g({0, 0, 0}, {0.015, 0.15, 0.1}, {3, 15, 10});
  const double W = 0.15, U = 0.3, mu = 0.5, lambda = 0.005;
  std::vector<double> tau(9 * g.numCells()), eps(g.numCells(), 0.55), f(3 * g.numCells());
  std::vector<Vec3> u(g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    const double y = g.cellCentre(c)[1], d = std::min(y, W - y), towardsBulk = y < 0.5 * W ? 1.0 : -1.0;
    u[c] = Vec3(0, 0, -U * std::exp(-d / lambda));
    Mat3 gradU = Mat3::Zero();
    gradU(1, 2) = towardsBulk * U / lambda * std::exp(-d / lambda);   // d u_z / d y
    setStress(tau, c, mu * 2.0 * strainRateDeviator(gradU));
  }
  const auto wallPower = [&](WallFaceStress wall) {
    viscousCellForces(g, tau.data(), eps.data(), wall, f.data());
    double power = 0.0;
    for (std::size_t c = 0; c < g.numCells(); ++c) {
      const int j = g.ijk(c)[1];
      if (j == 0 || j == g.cells(1) - 1) power += cellForce(f, c).dot(u[c]);
    }
    return power;
  };
  EXPECT_GT(wallPower(WallFaceStress::AdjacentCell), 0.0) << "the injection this test guards against";
  EXPECT_LT(wallPower(WallFaceStress::Zero), 0.0);
}

// Random stresses far beyond any sticking (an over-packed bed): the stick
// limit keeps the cell forces' momentum sum at zero and the kinetic energy
// of the cell means, after dU_c = dt F_c / M_c, at most what it was; the
// plain sum throws the means apart.
TEST(ViscousForce, StickLimitConservesMomentumAndNeverAddsKineticEnergy) {
  const Grid g = cubeGrid();
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> fraction(0.3, 0.64);
  const std::size_t N = g.numCells();
  std::vector<double> tau(9 * N), eps(N), bulk(N), U(3 * N), f(3 * N);
  for (std::size_t c = 0; c < N; ++c) {
    eps[c] = fraction(rng);
    bulk[c] = 2526.0 * eps[c];
    for (int a = 0; a < 3; ++a) U[3 * c + a] = 0.1 * n(rng);
    Mat3 t;
    for (int k = 0; k < 9; ++k) t.data()[k] = 1e6 * n(rng);
    setStress(tau, c, 0.5 * (t + t.transpose()));
  }
  const double dt = 2e-4, V = g.cellVolume();
  const auto after = [&](const StickLimit* stick, std::size_t* cut) {
    const std::size_t cuts = viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::Zero, f.data(), stick);
    if (cut) *cut = cuts;
    double energy = 0.0;
    Vec3 momentum = Vec3::Zero(), scale = Vec3::Zero();
    for (std::size_t c = 0; c < N; ++c) {
      const double M = bulk[c] * V;
      const Vec3 u1 = Eigen::Map<const Vec3>(&U[3 * c]) + dt / M * cellForce(f, c);
      energy += 0.5 * M * u1.squaredNorm();
      momentum += dt * cellForce(f, c);
      scale += dt * cellForce(f, c).cwiseAbs();
    }
    return std::make_tuple(energy, momentum, scale);
  };
  double before = 0.0;
  for (std::size_t c = 0; c < N; ++c) before += 0.5 * bulk[c] * V * Eigen::Map<const Vec3>(&U[3 * c]).squaredNorm();
  const StickLimit stick{U.data(), bulk.data(), dt};
  std::size_t cut = 0;
  const auto [limitedEnergy, momentum, scale] = after(&stick, &cut);
  EXPECT_GT(cut, 0u);
  EXPECT_LE(limitedEnergy, before * (1 + 1e-12));
  EXPECT_LT(limitedEnergy, before);   // it does dissipate
  for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(momentum[a]), 1e-12 * scale.sum()) << a;
  const double plainEnergy = std::get<0>(after(nullptr, nullptr));
  EXPECT_GT(plainEnergy, 10 * before);
}

// A smooth, moderate shear (the stress of a dense bed, a few Pa s) is below
// the stick limit everywhere: the limit cuts nothing and changes nothing.
TEST(ViscousForce, StickLimitLeavesModerateExchangesAlone) {
  const Grid g({0, 0, 0}, {0.2, 0.01, 0.01}, {20, 1, 1});
  const double k = 2 * M_PI / 0.2, mu = 3.0, U = 0.1;
  const std::size_t N = g.numCells();
  std::vector<double> tau(9 * N), eps(N, 0.58), bulk(N, 2526.0 * 0.58), u(3 * N, 0.0), plain(3 * N), limited(3 * N);
  for (std::size_t c = 0; c < N; ++c) {
    const double x = g.cellCentre(c)[0];
    u[3 * c + 1] = U * std::sin(k * x + 0.3);   // no face at an extremum (equal U, round-off stress)
    Mat3 gradU = Mat3::Zero();
    gradU(0, 1) = U * k * std::cos(k * x + 0.3);
    setStress(tau, c, mu * 2.0 * strainRateDeviator(gradU));
  }
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::Zero, plain.data());
  const StickLimit stick{u.data(), bulk.data(), 2e-4};
  EXPECT_EQ(viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::Zero, limited.data(), &stick), 0u);
  EXPECT_EQ(plain, limited);
}

TEST(ViscousForce, EmptyCellsCarryNoForce) {
  const Grid g = cubeGrid();
  std::vector<double> tau(9 * g.numCells(), 0.0), eps(g.numCells(), 0.0), f(3 * g.numCells());
  setStress(tau, g.index(2, 2, 2), Mat3::Identity());
  eps[g.index(2, 2, 2)] = 0.4;
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::AdjacentCell, f.data());
  EXPECT_EQ(cellForce(f, g.index(3, 2, 2)), Vec3::Zero());   // neighbour sees a stress jump but is empty
}

TEST(ViscousForce, ParticleForcesSumToCellForces) {
  const Grid g = test::table3Grid();
  std::mt19937_64 rng(8);
  test::Particles p;
  std::uniform_real_distribution<double> radius(0.8e-3, 1.5e-3);
  for (int i = 0; i < 6000; ++i)   // everywhere but the top third, which stays empty
    p.add(test::uniformPoint(rng, test::gridLo(g), Vec3(0.015, 0.15, 0.3)), Vec3::Zero(), radius(rng));
  std::vector<ParticleStencil> st(p.size());
  computeStencils(g, asConst(p.view().position), st.data());
  std::vector<double> volume(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) volume[i] = sphereVolume(p.radius[i]);
  std::vector<double> eps(g.numCells()), tau(9 * g.numCells()), f(3 * g.numCells());
  mapSolidsFraction(g, st.data(), {volume.data(), volume.size()}, eps.data());
  std::normal_distribution<double> n(0.0, 10.0);
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    Mat3 t;
    for (int k = 0; k < 9; ++k) t.data()[k] = n(rng);
    setStress(tau, c, 0.5 * (t + t.transpose()));
  }
  viscousCellForces(g, tau.data(), eps.data(), WallFaceStress::AdjacentCell, f.data());
  Vec3 cellSum = Vec3::Zero(), particleSum = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    cellSum += cellForce(f, c);
    scale += cellForce(f, c).norm();
  }
  // through the path the stepper runs: the packed fields and collisionUpdate,
  // F_i = m_i du_II / dt (eq. 30)
  CellFields cells(g.numCells());
  cells.epsS = eps;
  cells.viscousForce = f;
  FaceVectorField noGradient;
  noGradient.resize(g);
  CollisionFieldStorage packed;
  packed.pack(g, cells, noGradient, noGradient);
  CollisionOptions viscousOnly;
  viscousOnly.pressurePart = false;
  const double dt = 2e-4;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double mass = 2526.0 * volume[i];
    const ParticleCollision c =
        collisionUpdate(g, st[i], packed.view(), Vec3::Zero(), mass, volume[i], dt, viscousOnly);
    particleSum += mass / dt * c.viscousChange;
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT((particleSum - cellSum).norm(), 1e-12 * scale);
}

TEST(ViscousForce, StabilityCapLimitsOnlyExcessiveCoefficients) {
  const Grid g = test::table3Grid();   // h = 5, 10, 10 mm: sum 1/h^2 = 60000 / m^2
  CellFields cells(g.numCells());
  cells.bulkDensity.assign(g.numCells(), 0.6 * 2526.0);
  cells.viscousCoefficient[0] = 1e20;   // an over-packed SS cell
  cells.viscousCoefficient[1] = 1.0;
  for (int k = 0; k < 9; ++k) cells.viscousStress[k] = cells.viscousStress[9 + k] = k;
  for (int k = 0; k < 9; ++k) cells.viscousStress[k] *= 1e20;
  EXPECT_EQ(capViscousStress(g, 2e-4, 0.25, cells), 1u);   // explicit number, not the default
  const double cap = 0.25 * 0.6 * 2526.0 / (2e-4 * 60000.0);
  EXPECT_NEAR(cells.viscousCoefficient[0], cap, 1e-12 * cap);
  EXPECT_NEAR(cells.viscousStress[5], 5.0 * cap, 1e-9 * cap);
  EXPECT_EQ(cells.viscousCoefficient[1], 1.0);
  EXPECT_EQ(cells.viscousStress[9 + 5], 5.0);
}

TEST(CollisionUpdate, PressurePartPushesAParticleOutOfADenseRegion) {
  // p_s and eps_s rise with x; a particle moving up the gradient (towards denser packing) is pushed back.
  const Grid g({0, 0, 0}, {0.05, 0.05, 0.05}, {5, 5, 5});
  std::vector<double> eps(g.numCells()), p(g.numCells()), us(3 * g.numCells(), 0.0), f(3 * g.numCells(), 0.0);
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    eps[c] = 0.3 + 5.0 * g.cellCentre(c)[0];   // 0.325 .. 0.525
    p[c] = 1000.0 * g.cellCentre(c)[0];        // grad p = (1000, 0, 0) Pa/m
  }
  FaceVectorField gp, ge;
  gp.resize(g);
  ge.resize(g);
  faceGradient(g, p.data(), gp);
  faceGradient(g, eps.data(), ge);
  CellFields cells(g.numCells());
  cells.epsS = eps;
  cells.solidsVelocity = us;
  cells.viscousForce = f;
  CollisionFieldStorage storage;
  storage.pack(g, cells, gp, ge);
  const CollisionFields fields = storage.view();
  const Vec3 x(0.025, 0.025, 0.025);
  const ParticleStencil s = computeStencil(g, x.data());
  const double volume = sphereVolume(1.25e-3), mass = 2526.0 * volume, dt = 2e-4;
  CollisionOptions opt;
  const ParticleCollision towards = collisionUpdate(g, s, fields, Vec3(1.0, 0.0, 0.0), mass, volume, dt, opt);
  EXPECT_NEAR(towards.pressureChange[0], -dt * 1000.0 / (2526.0 * 0.425), 1e-12);   // eq. 26, not limited
  EXPECT_FALSE(towards.limited);
  EXPECT_EQ(towards.viscousChange, Vec3::Zero());
  const ParticleCollision slow = collisionUpdate(g, s, fields, Vec3(1e-6, 0.0, 0.0), mass, volume, dt, opt);
  EXPECT_TRUE(slow.limited);
  EXPECT_NEAR(slow.pressureChange[0], -1.97e-6, 1e-18);   // eq. 27: -(1+e)|u| du_rel/|du_rel|
  const ParticleCollision away = collisionUpdate(g, s, fields, Vec3(-1.0, 0.0, 0.0), mass, volume, dt, opt);
  EXPECT_TRUE(away.wrongDirection);
  EXPECT_EQ(away.pressureChange, Vec3::Zero());
}


TEST(MinMod, OpenFoamVariantKeepsTheSmallerMagnitudeWhateverTheSign) {
  // OpenFOAM v1912 Scalar.H: minMod(s1, s2) = mag(s1) < mag(s2) ? s1 : s2.
  EXPECT_EQ(minModOpenFoam(Vec3(1.0, -2.0, 3.0), Vec3(-0.5, -0.5, 5.0)), Vec3(-0.5, -0.5, 3.0));
  EXPECT_EQ(minModFromName("OpenFOAM"), MinModVariant::OpenFoam);
  EXPECT_EQ(minModFromName("tvd"), MinModVariant::Tvd);
  EXPECT_THROW(minModFromName("superbee"), std::invalid_argument);
  EXPECT_EQ(limiterFromName("projected"), LimiterVariant::Projected);
  EXPECT_EQ(limiterFromName("approach"), LimiterVariant::Approach);
  for (std::size_t k = 0; k < limiterNames().size(); ++k)   // every listed name maps to its enumerator
    EXPECT_EQ(limiterFromName(limiterNames()[k]), static_cast<LimiterVariant>(k));
  for (std::size_t k = 0; k < minModNames().size(); ++k)
    EXPECT_EQ(minModFromName(minModNames()[k]), static_cast<MinModVariant>(k));
}

// The paper's absolute limiter -(1+e)|u_i| du_rel/|du_rel| injects energy
// when u_i is not parallel to du_rel (a cell falling as a whole with a small
// sideways relative velocity); projected and approach never raise |u_i|.
TEST(Limiter, AbsoluteInjectsEnergyProjectedAndApproachDoNot) {
  const double e = 0.97;
  const Vec3 u(0.0, 0.0, -1.0), rel(0.01, 0.0, -0.001), gradEps(1.0, 0.0, -1.0), duI(-5.0, 0.0, 5.0);
  const LimitedCorrection paper = limitPressureCorrection(duI, u, rel, gradEps, e, LimiterVariant::Absolute);
  EXPECT_GT((u + paper.velocityChange).norm(), 1.5 * u.norm());   // the wrong model: |u| grows by half
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int t = 0; t < 20000; ++t) {
    const Vec3 v(U(rng), U(rng), U(rng)), r(U(rng), U(rng), U(rng)), g(U(rng), U(rng), U(rng)),
        d = 3.0 * Vec3(U(rng), U(rng), U(rng));
    for (LimiterVariant variant : {LimiterVariant::Projected, LimiterVariant::Approach}) {
      const LimitedCorrection c = limitPressureCorrection(d, v, r, g, e, variant);
      EXPECT_LE((v + c.velocityChange).norm(), v.norm() * (1 + 1e-12)) << int(variant);
    }
  }
  // Both still reverse a head-on approach with restitution e.
  const Vec3 down(0.0, 0.0, -1.0), up(0.0, 0.0, 10.0), dense(0.0, 0.0, -1.0);
  for (LimiterVariant variant : {LimiterVariant::Projected, LimiterVariant::Approach}) {
    const LimitedCorrection c = limitPressureCorrection(up, down, down, dense, e, variant);
    EXPECT_NEAR((down + c.velocityChange)[2], e, 1e-12);
  }
}

// A particle at the flank of a pile, just kicked down by gravity (u = -g dt
// e_z, relative velocity along -e_z too, as with statistics_velocity half),
// under a solids-pressure gradient that points down and into the pile. A
// frictionless granular pile must spread: the push away from the pressure
// has a sideways part. The paper's componentwise MinMod against a limit
// along du_rel has no sideways component to give, so the pile can stand
// (bench/column-collapse.sh: an HC column keeps its width); approach gives
// the flank a sideways velocity, with |u| still not growing (test above).
TEST(Limiter, OnlyApproachTransmitsSidewaysPressureToAFallingParticle) {
  const double e = 0.97, gdt = 9.81 * 2e-4;
  const Vec3 u(0.0, 0.0, -gdt), rel(0.0, 0.0, -0.5 * gdt);
  const Vec3 gradP(-1.0, 0.0, -1.0);   // pressure grows into the pile (-x) and down
  const Vec3 duI = -100.0 * gdt * gradP, gradEps = gradP;
  for (LimiterVariant variant : {LimiterVariant::Absolute, LimiterVariant::Projected}) {
    const LimitedCorrection c = limitPressureCorrection(duI, u, rel, gradEps, e, variant);
    EXPECT_EQ(c.velocityChange[0], 0.0) << int(variant);
    EXPECT_NEAR(c.velocityChange[2], (1.0 + e) * gdt, 1e-15) << int(variant);   // only bounces back up
  }
  const LimitedCorrection relative = limitPressureCorrection(duI, u, rel, gradEps, e, LimiterVariant::Relative);
  EXPECT_EQ(relative.velocityChange[0], 0.0);   // -(1+e) du_rel has no sideways part either
  const LimitedCorrection a = limitPressureCorrection(duI, u, rel, gradEps, e, LimiterVariant::Approach);
  // along -grad p / |grad p| = (1, 0, 1)/sqrt 2, length (1+e) times the approach speed gdt / sqrt 2
  EXPECT_NEAR(a.velocityChange[0], 0.5 * (1.0 + e) * gdt, 1e-15);
  EXPECT_NEAR(a.velocityChange[2], 0.5 * (1.0 + e) * gdt, 1e-15);
}

TEST(Limiter, OpenFoamMinModInjectsMoreThanTvd) {
  // Opposite-sign components pass through OpenFOAM's minMod.
  const Vec3 u(0.0, 0.0, -1.0), rel(0.0, -0.2, -0.1), gradEps(0.0, 0.0, -1.0), duI(0.0, -3.0, 4.0);
  const LimitedCorrection tvd = limitPressureCorrection(duI, u, rel, gradEps, 0.97, LimiterVariant::Absolute);
  const LimitedCorrection of =
      limitPressureCorrection(duI, u, rel, gradEps, 0.97, LimiterVariant::Absolute, MinModVariant::OpenFoam);
  EXPECT_EQ(tvd.velocityChange[1], 0.0);
  EXPECT_NE(of.velocityChange[1], 0.0);
  EXPECT_GT((u + of.velocityChange).norm(), (u + tvd.velocityChange).norm());
}

}  // namespace
}  // namespace cpm
