// The particle stencil of section 4 on a PolyMesh (poly_stencil.hpp; issue
// 29): the Grid's weights on a uniform mesh, exact linear interpolation
// between the centres of graded and curved meshes, positive weights that sum
// to one and a mapping that conserves volume on every mesh (the O-grid's
// block corners included), and a uniform packing that maps to a uniform
// eps_s in the cells cut by a cylinder wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "cpm/collision.hpp"
#include "cpm/grid.hpp"
#include "cpm/mapping.hpp"
#include "cpm/poly_operators.hpp"
#include "cpm/poly_stencil.hpp"
#include "cpm/surface_walls.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

const double kH[3] = {0.005, 0.01, 0.01};   // Table 3's cells
Grid blockGrid() { return Grid({0.0, 0.0, 0.0}, {3 * kH[0], 5 * kH[1], 6 * kH[2]}, {3, 5, 6}); }
PolyMesh blockMesh() {
  return PolyMesh(test::hexMesh(3, 5, 6, [](double i, double j, double k) { return Vec3(kH[0] * i, kH[1] * j, kH[2] * k); }));
}

// n points spread uniformly over the mesh's cells (rejection in its box)
std::vector<Vec3> pointsIn(const PolyMesh& mesh, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points;
  while (static_cast<int>(points.size()) < n) {
    const Vec3 p = mesh.lo() + (mesh.hi() - mesh.lo()).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    if (mesh.cellOf(p.data()) >= 0) points.push_back(p);
  }
  return points;
}

// The square-to-disc map's four corner columns: there the lattice's corner
// meets the circle at 180 degrees, a degenerate hexahedron whose centres
// form no block (an n x n map, cell i + n (j + n k)).
bool mapCorner(std::int32_t cell, int n) {
  const int i = cell % n, j = (cell / n) % n;
  return (i == 0 || i == n - 1) && (j == 0 || j == n - 1);
}

bool foldsOrFallsBack(const PolyStencil& s) {
  if (!s.trilinear) return true;
  std::set<std::int32_t> cells(s.cell.begin(), s.cell.begin() + s.size);
  return cells.size() != 8;
}

TEST(PolyStencil, UniformMeshGivesTheGridsWeights) {
  const Grid grid = blockGrid();
  const PolyMesh mesh = blockMesh();
  const PolyStencilMesh stencils(mesh);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> field(grid.numCells());
  for (double& f : field) f = u(rng);
  // the face gradients of section 7a: the Grid's staggered ones, the mesh's along each face's normal
  FaceVectorField onGrid;
  onGrid.resize(grid);
  faceGradient(grid, field.data(), onGrid);
  const double* gridFaces[3];
  onGrid.pointers(gridFaces);
  std::vector<double> onMesh(mesh.numFaces()), reconstructed(3 * mesh.numCells());
  polyFaceNormalGradient(mesh, field.data(), onMesh.data());
  stencils.reconstruct(onMesh.data(), reconstructed.data());
  std::vector<double> gridSums(grid.numCells(), 0.0), meshSums(grid.numCells(), 0.0);
  for (const Vec3& p : pointsIn(mesh, 4000, 7)) {
    const ParticleStencil g = computeStencil(grid, p.data());
    PolyStencil s;
    ASSERT_TRUE(stencils.locate(p.data(), -1, s));
    EXPECT_TRUE(s.trilinear && s.staggered);
    EXPECT_EQ(s.homeCell, g.homeCell);
    double value;
    polyInterpolate<1>(s, field.data(), &value);
    EXPECT_NEAR(value, interpolateScalar(grid, g, field.data()), 1e-14);
    const Vec3 gradient = stencils.faceVector(s, onMesh.data(), reconstructed.data());
    const Vec3 expected = interpolateFaceVector(grid, g, gridFaces);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(gradient[a], expected[a], 1e-11) << a;   // |grad| ~ 400 per m
    const double volume = 1e-9 * (1.0 + u(rng));
    mapComponents(grid, g, &volume, 1, gridSums.data(), 1);
    polyMap<1, 1>(s, &volume, meshSums.data());
  }
  for (std::size_t c = 0; c < grid.numCells(); ++c) EXPECT_NEAR(meshSums[c], gridSums[c], 1e-21) << c;
}

TEST(PolyStencil, LinearFieldsAreExactBetweenCentres) {
  // Trilinear weights in the hexahedron of the centres reproduce a linear
  // field wherever the block has 8 cells, however graded or curved.
  const Vec3 slope(3.0, -2.0, 5.0);
  for (const auto& [data, corners] : {std::pair{test::hexMesh(8, 5, 7, test::gradedBox(8, 5, 7)), false},
                                      std::pair{test::hexMesh(10, 10, 4, test::cylinder(10, 4, 0.03, 0.04)), true}}) {
    const PolyMesh mesh(data);
    const PolyStencilMesh stencils(mesh);
    std::vector<double> field(mesh.numCells());
    for (std::size_t c = 0; c < mesh.numCells(); ++c) field[c] = 1.0 + slope.dot(mesh.cellCentre(c));
    int inside = 0, exact = 0;
    for (const Vec3& p : pointsIn(mesh, 3000, 5)) {
      PolyStencil s;
      ASSERT_TRUE(stencils.locate(p.data(), -1, s));
      EXPECT_TRUE(s.trilinear || (corners && mapCorner(s.homeCell, 10)));
      if (foldsOrFallsBack(s)) continue;
      ++inside;
      double value;
      polyInterpolate<1>(s, field.data(), &value);
      exact += std::abs(value - (1.0 + slope.dot(p))) < 1e-12;
    }
    EXPECT_GT(inside, 300);
    EXPECT_EQ(exact, inside);
  }
}

TEST(PolyStencil, FaceGradientOfALinearFieldIsExactOnAGradedMesh) {
  // The graded box's faces are orthogonal, so the face-normal gradients of
  // a linear field are exact, and so is their staggered interpolation
  // wherever no face of the stencil is on the boundary (zero gradient there).
  const Vec3 slope(3.0, -2.0, 5.0);
  const PolyMesh mesh(test::hexMesh(8, 5, 7, test::gradedBox(8, 5, 7)));
  const PolyStencilMesh stencils(mesh);
  std::vector<double> field(mesh.numCells()), g(mesh.numFaces()), reconstructed(3 * mesh.numCells());
  for (std::size_t c = 0; c < mesh.numCells(); ++c) field[c] = slope.dot(mesh.cellCentre(c));
  polyFaceNormalGradient(mesh, field.data(), g.data());
  stencils.reconstruct(g.data(), reconstructed.data());
  int interior = 0;
  for (const Vec3& p : pointsIn(mesh, 3000, 9)) {
    PolyStencil s;
    ASSERT_TRUE(stencils.locate(p.data(), -1, s));
    ASSERT_TRUE(s.staggered);
    bool boundary = false;
    for (const auto& faces : s.face)
      for (std::int32_t f : faces) boundary = boundary || static_cast<std::size_t>(f) >= mesh.numInternalFaces();
    if (boundary) continue;
    ++interior;
    const Vec3 at = stencils.faceVector(s, g.data(), reconstructed.data());
    EXPECT_LT((at - slope).norm(), 1e-9 * slope.norm());
  }
  EXPECT_GT(interior, 300);
}

TEST(PolyStencil, TheKeyRebuildsTheStencilOnCurvedMeshes) {
  // stencilFromKey (the collision update's stencil from the mapping's key)
  // gives stencil()'s weights and staggered faces, bit for bit, on the
  // curved one-block cylinder and the O-grid (fallbacks included).
  for (const PolyMeshData& data : {test::hexMesh(10, 10, 4, test::cylinder(10, 4, 0.03, 0.04)),
                                   test::oGridCylinder(4, 3, 4, 0.03, 0.04)}) {
    const PolyMesh mesh(data);
    const PolyStencilMesh stencils(mesh);
    int keyed = 0;
    for (const Vec3& p : pointsIn(mesh, 3000, 23)) {
      const long c = mesh.cellOf(p.data());
      PolyStencil full, weightsOnly, fromKey;
      PolyStencilKey key;
      stencils.stencil(static_cast<std::size_t>(c), p.data(), full, true);
      stencils.stencil(static_cast<std::size_t>(c), p.data(), weightsOnly, false, &key);
      stencils.stencilFromKey(static_cast<std::size_t>(c), p.data(), key, fromKey);
      keyed += key.block >= 0;
      ASSERT_EQ(fromKey.size, full.size);
      ASSERT_EQ(fromKey.staggered, full.staggered);
      for (int q = 0; q < full.size; ++q) {
        EXPECT_EQ(fromKey.cell[q], full.cell[q]);
        EXPECT_EQ(fromKey.weight[q], full.weight[q]);
        EXPECT_EQ(weightsOnly.weight[q], full.weight[q]);
      }
      if (full.staggered)
        for (int d = 0; d < 3; ++d)
          for (int q = 0; q < 8; ++q) {
            EXPECT_EQ(fromKey.face[d][q], full.face[d][q]);
            EXPECT_EQ(fromKey.faceWeight[d][q], full.faceWeight[d][q]);
          }
      EXPECT_EQ((fromKey.normalsInverse - full.normalsInverse).norm(), 0.0);
    }
    EXPECT_GT(keyed, 2500);
  }
}

TEST(PolyStencil, FaceVectorOfExactFaceValuesIsExactOnCurvedMeshes) {
  // The face-staggered interpolation itself, on meshes whose face normals
  // vary across a block (the normals' matrix solved per point): given each
  // face's exact normal component of a uniform vector, it returns that
  // vector at every point, staggered or (at the O-grid's corners) through
  // the reconstruction. What the face values of a gradient are on a skewed
  // mesh is the normal gradient's business: the uncorrected one of section
  // 7a is off by up to the full gradient on the one-block cylinder's corner
  // cells (docs/cpm-core.md "Meshes").
  const Vec3 vector(3.0, -2.0, 5.0);
  for (const PolyMeshData& data : {test::hexMesh(10, 10, 4, test::cylinder(10, 4, 0.03, 0.04)),
                                   test::oGridCylinder(4, 3, 4, 0.03, 0.04)}) {
    const PolyMesh mesh(data);
    const PolyStencilMesh stencils(mesh);
    std::vector<double> g(mesh.numFaces()), reconstructed(3 * mesh.numCells());
    for (std::size_t f = 0; f < mesh.numFaces(); ++f) g[f] = vector.dot(mesh.faceArea(f).normalized());
    stencils.reconstruct(g.data(), reconstructed.data());
    int staggered = 0, varying = 0;
    for (const Vec3& p : pointsIn(mesh, 3000, 29)) {
      PolyStencil s;
      ASSERT_TRUE(stencils.locate(p.data(), -1, s));
      staggered += s.staggered;
      varying += s.staggered && (s.normalsInverse - Eigen::Matrix3d::Identity()).norm() > 1e-3;
      EXPECT_LT((stencils.faceVector(s, g.data(), reconstructed.data()) - vector).norm(), 1e-12 * vector.norm());
    }
    EXPECT_GT(staggered, 2000);
    EXPECT_GT(varying, 500);   // the normals do vary: the per-point solve is tested
  }
}

TEST(PolyStencil, WeightsArePositiveSumToOneAndTheMappingConservesVolume) {
  // fallbacks: none on the graded box, only in the map's corner columns on
  // the one-block cylinder, and some at the O-grid's block corners
  enum class Fallbacks { None, MapCorners, BlockCorners };
  struct Case { const char* name; PolyMeshData data; Fallbacks fallbacks; };
  const std::vector<Case> cases = {{"graded", test::hexMesh(8, 5, 7, test::gradedBox(8, 5, 7)), Fallbacks::None},
                                   {"cylinder", test::hexMesh(10, 10, 4, test::cylinder(10, 4, 0.03, 0.04)), Fallbacks::MapCorners},
                                   {"o-grid", test::oGridCylinder(4, 3, 4, 0.03, 0.04), Fallbacks::BlockCorners}};
  for (const Case& k : cases) {
    const PolyMesh mesh(k.data);
    const PolyStencilMesh stencils(mesh);
    std::vector<double> sums(mesh.numCells(), 0.0);
    double total = 0.0;
    int fallbacks = 0;
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(0.5, 1.5);
    for (const Vec3& p : pointsIn(mesh, 20000, 11)) {
      PolyStencil s;
      ASSERT_TRUE(stencils.locate(p.data(), -1, s)) << k.name;
      double sum = 0.0;
      for (int q = 0; q < s.size; ++q) {
        EXPECT_GE(s.weight[q], 0.0) << k.name;
        sum += s.weight[q];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << k.name;
      fallbacks += !s.trilinear && !(k.fallbacks == Fallbacks::MapCorners && mapCorner(s.homeCell, 10));
      const double volume = 1e-9 * u(rng);
      total += volume;
      polyMap<1, 1>(s, &volume, sums.data());
    }
    double mapped = 0.0;
    for (double v : sums) mapped += v;
    EXPECT_NEAR(mapped, total, 1e-13 * total) << k.name;
    if (k.fallbacks == Fallbacks::BlockCorners)
      EXPECT_GT(fallbacks, 0) << k.name;
    else
      EXPECT_EQ(fallbacks, 0) << k.name;
  }
}

TEST(PolyStencil, OGridBlockCornersTakeTheCellsAroundTheirEdge) {
  // At a corner of the O-grid's square three cells meet each edge: no 2 x 2
  // x 2 block, so the weights are inverse distance over the cells of the
  // vertex, and an interpolated field stays within their values.
  const PolyMesh mesh(test::oGridCylinder(4, 3, 4, 0.03, 0.04));
  const PolyStencilMesh stencils(mesh);
  std::vector<double> field(mesh.numCells());
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& f : field) f = u(rng);
  int corners = 0;
  for (int k = 0; k < 200; ++k) {
    // about the square's corner (R/2, R/2), mid-height
    const Vec3 p(0.015 + 0.002 * u(rng), 0.015 + 0.002 * u(rng), 0.02 + 0.004 * u(rng));
    PolyStencil s;
    ASSERT_TRUE(stencils.locate(p.data(), -1, s));
    if (s.trilinear) continue;
    ++corners;
    EXPECT_EQ(s.size, 6);   // three cells about the edge, two layers
    double value, lo = 1e300, hi = -1e300;
    polyInterpolate<1>(s, field.data(), &value);
    for (int q = 0; q < s.size; ++q) {
      lo = std::min(lo, field[s.cell[q]]);
      hi = std::max(hi, field[s.cell[q]]);
    }
    EXPECT_GE(value, lo);
    EXPECT_LE(value, hi);
  }
  EXPECT_GT(corners, 20);
}

TEST(PolyStencil, StencilVolumesAreTheCellVolumesOnAUniformMesh) {
  // With Table 3's walls at the box's faces and a reach of r, W_c is
  // V_c (1 - r/h) along each axis with a wall at the cell, as the Grid's
  // WallPacking::Reachable reads a wall cell; without the band, V_c.
  const Grid grid = blockGrid();
  const PolyMesh mesh = blockMesh();
  const PolyStencilMesh stencils(mesh);
  const std::vector<double> plain = stencilVolumes(stencils, {}, 0.0);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) EXPECT_NEAR(plain[c] / mesh.cellVolume(c), 1.0, 1e-13) << c;
  const double r = 1.25e-3;
  std::vector<SurfaceWall> walls;
  for (const char* plane : {"xplane", "yplane", "zplane"})
    for (bool above : {true, false}) {
      const int a = plane[0] - 'x';
      walls.push_back(primitiveWall(plane, {above ? 0.0 : grid.hi(a)}, above));
    }
  const std::vector<double> banded = stencilVolumes(stencils, walls, r);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    const auto ijk = grid.ijk(c);
    double expected = mesh.cellVolume(c);
    for (int a = 0; a < 3; ++a)
      if (ijk[a] == 0 || ijk[a] == grid.cells(a) - 1) expected *= 1.0 - r / grid.spacing(a);
    EXPECT_NEAR(banded[c] / expected, 1.0, 0.005) << c;   // the lattice of 16^3
  }
}

TEST(PolyStencil, UniformCentresMapToOnePackingOnAnOGridCylinder) {
  // Centres spread uniformly over where they can be in a closed can on the
  // O-grid. Over the stencil volume W_c every cell reads the one packing:
  // the rim and floor cells as the bulk, the square's corners as the cells
  // where the blocks meet. Over V_c (or V_c f_c, f_c the reachable fraction)
  // the cells read what their weights collect from their neighbours: the
  // square's corners about a quarter low.
  const double R = 0.03, H = 0.03, r = 1.25e-3;
  const PolyMesh mesh(test::oGridCylinder(6, 4, 5, R, H));
  const PolyStencilMesh stencils(mesh);
  const std::vector<SurfaceWall> walls = {primitiveWall("zcylinder", {R, 0.0, 0.0}), primitiveWall("zplane", {0.0}, true),
                                          primitiveWall("zplane", {H}, false)};
  const std::vector<double> W = stencilVolumes(stencils, walls, r);
  const std::vector<double> f = reachableFractions(mesh, walls, r);
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> mapped(mesh.numCells(), 0.0), variance(mesh.numCells(), 0.0);
  const int centres = 1000000;
  PolyStencil s;
  for (int placed = 0; placed < centres;) {
    const Vec3 p((R - r) * u(rng), (R - r) * u(rng), 0.5 * H + (0.5 * H - r) * u(rng));
    if (p.head<2>().norm() > R - r) continue;
    ASSERT_TRUE(stencils.locate(p.data(), -1, s));
    const double one = 1.0;
    polyMap<1, 1>(s, &one, mapped.data());
    for (int q = 0; q < s.size; ++q) variance[s.cell[q]] += s.weight[q] * s.weight[q];   // Poisson: sum of w^2
    ++placed;
  }
  const double density = centres / (M_PI * (R - r) * (R - r) * (H - 2 * r));
  double worst = 0.0, worstPlain = 0.0, wall = 0.0;
  int wallCells = 0;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    const double reading = mapped[c] / (density * W[c]);
    worst = std::max(worst, std::abs(mapped[c] - density * W[c]) / std::sqrt(variance[c]));   // in sigmas
    worstPlain = std::max(worstPlain, std::abs(mapped[c] / (density * mesh.cellVolume(c) * f[c]) - 1.0));
    if (f[c] < 1.0) {
      wall += reading;
      ++wallCells;
    }
  }
  ASSERT_GT(wallCells, 50);
  EXPECT_NEAR(wall / wallCells, 1.0, 0.005);   // no bias at the curved wall
  EXPECT_LT(worst, 5.0);                      // every cell: the one packing, to its counting noise
  EXPECT_GT(worstPlain, 0.2);                 // which V_c f_c has
}

}  // namespace
}  // namespace cpm
