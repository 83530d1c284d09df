// Section 7d (docs/model.md): the intra-cell collisional dissipation and the
// collisional pressure. The damping must conserve each cell's momentum and
// its resolved velocity gradient, take the fluctuation energy out at Haff's
// rate, and make a homogeneous box cool by Haff's law; the pressure force of
// a uniform p_c must vanish everywhere and that of a linear one be -grad p_c V.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "test_helpers.hpp"

namespace cpm {
namespace {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

TEST(Dissipation, RadialDistributions) {
  // Carnahan-Starling: (1 - eps/2) / (1 - eps)^3
  EXPECT_NEAR(radialDistribution(RadialDistribution::CarnahanStarling, 0.35, 0.64), 0.825 / std::pow(0.65, 3), 1e-12);
  EXPECT_DOUBLE_EQ(radialDistribution(RadialDistribution::CarnahanStarling, 0.0, 0.64), 1.0);
  // Lun & Savage: (1 - eps/eps_max)^(-2.5 eps_max), infinite at and beyond eps_max
  EXPECT_NEAR(radialDistribution(RadialDistribution::Lun, 0.32, 0.64), std::pow(0.5, -1.6), 1e-12);
  EXPECT_TRUE(std::isinf(radialDistribution(RadialDistribution::Lun, 0.64, 0.64)));
  EXPECT_TRUE(std::isinf(radialDistribution(RadialDistribution::Lun, 0.70, 0.64)));
  EXPECT_THROW(radialDistributionFromName("percus_yevick"), std::invalid_argument);
  EXPECT_EQ(dissipationFromName("collisional"), Dissipation::Collisional);
  EXPECT_EQ(collisionalPressureFromName("kinetic"), CollisionalPressure::Kinetic);
  EXPECT_EQ(collisionalPressureFromName("kinetic_force"), CollisionalPressure::KineticForce);
}

TEST(Dissipation, JenkinsZhangEffectiveRestitution) {
  const FrictionLaw jz = FrictionLaw::JenkinsZhang;
  EXPECT_DOUBLE_EQ(effectiveRestitution(0.97, 0.0, jz), 0.97);
  EXPECT_NEAR(effectiveRestitution(0.97, 0.35, jz), 0.97 - 0.525 * std::exp(-1.05), 1e-15);
  EXPECT_GE(effectiveRestitution(0.1, 0.3, jz), 0.0);
  EXPECT_EQ(frictionLawFromName("jenkins_zhang"), jz);
}

// The measured law returns the measured points, interpolates between them
// and is held beyond them; friction's share saturates at rough-sphere
// theory's sticking limit (Huthmann & Zippelius 1997, tangential restitution
// 0, at e 0.97: 1 - e_eff^2 = 0.487, DEM 0.493).
TEST(Dissipation, MeasuredFrictionLaw) {
  EXPECT_NEAR(effectiveRestitution(0.97, 0.0), 0.965, 1e-12);
  EXPECT_NEAR(effectiveRestitution(0.97, 0.35), 0.730, 1e-12);
  EXPECT_NEAR(effectiveRestitution(0.97, 2.0), 0.712, 1e-12);
  const double between = effectiveRestitution(0.97, 0.15);
  EXPECT_LT(between, 0.830);
  EXPECT_GT(between, 0.763);
  EXPECT_NEAR(1 - std::pow(effectiveRestitution(0.97, 1.0), 2), 0.487, 0.02);
  // e beyond the table: the normal part scales with 1 - e^2, friction's share is the nearest row's
  const double elastic = effectiveRestitution(1.0, 0.0);
  EXPECT_DOUBLE_EQ(elastic, 1.0);
  for (double e : {0.84, 0.87, 0.9, 0.95, 0.97})
    for (double mu : {0.0, 0.05, 0.35, 0.7}) {
      const double eff = effectiveRestitution(e, mu);
      EXPECT_LT(eff, e) << e << " " << mu;   // the DEM always dissipates more than e alone
      EXPECT_GT(eff, 0.5) << e << " " << mu;
    }
}

TEST(Dissipation, TheCellThetaIsCorrectedForTheFittedParameters) {
  EXPECT_DOUBLE_EQ(unbiasedFluctuationTheta(1.0, 40.0, 4), 40.0 / 36.0);
  EXPECT_DOUBLE_EQ(unbiasedFluctuationTheta(1.0, 3.0, 4), 1.5);   // the mean only
  EXPECT_DOUBLE_EQ(unbiasedFluctuationTheta(1.0, 1.0, 4), 1.0);
}

// The step factor integrates Haff's law exactly: Theta_n = Theta_0 / (1 + a sqrt(Theta_0) t / 2)^2.
TEST(Dissipation, StepFactorIsTheExactSolutionOfHaffsLaw) {
  DissipationOptions o;
  o.model = Dissipation::Collisional;
  const double eps = 0.35, theta0 = 3.33e-3, dt = 2e-4;
  const double a = haffCoefficient(o, eps);
  // a = 8 (1 - e^2) g0 eps / (d sqrt(pi))
  EXPECT_NEAR(a, 8 * (1 - 0.97 * 0.97) * (0.825 / std::pow(0.65, 3)) * eps / (2.5e-3 * std::sqrt(M_PI)), 1e-9 * a);
  double theta = theta0;
  for (int n = 0; n < 2500; ++n) {
    const double f = fluctuationDecayFactor(o, eps, theta, dt);
    theta *= f * f;
  }
  const double haff = theta0 / std::pow(1.0 + 0.5 * a * std::sqrt(theta0) * 0.5, 2);
  EXPECT_NEAR(theta, haff, 1e-10 * haff);
  // nothing to damp, and a cell beyond Lun's divergence loses it all
  EXPECT_EQ(fluctuationDecayFactor(o, eps, 0.0, dt), 1.0);
  EXPECT_EQ(fluctuationDecayFactor(o, 0.0, theta0, dt), 1.0);
  o.g0 = RadialDistribution::Lun;
  EXPECT_EQ(fluctuationDecayFactor(o, 0.65, theta0, dt), 0.0);
  // e = 1: elastic, no loss
  o.restitution = 1.0;
  o.g0 = RadialDistribution::CarnahanStarling;
  EXPECT_EQ(fluctuationDecayFactor(o, eps, theta0, dt), 1.0);
}

// One cell of random particles in a sheared mean flow: the damping keeps the
// cell's momentum and its resolved velocity gradient, and scales the
// fluctuation about the linear field by f, so Theta goes to f^2 Theta.
TEST(Dissipation, ConservesCellMomentumAndShearAndRemovesFluctuationAtTheStatedRate) {
  const Grid g({0, 0, 0}, {0.01, 0.01, 0.01}, {1, 1, 1});
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 0.05);
  test::Particles p;
  for (int i = 0; i < 40; ++i) {
    const Vec3 r = test::uniformPoint(rng, Vec3::Constant(0.0015), Vec3::Constant(0.0085));
    const Vec3 shear(0.0, 0.0, 30.0 * r[1]);   // d u_z / d y = 30 /s
    p.add(r, Vec3(0.1, -0.2, 0.05) + shear + Vec3(normal(rng), normal(rng), normal(rng)),
          i % 2 ? 1.25e-3 : 1.0e-3);   // unequal masses
  }
  std::vector<double> sums(kCellSumStride);
  accumulateCellSums(g, p.view(), sums.data(), nullptr);
  StatisticsOptions so;
  CellFields before(1);
  finaliseCellStatistics(g, sums.data(), so, before);
  ASSERT_GT(before.fluctuationTheta[0], 1e-4);

  DissipationOptions o;
  o.model = Dissipation::Collisional;
  o.reference = FluctuationReference::LinearFit;
  o.restitution = 0.8;
  const double dt = 0.2;   // a long step (eps_s is only 0.02 here), so that f is far from 1
  double f = 0.0;
  fluctuationDecayFactors(o, before, dt, so.minParticlesForGradient, &f);
  ASSERT_LT(f, 0.9);
  ASSERT_GT(f, 0.1);
  const std::uint32_t home[40] = {};
  const double removed = applyDissipation(g, o, before, &f, p.view(), home);

  accumulateCellSums(g, p.view(), sums.data(), nullptr);
  CellFields after(1);
  finaliseCellStatistics(g, sums.data(), so, after);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(after.meanVelocity[a], before.meanVelocity[a], 1e-14) << a;   // momentum
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(after.velocityGradient[3 * a + b], before.velocityGradient[3 * a + b], 1e-10) << a << b;
  }
  EXPECT_NEAR(after.velocityGradient[3 * 1 + 2], 30.0, 10.0);   // the shear is resolved, and kept
  EXPECT_NEAR(after.fluctuationTheta[0], f * f * before.fluctuationTheta[0], 1e-10 * before.fluctuationTheta[0]);
  // and f is Haff's step at the cell's Theta corrected for the fit's 4 parameters (40 particles)
  EXPECT_DOUBLE_EQ(f, fluctuationDecayFactor(o, before.epsS[0], before.fluctuationTheta[0] * 40.0 / 36.0, dt));
  // the energy removed is exactly the fluctuation energy lost: 3/2 M (1 - f^2) Theta
  EXPECT_NEAR(removed, 1.5 * before.mass[0] * (1 - f * f) * before.fluctuationTheta[0], 1e-9 * removed);
}

// A homogeneous box without gas or gravity, elastic frictionless walls, the
// SS stress (zero below eps_min = 0.5): with dissipation its fluctuation
// energy follows Haff's law; without, it keeps it (issue 27's measurement).
double coolingRatio(Dissipation model, FluctuationReference reference = FluctuationReference::Interpolated) {
  const double spacing = 2.735e-3, box = 11 * spacing;   // simple cubic, eps_s = 0.40 for 2.5 mm beads
  const Grid g({0, 0, 0}, {box, box, box}, {3, 3, 3});
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 0.0577);
  test::Particles p;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j)
      for (int k = 0; k < 11; ++k)
        p.add(Vec3(i + 0.5, j + 0.5, k + 0.5) * spacing, Vec3(normal(rng), normal(rng), normal(rng)));
  StepperOptions o;
  for (auto& w : o.walls) {
    w.restitution = 1.0;
    w.friction = 0.0;
  }
  o.dissipation.model = model;
  o.dissipation.reference = reference;
  o.dissipation.restitution = 0.97;
  const auto kinetic = [&] {
    double ke = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) ke += 0.5 * p.mass[i] * p.velocity(i).squaredNorm();
    return ke;
  };
  const double ke0 = kinetic();
  Stepper stepper(g, o);
  for (int s = 0; s < 2500; ++s) stepper.step(p.view(), ParticleForcing{});   // 0.5 s
  return ke0 / kinetic();
}

// Haff's KE(0)/KE(0.5 s) at the box's mean packing. With the linear-fit
// reference the box cools by it within a few per cent (the 4 of ~49 degrees
// of freedom per cell that the fit keeps slow it, the N/(N-4) correction of
// the rate speeds it up). The interpolated reference also relaxes the cells'
// means and gradients, and the box cools about 20% faster than Haff's law at
// the mean packing: CPM's cell packings scatter (the particles have no
// volume of their own), and the rate, convex in eps_s through eps_s g0, is
// higher on average than at the mean (docs/model.md section 7d).
TEST(Dissipation, HomogeneousBoxCoolsByHaffsLaw) {
  DissipationOptions o;
  const double eps = 1331 * sphereVolume(1.25e-3) / std::pow(11 * 2.735e-3, 3);
  const double tauInverse = 0.5 * haffCoefficient(o, eps) * 0.0577;   // 1 / tau = a sqrt(Theta_0) / 2
  const double haff = std::pow(1.0 + 0.5 * tauInverse, 2);            // KE(0) / KE(0.5 s)
  const double fit = coolingRatio(Dissipation::Collisional, FluctuationReference::LinearFit);
  const double interpolated = coolingRatio(Dissipation::Collisional, FluctuationReference::Interpolated);
  std::printf("cooling KE(0)/KE(0.5 s): fit %.3f, interpolated %.3f, Haff %.3f\n", fit, interpolated, haff);
  EXPECT_NEAR(fit, haff, 0.10 * haff);
  EXPECT_GT(interpolated, fit);
  EXPECT_LT(interpolated, 1.25 * haff);
  EXPECT_NEAR(coolingRatio(Dissipation::None), 1.0, 0.01);
}

// The interpolated reference: the total momentum is kept to round-off
// (mapping and interpolation share their weights), a linear velocity field
// away from the walls is not damped, and the energy only goes down.
TEST(Dissipation, InterpolatedReferenceConservesMomentumAndKeepsALinearField) {
  const Grid g({0, 0, 0}, {0.05, 0.05, 0.05}, {5, 5, 5});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 0.05);
  test::Particles p, shear;
  for (int i = 0; i < 600; ++i) {
    const Vec3 r = test::uniformPoint(rng, Vec3::Constant(0.0015), Vec3::Constant(0.0485));
    p.add(r, Vec3(0.2, 0.0, 0.1) + Vec3(normal(rng), normal(rng), normal(rng)), i % 3 ? 1.25e-3 : 1.0e-3);
  }
  // a lattice symmetric about every cell centre, in the shear u_z = 20 y: the
  // interior cells' mapped means are the field at their centres
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 25; ++j)
      for (int k = 0; k < 25; ++k) {
        const Vec3 r = Vec3(i, j, k) * 0.002 + Vec3::Constant(0.001);
        shear.add(r, Vec3(0.0, 0.0, 20.0 * r[1]));
      }
  const auto momentum = [](test::Particles& q) {
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) total += q.mass[i] * q.velocity(i);
    return total;
  };
  DissipationOptions o;
  o.model = Dissipation::Collisional;
  for (test::Particles* q : {&p, &shear}) {
    std::vector<double> sums(kCellSumStride * g.numCells());
    accumulateCellSums(g, q->view(), sums.data(), nullptr);
    CellFields cells(g.numCells());
    finaliseCellStatistics(g, sums.data(), StatisticsOptions{}, cells);
    std::vector<double> f(g.numCells(), 0.5);   // a strong damping everywhere
    std::vector<std::uint32_t> home(q->size());
    for (std::size_t i = 0; i < q->size(); ++i) home[i] = static_cast<std::uint32_t>(g.cellOf(q->x.data() + 3 * i));
    const Vec3 before = momentum(*q);
    const test::Particles start = *q;
    const double removed = applyDissipation(g, o, cells, f.data(), q->view(), home.data());
    EXPECT_NEAR((momentum(*q) - before).norm(), 0.0, 1e-14 * before.norm());
    EXPECT_GT(removed, 0.0);   // random velocities; the shear's near-wall layers (the fold)
    if (q != &shear) continue;
    std::size_t inner = 0;
    for (std::size_t i = 0; i < q->size(); ++i) {
      const Vec3 r = q->position(i);
      if ((r.array() < 0.015).any() || (r.array() > 0.035).any()) continue;   // between interior centres
      ++inner;
      ASSERT_NEAR((q->velocity(i) - start.velocity(i)).norm(), 0.0, 1e-12) << i;
    }
    EXPECT_GT(inner, 1000u);
  }
}

// p_c uniform: no force on any cell, wall cells included; graded in y: -(p_f+ - p_f-) A inside.
TEST(CollisionalPressure, UniformPushesNothingAndAGradientPushesDownIt) {
  const Grid g({0, 0, 0}, {0.015, 0.05, 0.03}, {3, 5, 3});
  std::vector<double> p(g.numCells(), 40.0), eps(g.numCells(), 0.5), force(3 * g.numCells(), 0.0);
  addPressureForces(g, p.data(), eps.data(), force.data());
  for (double f : force) EXPECT_NEAR(f, 0.0, 1e-18);
  const double slope = 20.0;   // d ln p / dy [1/m]
  for (std::size_t c = 0; c < g.numCells(); ++c) p[c] = std::exp(std::log(10.0) + slope * g.cellCentre(c)[1]);
  std::fill(force.begin(), force.end(), 0.0);
  addPressureForces(g, p.data(), eps.data(), force.data());
  Vec3 total = Vec3::Zero();
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    total += Vec3(force[3 * c], force[3 * c + 1], force[3 * c + 2]);
    const auto ijk = g.ijk(c);
    if (ijk[1] == 0 || ijk[1] == 4) continue;
    // p exponential in y: the geometric face means are its values at the faces, so the
    // force is -(p(y + h/2) - p(y - h/2)) A exactly
    const double y = g.cellCentre(c)[1], h = g.spacing(1);
    EXPECT_NEAR(force[3 * c + 1], -(std::exp(std::log(10.0) + slope * (y + h / 2)) -
                                    std::exp(std::log(10.0) + slope * (y - h / 2))) * g.faceArea(1), 1e-12) << c;
    EXPECT_NEAR(force[3 * c], 0.0, 1e-15);
  }
  // a nearly empty cell beside a dense one: the face carries sqrt(p_lo p_hi), not their mean
  std::vector<double> two(2 * 3, 0.0);
  const Grid pairGrid({0, 0, 0}, {0.01, 0.02, 0.01}, {1, 2, 1});
  const double dense = 100.0, sparse = 1e-4;
  std::vector<double> pp = {dense, sparse}, ee = {0.6, 0.001};
  addPressureForces(pairGrid, pp.data(), ee.data(), two.data());
  EXPECT_NEAR(two[4], -pairGrid.faceArea(1) * (sparse - std::sqrt(dense * sparse)), 1e-15);
  // the interior faces cancel: the total is the walls' reaction, (p at the low wall cells - at the high ones) A
  const double wallDifference = (p[g.index(0, 0, 0)] - p[g.index(0, 4, 0)]) * g.faceArea(1) * 9;
  EXPECT_NEAR(total[1], wallDifference, 1e-12);
}

TEST(CollisionalPressure, IsTheCollisionalPartOfKineticTheory) {
  CellFields cells(2);
  cells.epsS = {0.4, 0.0};
  cells.bulkDensity = {0.4 * 2526.0, 0.0};
  cells.fluctuationTheta = {1e-3, 1e-3};
  DissipationOptions o;
  o.restitution = 0.9;
  std::vector<double> pc(2);
  cells.count = {1.0, 1.0};   // one particle: no correction of Theta
  collisionalPressure(o, cells, 4, pc.data());
  const double g0 = 0.8 / std::pow(0.6, 3);
  EXPECT_NEAR(pc[0], 2 * 1.9 * 2526.0 * 0.16 * g0 * 1e-3, 1e-9);
  EXPECT_EQ(pc[1], 0.0);
}

// Lun's g0 diverges at eps_max: above it p_c is g0_stress_max's, and
// continuous across eps_max from the side where Lun's g0 reaches the bound
// (the jump of the old 1e6 cap was what shot particles out of the bed,
// docs/model.md 7d).
TEST(CollisionalPressure, BoundedAboveEpsMaxByG0StressMax) {
  const std::vector<double> eps = {0.60, 0.63, 0.6399, 0.65, 0.80};
  CellFields cells(eps.size());
  cells.epsS = eps;
  cells.bulkDensity.resize(eps.size());
  for (std::size_t c = 0; c < eps.size(); ++c) cells.bulkDensity[c] = eps[c] * 2526.0;
  cells.fluctuationTheta.assign(eps.size(), 1e-4);
  cells.count.assign(eps.size(), 1.0);
  DissipationOptions o;
  o.g0Stress = RadialDistribution::Lun;
  o.epsMax = 0.64;
  std::vector<double> oldCap(eps.size()), bounded(eps.size());
  collisionalPressure(o, cells, 4, oldCap.data());   // default: the cap of every earlier run
  EXPECT_GT(oldCap[3], 1e5);                           // the cliff: 1e5 Pa above eps_max
  o.g0StressMax = 300.0;
  collisionalPressure(o, cells, 4, bounded.data());
  const double perG0 = 2.0 * (1.0 + o.restitution) * 1e-4;   // p_c / (rho_b eps g0)
  EXPECT_NEAR(bounded[0], oldCap[0], 1e-12 * oldCap[0]);      // below the bound: Lun's (g0(0.60) = 112)
  for (std::size_t c = 2; c < eps.size(); ++c)
    EXPECT_NEAR(bounded[c], perG0 * cells.bulkDensity[c] * eps[c] * 300.0, 1e-9 * bounded[c]) << eps[c];
  EXPECT_LT(bounded[3] / bounded[2], 1.04);   // across eps_max: no jump, only eps_s^2's growth
}

}  // namespace
}  // namespace cpm

namespace cpm {
namespace {

// (d3): the face exchange conserves momentum, never adds energy to the cell
// means, follows A mu (U_nb - U_c) / h where it is weak, and is bounded
// by the stick limit where it is strong.
TEST(CollisionalViscosity, ConservesMomentumRelaxesNeighboursAndIsBounded) {
  const Grid g({0, 0, 0}, {0.01, 0.03, 0.01}, {1, 3, 1});
  CellFields cells(3);
  cells.epsS = {0.5, 0.5, 0.5};
  cells.bulkDensity = {0.5 * 2526, 0.5 * 2526, 0.5 * 2526};
  cells.solidsVelocity = {0, 0, 0.1, 0, 0, 0, 0, 0, -0.1};
  const double mass = cells.bulkDensity[0] * g.cellVolume();
  for (double mu : {1e-4, 1e3}) {   // weak, then far past the bound
    std::vector<double> viscosity(3, mu), force(9, 0.0);
    const double dt = 2e-4;
    const std::size_t cut = addViscousExchange(g, viscosity.data(), cells, dt, force.data());
    EXPECT_NEAR(force[2] + force[5] + force[8], 0.0, 1e-15);
    const double expected = mu * g.faceArea(1) / g.spacing(1) * -0.1;   // on cell 0 from cell 1
    const double bound = 0.5 * mass * -0.1 / (6 * dt);
    if (mu < 1.0) {
      EXPECT_EQ(cut, 0u);
      EXPECT_NEAR(force[2], expected, 1e-15);
    } else {
      EXPECT_EQ(cut, 2u);
      EXPECT_NEAR(force[2], bound, 1e-12);
    }
    double before = 0.0, after = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double u = cells.solidsVelocity[3 * c + 2];
      before += 0.5 * mass * u * u;
      after += 0.5 * mass * std::pow(u + dt * force[3 * c + 2] / mass, 2);
    }
    EXPECT_LT(after, before);
  }
}

}  // namespace
}  // namespace cpm
