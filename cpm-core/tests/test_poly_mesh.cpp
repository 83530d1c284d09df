// The polyhedral mesh of issue 29 (poly_mesh.hpp; docs/cpm-core.md, "Meshes"):
// OpenFOAM's geometry on graded and curved hexahedra, and point location.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "cpm/grid.hpp"
#include "cpm/poly_mesh.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

using test::cylinder;
using test::gradedBox;
using test::hexMesh;

TEST(PolyMesh, UnitCubeInEightCellsHasOpenFoamsGeometry) {
  const PolyMesh mesh(hexMesh(2, 2, 2, [](double i, double j, double k) { return Vec3(0.5 * i, 0.5 * j, 0.5 * k); }));
  ASSERT_EQ(mesh.numCells(), 8u);
  EXPECT_EQ(mesh.numInternalFaces(), 12u);
  EXPECT_EQ(mesh.numFaces(), 36u);
  for (std::size_t c = 0; c < 8; ++c) {
    EXPECT_NEAR(mesh.cellVolume(c), 0.125, 1e-15);
    const Vec3 expected(0.25 + 0.5 * (c % 2), 0.25 + 0.5 * ((c / 2) % 2), 0.25 + 0.5 * (c / 4));
    EXPECT_LT((mesh.cellCentre(c) - expected).norm(), 1e-15) << c;
    const double p[3] = {expected[0], expected[1], expected[2]};
    EXPECT_EQ(mesh.cellOf(p), static_cast<long>(c));
  }
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) EXPECT_NEAR(mesh.faceArea(f).norm(), 0.25, 1e-15);
}

// Each face's normal leaves its owner: the owner's centre is behind every
// face plane, and the neighbour's in front.
TEST(PolyMesh, FaceNormalsPointOutOfTheOwner) {
  const PolyMesh mesh(hexMesh(6, 6, 3, cylinder(6, 3, 0.05, 0.1)));
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3 s = mesh.faceArea(f), cf = mesh.faceCentre(f);
    EXPECT_LT(s.dot(mesh.cellCentre(mesh.owner(f)) - cf), 0.0) << f;
    if (f < mesh.numInternalFaces()) EXPECT_GT(s.dot(mesh.cellCentre(mesh.neighbour(f)) - cf), 0.0) << f;
  }
}

// The cell volumes add up to the volume the boundary encloses (Gauss:
// V = 1/3 sum_boundary C_f . S_f), on curved cells with non-planar faces,
// and to the exact box on a graded mesh.
TEST(PolyMesh, CellVolumesFillTheDomain) {
  for (const auto& [name, data] : {std::pair<const char*, PolyMeshData>{"graded", hexMesh(7, 3, 9, gradedBox(7, 3, 9))},
                                   {"cylinder", hexMesh(8, 8, 4, cylinder(8, 4, 0.05, 0.1))}}) {
    const PolyMesh mesh(data);
    double cells = 0.0, enclosed = 0.0;
    for (std::size_t c = 0; c < mesh.numCells(); ++c) {
      EXPECT_GT(mesh.cellVolume(c), 0.0);
      cells += mesh.cellVolume(c);
    }
    for (std::size_t f = mesh.numInternalFaces(); f < mesh.numFaces(); ++f)
      enclosed += mesh.faceCentre(f).dot(mesh.faceArea(f)) / 3.0;
    EXPECT_NEAR(cells, enclosed, 1e-12 * enclosed) << name;
    if (std::string(name) == "graded") EXPECT_NEAR(cells, 0.1 * 0.05 * 0.2, 1e-15) << name;
    else EXPECT_NEAR(cells, M_PI * 0.05 * 0.05 * 0.1, 0.05 * M_PI * 0.05 * 0.05 * 0.1) << name;   // the polygon's area
  }
}

// Every point of the domain is in the cell the search returns, that cell is
// the one a brute-force face-plane test finds, and the walk from any hint
// agrees with the search.
TEST(PolyMesh, LocatesPointsInCurvedAndGradedCells) {
  for (const auto& data : {hexMesh(7, 3, 9, gradedBox(7, 3, 9)), hexMesh(10, 10, 5, cylinder(10, 5, 0.05, 0.1))}) {
    const PolyMesh mesh(data);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int inside = 0;
    for (int n = 0; n < 4000; ++n) {
      // a random point of a random cell: a convex combination of its centre and a face centre
      const std::size_t c = static_cast<std::size_t>(unit(rng) * mesh.numCells()) % mesh.numCells();
      const std::int64_t* f = mesh.cellFacesBegin(c) + static_cast<int>(unit(rng) * 6) % 6;
      const double s = 0.98 * unit(rng);
      const Vec3 x = (1.0 - s) * mesh.cellCentre(c) + s * mesh.faceCentre(*f);
      const double p[3] = {x[0], x[1], x[2]};
      const long found = mesh.cellOf(p);
      ASSERT_GE(found, 0) << "point " << x.transpose() << " of cell " << c;
      EXPECT_TRUE(mesh.contains(static_cast<std::size_t>(found), p));
      EXPECT_EQ(found, static_cast<long>(c)) << "a point 98% of the way to a face is in its own cell";
      for (long hint : {0L, static_cast<long>(mesh.numCells() - 1), found}) EXPECT_EQ(mesh.cellOf(p, hint), found);
      int holders = 0;
      for (std::size_t q = 0; q < mesh.numCells(); ++q) holders += mesh.contains(q, p);
      EXPECT_EQ(holders, 1);
      ++inside;
    }
    EXPECT_EQ(inside, 4000);
  }
}

// A ball of the inside depth's radius about a point is in the point's cell
// (what lets the divided mapping skip the search of a particle's parts).
TEST(PolyMesh, BallOfTheInsideDepthIsInTheCell) {
  const PolyMesh mesh(hexMesh(10, 10, 5, cylinder(10, 5, 0.05, 0.1)));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const std::size_t c = static_cast<std::size_t>(unit(rng) * mesh.numCells()) % mesh.numCells();
    const std::int64_t* f = mesh.cellFacesBegin(c) + static_cast<int>(unit(rng) * 6) % 6;
    const Vec3 x = mesh.cellCentre(c) + 0.9 * unit(rng) * (mesh.faceCentre(*f) - mesh.cellCentre(c));
    const double depth = mesh.insideDepth(c, x.data());
    ASSERT_GT(depth, 0.0);
    for (int k = 0; k < 20; ++k) {
      Vec3 dir(normal(rng), normal(rng), normal(rng));
      const Vec3 y = x + 0.999 * depth * dir.normalized();
      EXPECT_TRUE(mesh.contains(c, y.data()));
    }
    // and a point of another cell is less deep than 0 in this one
    const double beyond[3] = {mesh.faceCentre(*f)[0] + 0.01 * (mesh.faceCentre(*f) - mesh.cellCentre(c))[0],
                              mesh.faceCentre(*f)[1] + 0.01 * (mesh.faceCentre(*f) - mesh.cellCentre(c))[1],
                              mesh.faceCentre(*f)[2] + 0.01 * (mesh.faceCentre(*f) - mesh.cellCentre(c))[2]};
    EXPECT_LT(mesh.insideDepth(c, beyond), 0.0);
  }
}

TEST(PolyMesh, PointsOutsideTheMeshAreInNoCell) {
  const PolyMesh mesh(hexMesh(10, 10, 5, cylinder(10, 5, 0.05, 0.1)));
  // outside the curved wall but inside the bounding box (near the square's corner), above the top, NaN
  const double corner[3] = {0.048, 0.048, 0.05}, above[3] = {0.0, 0.0, 0.1001}, nan[3] = {NAN, 0.0, 0.0};
  for (const double* p : {corner, above, nan}) {
    EXPECT_EQ(mesh.cellOf(p), -1);
    EXPECT_EQ(mesh.cellOf(p, 17), -1);
  }
}

// A walk that leaves the mesh names the boundary face it left through, one
// whose plane the point is beyond (on a convex domain: the point is outside).
TEST(PolyMesh, WalkOutOfTheMeshNamesItsExitFace) {
  const PolyMesh mesh(hexMesh(4, 4, 4, [](double i, double j, double k) { return Vec3(0.25 * i, 0.25 * j, 0.25 * k); }));
  const double beyondTop[3] = {0.6, 0.4, 1.1};
  std::int64_t exit = -2;
  EXPECT_EQ(mesh.walk(beyondTop, 0, &exit), -1);
  ASSERT_GE(exit, static_cast<std::int64_t>(mesh.numInternalFaces()));
  EXPECT_NEAR(mesh.faceCentre(exit)[2], 1.0, 1e-15);   // the top, the plane p is furthest beyond
  EXPECT_GT(mesh.faceArea(exit).dot(Eigen::Map<const Vec3>(beyondTop) - mesh.faceCentre(exit)), 0.0);
  const double inside[3] = {0.9, 0.9, 0.9};
  EXPECT_EQ(mesh.walk(inside, 0, &exit, 12), 63);
  EXPECT_EQ(exit, -1);
}

TEST(PolyMesh, UniformLocatorIsTheGridInsideAndNoCellOutside) {
  const Grid grid({0, 0, 0}, {0.015, 0.15, 0.45}, {3, 15, 45});
  const UniformLocator locate(grid);
  EXPECT_EQ(locate.numCells(), grid.numCells());
  const double in[3] = {0.012, 0.071, 0.449}, out[3] = {0.012, -1e-9, 0.2};
  EXPECT_EQ(locate.cellOf(in), static_cast<long>(grid.cellOf(in)));
  EXPECT_EQ(locate.cellOf(out), -1);
  // the same mesh as polyhedra: the same cells
  const PolyMesh mesh(hexMesh(3, 15, 45, [](double i, double j, double k) { return Vec3(0.005 * i, 0.01 * j, 0.01 * k); }));
  EXPECT_EQ(mesh.cellOf(in), locate.cellOf(in));
}

TEST(PolyMesh, RejectsInconsistentData) {
  PolyMeshData good = hexMesh(2, 2, 2, [](double i, double j, double k) { return Vec3(i, j, k); });
  auto expectThrowNaming = [](PolyMeshData d, const std::string& what) {
    try {
      PolyMesh mesh(std::move(d));
      ADD_FAILURE() << "no error for " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  PolyMeshData d = good;
  d.facePoints[5] = 1000;
  expectThrowNaming(d, "names point 1000");
  d = good;
  d.faceStart.pop_back();
  expectThrowNaming(d, "faceStart");
  d = good;
  d.neighbour[0] = d.owner[0];
  expectThrowNaming(d, "internal face 0");
  d = good;
  d.points.pop_back();
  expectThrowNaming(d, "3 numbers per point");
}

}  // namespace
}  // namespace cpm
