// Part 1: grid, stencils, mapping with folding, trilinear interpolation (docs/model.md section 4).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "test_helpers.hpp"

namespace cpm {
namespace {

using test::gridHi;
using test::gridLo;

// Random points plus every corner, edge midpoint, face centre and wall-hugging point of the box.
std::vector<Vec3> pointsEverywhere(const Grid& g, std::size_t randomCount) {
  std::mt19937_64 rng(42);
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < randomCount; ++i) pts.push_back(test::uniformPoint(rng, gridLo(g), gridHi(g)));
  const double eps = 1e-3 * g.minSpacing();
  for (int code = 0; code < 27 * 4; ++code) {   // each axis: lo, mid, hi; then nudged inwards by 0, eps, h/4, h/2
    int c = code % 27;
    const int nudge = code / 27;
    Vec3 p;
    for (int a = 0; a < 3; ++a, c /= 3) {
      const double shift = nudge == 0 ? 0.0 : nudge == 1 ? eps : nudge == 2 ? 0.25 * g.spacing(a) : 0.5 * g.spacing(a);
      p[a] = c % 3 == 0 ? g.lo(a) + shift : c % 3 == 2 ? g.hi(a) - shift : 0.5 * (g.lo(a) + g.hi(a));
    }
    pts.push_back(p);
  }
  return pts;
}

TEST(Grid, RejectsEmptyBoxOrNoCells) {
  EXPECT_THROW(Grid({0, 0, 0}, {1, 0, 1}, {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(Grid({0, 0, 0}, {1, 1, 1}, {1, 0, 1}), std::invalid_argument);
}

TEST(Grid, CellIndexIsIPlusNxTimesJPlusNyK) {
  const Grid g = test::table3Grid();
  EXPECT_EQ(g.numCells(), 3u * 15u * 45u);
  EXPECT_EQ(g.index(2, 4, 7), 2u + 3u * (4u + 15u * 7u));
  const auto ijk = g.ijk(g.index(2, 4, 7));
  EXPECT_EQ(ijk[0], 2);
  EXPECT_EQ(ijk[1], 4);
  EXPECT_EQ(ijk[2], 7);
  const Vec3 centre = g.cellCentre(g.index(1, 0, 44));
  EXPECT_NEAR(centre[0], 0.0075, 1e-15);
  EXPECT_NEAR(centre[1], 0.005, 1e-15);
  EXPECT_NEAR(centre[2], 0.445, 1e-15);
  const double p[3] = {0.0075, 0.005, 0.445};
  EXPECT_EQ(g.cellOf(p), g.index(1, 0, 44));
  const double outside[3] = {-1.0, 0.5, 1.0};   // clamped into the grid
  EXPECT_EQ(g.cellOf(outside), g.index(0, 14, 44));
}

TEST(Mapping, MappedVolumeEqualsParticleVolumeEverywhere) {
  for (const Grid& g : {test::table3Grid(), Grid({-1, 2, 0}, {1, 3, 0.5}, {4, 1, 2})}) {
    const auto pts = pointsEverywhere(g, 5000);
    std::vector<double> x, volume;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> radius(0.5e-3, 2e-3);
    for (const Vec3& p : pts) {
      x.insert(x.end(), p.data(), p.data() + 3);
      volume.push_back(sphereVolume(radius(rng)));
    }
    std::vector<ParticleStencil> st(pts.size());
    computeStencils(g, {x.data(), pts.size()}, st.data());
    std::vector<double> eps(g.numCells());
    mapSolidsFraction(g, st.data(), {volume.data(), volume.size()}, eps.data());
    const double mapped = std::accumulate(eps.begin(), eps.end(), 0.0) * g.cellVolume();
    const double total = std::accumulate(volume.begin(), volume.end(), 0.0);
    EXPECT_NEAR(mapped, total, 1e-12 * total);
    // each particle on its own, corners and edges included
    for (std::size_t i = 0; i < pts.size(); ++i) {
      std::vector<double> one(g.numCells(), 0.0);
      mapComponents(g, st[i], &volume[i], 1, one.data(), 1);
      EXPECT_NEAR(std::accumulate(one.begin(), one.end(), 0.0), volume[i], 1e-12 * volume[i]) << "point " << i;
    }
  }
}

TEST(Mapping, WeightsLieInUnitIntervalAndSumToOne) {
  const Grid g = test::table3Grid();
  for (const Vec3& p : pointsEverywhere(g, 2000)) {
    const ParticleStencil s = computeStencil(g, p.data());
    double sum = 0.0;
    forEachCorner(g, s, [&](std::size_t c, double w) {
      EXPECT_LT(c, g.numCells());
      EXPECT_GE(w, 0.0);
      EXPECT_LE(w, 1.0);
      sum += w;
    });
    EXPECT_NEAR(sum, 1.0, 1e-14);
    for (int a = 0; a < 3; ++a) {
      double faceSum = 0.0;
      forEachFaceNode(g, s, a, [&](std::size_t f, double w) {
        EXPECT_LT(f, g.numFaces(a));
        EXPECT_GE(w, 0.0);
        EXPECT_LE(w, 1.0);
        faceSum += w;
      });
      EXPECT_NEAR(faceSum, 1.0, 1e-14);
    }
  }
}

TEST(Mapping, ParticleAtCellCentreMapsOnlyOntoThatCell) {
  const Grid g = test::table3Grid();
  const std::size_t c = g.index(1, 7, 20);
  const Vec3 centre = g.cellCentre(c);
  const ParticleStencil s = computeStencil(g, centre.data());
  double onCell = 0.0;
  forEachCorner(g, s, [&](std::size_t cell, double w) { onCell += cell == c ? w : 0.0; });
  EXPECT_NEAR(onCell, 1.0, 1e-14);
}

TEST(Mapping, GhostWeightIsFoldedOntoTheWallCell) {
  // A particle a quarter cell from the xlo wall: the ghost neighbour folds onto cell 0, so
  // all of the x-weight stays on i = 0 and nothing goes to i = 1.
  const Grid g = test::table3Grid();
  const Vec3 p(0.25 * g.spacing(0), g.cellCentre(g.index(0, 3, 3))[1], g.cellCentre(g.index(0, 3, 3))[2]);
  const ParticleStencil s = computeStencil(g, p.data());
  std::vector<double> w(g.numCells(), 0.0);
  const double one = 1.0;
  mapComponents(g, s, &one, 1, w.data(), 1);
  EXPECT_NEAR(w[g.index(0, 3, 3)], 1.0, 1e-14);
  EXPECT_EQ(w[g.index(1, 3, 3)], 0.0);
}

// f(x) = a + b . x_c on cell centres.
std::vector<double> linearField(const Grid& g, double a, const Vec3& b) {
  std::vector<double> f(g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) f[c] = a + b.dot(g.cellCentre(c));
  return f;
}

TEST(Interpolation, ExactForConstantFieldsEverywhere) {
  const Grid g = test::table3Grid();
  const std::vector<double> f(g.numCells(), 3.25);
  std::vector<double> vec(3 * g.numCells());
  for (std::size_t c = 0; c < g.numCells(); ++c) {
    vec[3 * c] = -1.0;
    vec[3 * c + 1] = 2.0;
    vec[3 * c + 2] = 0.5;
  }
  for (const Vec3& p : pointsEverywhere(g, 2000)) {
    const ParticleStencil s = computeStencil(g, p.data());
    EXPECT_NEAR(interpolateScalar(g, s, f.data()), 3.25, 1e-14);
    EXPECT_TRUE(interpolateVec3(g, s, vec.data()).isApprox(Vec3(-1.0, 2.0, 0.5), 1e-14));
  }
}

TEST(Interpolation, ExactForLinearFieldsInTheInterior) {
  const Grid g = test::table3Grid();
  const Vec3 b(3.0, -2.0, 0.7);
  const auto f = linearField(g, 1.5, b);
  std::mt19937_64 rng(3);
  Vec3 lo, hi;   // between the first and last cell centres
  for (int a = 0; a < 3; ++a) {
    lo[a] = g.lo(a) + 0.5 * g.spacing(a);
    hi[a] = g.hi(a) - 0.5 * g.spacing(a);
  }
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p = test::uniformPoint(rng, lo, hi);
    EXPECT_NEAR(interpolateScalar(g, computeStencil(g, p.data()), f.data()), 1.5 + b.dot(p), 1e-13);
  }
}

TEST(Interpolation, UsesTheWallSideValueWithinHalfACellOfAWall) {
  // Within half a cell of the xlo wall the x-variation is the wall value (zero gradient): the
  // field along x is that of cell 0, not an extrapolation of the interior slope.
  const Grid g = test::table3Grid();
  const Vec3 b(3.0, 0.0, 0.0);
  const auto f = linearField(g, 0.0, b);
  const double xCentre0 = g.lo(0) + 0.5 * g.spacing(0);
  for (double x : {g.lo(0), g.lo(0) + 0.1 * g.spacing(0), g.lo(0) + 0.49 * g.spacing(0)}) {
    const Vec3 p(x, 0.071, 0.2);
    EXPECT_NEAR(interpolateScalar(g, computeStencil(g, p.data()), f.data()), 3.0 * xCentre0, 1e-14);
  }
}

TEST(Interpolation, FaceVectorOfALinearFieldGradientIsExactInside) {
  // The face gradient of a linear field is its constant slope on interior faces.
  const Grid g = test::table3Grid();
  const Vec3 b(3.0, -2.0, 0.7);
  const auto f = linearField(g, 0.0, b);
  FaceVectorField grad;
  grad.resize(g);
  faceGradient(g, f.data(), grad);
  const double* faces[3];
  grad.pointers(faces);
  // a point whose home cell is interior along every axis and more than half a cell from walls
  const Vec3 p(0.0071, 0.0712, 0.2213);
  EXPECT_TRUE(interpolateFaceVector(g, computeStencil(g, p.data()), faces).isApprox(b, 1e-12));
}

}  // namespace
}  // namespace cpm

namespace cpm {
namespace {
TEST(Grid, CellOfAgreesWithTheStencilsHomeCellNextToFaces) {
  // (x - lo) / h and (x - lo) * (1/h) round differently within ulps of a face.
  const Grid g = test::table3Grid();
  int disagreements = 0;
  for (int k = 1; k < g.cells(2); ++k) {
    double z = g.lo(2) + k * g.spacing(2);
    for (int u = 0; u < 4; ++u) z = std::nextafter(z, 0.0);
    for (int u = 0; u < 8; ++u, z = std::nextafter(z, 1.0)) {
      const double p[3] = {0.5 * g.hi(0), 0.5 * g.hi(1), z};
      disagreements += g.cellOf(p) != std::size_t(computeStencil(g, p).homeCell);
    }
  }
  EXPECT_EQ(disagreements, 0);
}
}  // namespace
}  // namespace cpm
