// Hard-sphere walls of any shape (surface_walls.hpp; docs/model.md section 9,
// eqs. 31-32; issue 29): cylinders, planes of any orientation, STL triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <fstream>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>

#include "cpm/grid.hpp"
#include "cpm/surface_walls.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

constexpr double kRadius = 1.25e-3;   // Table 3 beads

// ErgunTestMPI's wall: `primitive type 1 zcylinder 0.0069 0 0`, here off the origin.
SurfaceWall tube(const WallParameters& w = {}) { return primitiveWall("zcylinder", {0.0069, 0.001, -0.002}, true, w); }

TEST(SurfaceWalls, CylinderImpactFollowsEqs31And32) {
  const WallParameters w;   // Table 3: e_w 0.97, mu_w 0.35, beta0 0
  const SurfaceWall wall = tube(w);
  const double angle = 0.7;
  const Vec3 outward(std::cos(angle), std::sin(angle), 0.0);
  const Vec3 azimuthal(-std::sin(angle), std::cos(angle), 0.0), axial(0, 0, 1);
  const Vec3 centre(0.001, -0.002, 0.03);
  const double vn = 0.4;   // towards the wall
  // sticking: |v_t| below mu (1+e) |v_n| / (2/7) = 0.965
  {
    Vec3 r = centre + (0.0069 - 0.9 * kRadius) * outward;
    Vec3 v = vn * outward + 0.3 * azimuthal - 0.2 * axial;
    ASSERT_EQ(applySurfaceWallsToParticle({wall}, r.data(), v.data(), kRadius), 1);
    EXPECT_NEAR(v.dot(outward), -0.97 * vn, 1e-14);                       // eq. 31
    EXPECT_NEAR(v.dot(azimuthal), 5.0 / 7.0 * 0.3, 1e-14);                // eq. 32, sticking
    EXPECT_NEAR(v.dot(axial), -5.0 / 7.0 * 0.2, 1e-14);
    EXPECT_NEAR((r - centre).head<2>().norm(), 0.0069 - kRadius, 1e-15);  // back to contact
    EXPECT_NEAR(r[2], 0.03, 1e-15);
  }
  // sliding: |v_t| = 2 > 0.965
  {
    Vec3 r = centre + (0.0069 - 0.5 * kRadius) * outward;
    const Vec3 tangential = 1.6 * azimuthal + 1.2 * axial;
    Vec3 v = vn * outward + tangential;
    ASSERT_EQ(applySurfaceWallsToParticle({wall}, r.data(), v.data(), kRadius), 1);
    const Vec3 expected = -0.97 * vn * outward + tangential * (1.0 - 0.35 * 1.97 * vn / 2.0);
    EXPECT_LT((v - expected).norm(), 1e-14);
  }
  // moving away from the wall: no impact, only put back to contact
  {
    Vec3 r = centre + (0.0069 - 0.5 * kRadius) * outward;
    Vec3 v = -vn * outward;
    EXPECT_EQ(applySurfaceWallsToParticle({wall}, r.data(), v.data(), kRadius), 0);
    EXPECT_LT((v + vn * outward).norm(), 1e-15);
    EXPECT_NEAR((r - centre).head<2>().norm(), 0.0069 - kRadius, 1e-15);
  }
}

TEST(SurfaceWalls, ParticleNeverLeavesACappedCylinder) {
  // A bead in a closed can (the tube, a floor and a lid) under gravity and
  // random kicks of up to 2 m/s per step: after every step its centre is at
  // least its radius inside every wall.
  const double height = 0.05;
  const std::vector<SurfaceWall> walls = {tube(), primitiveWall("zplane", {0.0}, true),
                                          primitiveWall("zplane", {height}, false)};
  std::mt19937_64 rng(29);
  std::normal_distribution<double> kick(0.0, 0.7);
  Vec3 r(0.001, -0.002, 0.02), v(0.3, -0.2, 0.0);
  const double dt = 2e-4;
  std::size_t impacts = 0;
  double worst = 1.0;
  for (int step = 0; step < 100000; ++step) {
    v += Vec3(kick(rng), kick(rng), kick(rng) - 9.81 * dt);
    r += dt * v;
    impacts += applySurfaceWallsToParticle(walls, r.data(), v.data(), kRadius);
    const double radial = 0.0069 - kRadius - Vec3(r[0] - 0.001, r[1] + 0.002, 0.0).norm();
    worst = std::min({worst, radial, r[2] - kRadius, height - kRadius - r[2]});
  }
  EXPECT_GT(impacts, 1000u);      // it did meet the walls, many times
  EXPECT_GE(worst, -1e-15);       // and never left
}

TEST(SurfaceWalls, ElasticFrictionlessCylinderKeepsTheSpeed) {
  WallParameters smooth;
  smooth.restitution = 1.0;
  smooth.friction = 0.0;
  const std::vector<SurfaceWall> walls = {tube(smooth)};
  Vec3 r(0.002, -0.001, 0.0), v(0.7, 0.45, 0.1);
  const double speed = v.norm();
  int impacts = 0;
  for (int step = 0; step < 20000; ++step) {
    r += 2e-4 * v;
    impacts += applySurfaceWallsToParticle(walls, r.data(), v.data(), kRadius);
  }
  EXPECT_GT(impacts, 100);
  EXPECT_NEAR(v.norm(), speed, 1e-12);
  EXPECT_NEAR(v[2], 0.1, 1e-12);   // no friction: the axial motion is untouched
}

TEST(SurfaceWalls, ParticlesOutsideACylinderBounceOffIt) {
  // an immersed tube: the particles are outside it
  SurfaceWall rod = tube();
  rod.particlesInside = false;
  const Vec3 inward(-1, 0, 0);   // towards the axis from +x
  Vec3 r(0.001 + 0.0069 + 0.5 * kRadius, -0.002, 0.0), v = 0.5 * inward;
  ASSERT_EQ(applySurfaceWallsToParticle({rod}, r.data(), v.data(), kRadius), 1);
  EXPECT_NEAR(v[0], 0.97 * 0.5, 1e-15);
  EXPECT_NEAR(r[0], 0.001 + 0.0069 + kRadius, 1e-15);
}

TEST(SurfaceWalls, AxisPlanesAreTheBoxWalls) {
  // The six planes of a box give what the uniform grid's walls give.
  const Grid grid({0.0, 0.0, 0.0}, {0.015, 0.15, 0.45}, {3, 15, 45});
  const WallSet box{};
  std::vector<SurfaceWall> planes;
  for (int a = 0; a < 3; ++a) {
    const std::string name = std::string(1, "xyz"[a]) + "plane";
    planes.push_back(primitiveWall(name, {grid.lo(a)}, true));
    planes.push_back(primitiveWall(name, {grid.hi(a)}, false));
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    Vec3 r0, v0;
    for (int a = 0; a < 3; ++a) {   // near a wall or two, often overlapping
      const double span = grid.hi(a) - grid.lo(a);
      r0[a] = unit(rng) > 0 ? grid.lo(a) + 2 * kRadius * (1 + unit(rng)) : grid.hi(a) - 2 * kRadius * (1 + unit(rng));
      if (unit(rng) > 0.5) r0[a] = grid.lo(a) + 0.5 * span;
      v0[a] = unit(rng);
    }
    Vec3 rBox = r0, vBox = v0, rPlanes = r0, vPlanes = v0;
    const int nBox = applyWallsToParticle(grid, box, rBox.data(), vBox.data(), kRadius);
    const int nPlanes = applySurfaceWallsToParticle(planes, rPlanes.data(), vPlanes.data(), kRadius);
    ASSERT_EQ(nBox, nPlanes);
    EXPECT_LT((rBox - rPlanes).norm(), 1e-15);
    EXPECT_LT((vBox - vPlanes).norm(), 1e-15);
  }
}

TEST(SurfaceWalls, NearestPointOnTriangleIsTheNearestOfItsPoints) {
  const Vec3 a(0, 0, 0), b(1, 0.2, 0), c(0.3, 1, 0.4);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0), p(-1.0, 2.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3 x(p(rng), p(rng), p(rng));
    const Vec3 q = nearestPointOnTriangle(x, a, b, c);
    // q is on the triangle ...
    const Vec3 n = (b - a).cross(c - a).normalized();
    EXPECT_NEAR(n.dot(q - a), 0.0, 1e-12);
    // ... and no sampled point of it is nearer
    for (int s = 0; s < 200; ++s) {
      double s1 = u(rng), s2 = u(rng);
      if (s1 + s2 > 1.0) { s1 = 1.0 - s1; s2 = 1.0 - s2; }
      const Vec3 y = a + s1 * (b - a) + s2 * (c - a);
      EXPECT_LE((x - q).norm(), (x - y).norm() + 1e-12);
    }
  }
}

TEST(SurfaceWalls, TrianglesActAsTheirPlaneAndTheirEdges) {
  // An STL square of two triangles in the plane z = 0.01.
  SurfaceWall floor;
  floor.shape = SurfaceShape::Triangles;
  floor.triangles = {0, 0, 0.01, 0.1, 0, 0.01, 0.1, 0.1, 0.01,   0, 0, 0.01, 0.1, 0.1, 0.01, 0, 0.1, 0.01};
  const SurfaceWall plane = primitiveWall("zplane", {0.01}, true);
  // over the square, from above and from below: the plane's impact, on the particle's own side
  for (double side : {1.0, -1.0}) {
    Vec3 r(0.03, 0.07, 0.01 + side * 0.6 * kRadius), v(0.2, -0.1, -side * 0.5);
    SurfaceWall facing = plane;
    facing.normal = Vec3(0, 0, side);
    Vec3 rPlane = r, vPlane = v;
    ASSERT_EQ(applySurfaceWallsToParticle({floor}, r.data(), v.data(), kRadius), 1);
    applySurfaceWallsToParticle({facing}, rPlane.data(), vPlane.data(), kRadius);
    EXPECT_LT((r - rPlane).norm(), 1e-15);
    EXPECT_LT((v - vPlane).norm(), 1e-14);
  }
  // past its edge x = 0.1: the edge's normal, in the x-z plane, and back to contact
  Vec3 r(0.1 + 0.5 * kRadius, 0.05, 0.01 + 0.5 * kRadius), v(-1.0, 0.0, -1.0);
  ASSERT_EQ(applySurfaceWallsToParticle({floor}, r.data(), v.data(), kRadius), 1);
  const Vec3 n = Vec3(1, 0, 1).normalized();
  EXPECT_NEAR(v.dot(n), 0.97 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR((r - Vec3(0.1, 0.05, 0.01)).norm(), kRadius, 1e-15);
}

TEST(SurfaceWalls, PrimitiveWallNamesWhatIsWrong) {
  try {
    primitiveWall("zcylindre", {0.01, 0, 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zcylindre"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("zcylinder"), std::string::npos);   // lists the valid ones
  }
  EXPECT_THROW(primitiveWall("zcylinder", {0.01, 0}), std::invalid_argument);
  EXPECT_THROW(primitiveWall("zcylinder", {-0.01, 0, 0}), std::invalid_argument);
  EXPECT_THROW(primitiveWall("xplane", {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(primitiveWall("yplane", {NAN}), std::invalid_argument);
  const SurfaceWall y = primitiveWall("ycylinder", {0.02, 0.1, 0.3});
  EXPECT_EQ(y.axis, 1);
  EXPECT_NEAR(nearestContact(y, Vec3(0.1, 5.0, 0.31)).distance, 0.01, 1e-15);   // centre (x 0.1, z 0.3)
}

TEST(SurfaceWalls, ReachableFractionOfBoxCellsIsTheProductOfTheirWallLayers) {
  // A 3 x 4 x 5 box of 5 mm cells in six planes: a wall layer keeps
  // 1 - reach/h of its width, a corner cell the product (walls.hpp's
  // reachableFraction, analytic on the uniform grid).
  const double h = 0.005;
  const PolyMesh mesh(test::hexMesh(3, 4, 5, [&](double i, double j, double k) { return Vec3(h * i, h * j, h * k); }));
  std::vector<SurfaceWall> planes;
  const int n[3] = {3, 4, 5};
  for (int a = 0; a < 3; ++a) {
    const std::string name = std::string(1, "xyz"[a]) + "plane";
    planes.push_back(primitiveWall(name, {0.0}, true));
    planes.push_back(primitiveWall(name, {h * n[a]}, false));
  }
  const std::vector<double> f = reachableFractions(mesh, planes, kRadius);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 3; ++i) {
        const int index[3] = {i, j, k};
        double expected = 1.0;
        for (int a = 0; a < 3; ++a)
          if (index[a] == 0 || index[a] == n[a] - 1) expected *= 1.0 - kRadius / h;
        EXPECT_NEAR(f[i + 3 * (j + 4 * k)], expected, 0.02) << i << " " << j << " " << k;
      }
}

TEST(SurfaceWalls, UniformCentresReadUniformInCellsBoundedByACylinder) {
  // Centres spread uniformly over where they can be in a closed can (R 3 cm,
  // H 3 cm) on an O-grid-like mesh of 6 mm cells: the cell counts over
  // V_c f_c are one density, rim and floor cells alike; over V_c alone the
  // cells at the walls read a fifth low (the lesson of issue 22's wall cells).
  const double R = 0.03, H = 0.03;
  const PolyMesh mesh(test::hexMesh(10, 10, 5, test::cylinder(10, 5, R, H)));
  const std::vector<SurfaceWall> walls = {primitiveWall("zcylinder", {R, 0.0, 0.0}), primitiveWall("zplane", {0.0}, true),
                                          primitiveWall("zplane", {H}, false)};
  const std::vector<double> f = reachableFractions(mesh, walls, kRadius);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> count(mesh.numCells(), 0.0);
  const int centres = 400000;
  for (int placed = 0; placed < centres;) {
    const Vec3 p((R - kRadius) * u(rng), (R - kRadius) * u(rng), 0.5 * H + (0.5 * H - kRadius) * u(rng));
    if (p.head<2>().norm() > R - kRadius) continue;
    const long c = mesh.cellOf(p.data());
    ASSERT_GE(c, 0);
    count[static_cast<std::size_t>(c)] += 1.0;
    ++placed;
  }
  const double reachableVolume = M_PI * (R - kRadius) * (R - kRadius) * (H - 2 * kRadius);
  const double density = centres / reachableVolume;
  double wallCorrected = 0.0, wallPlain = 0.0, worst = 0.0;
  int wallCells = 0;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    const double expected = density * mesh.cellVolume(c) * f[c];
    worst = std::max(worst, std::abs(count[c] - expected) / std::sqrt(expected));   // in Poisson sigmas
    if (f[c] < 1.0) {
      wallCorrected += count[c] / expected;
      wallPlain += count[c] / (density * mesh.cellVolume(c));
      ++wallCells;
    }
  }
  ASSERT_GT(wallCells, 100);
  EXPECT_LT(worst, 5.0);                                // every cell: its count is the uniform one
  EXPECT_NEAR(wallCorrected / wallCells, 1.0, 0.01);    // no bias at the walls
  EXPECT_LT(wallPlain / wallCells, 0.85);               // which the plain volume has
}

// The wall of a cylinder's boundary faces as triangles (two per quad face).
std::vector<double> cylinderTriangles() {
  const PolyMesh mesh(test::oGridCylinder(6, 3, 8, 0.03, 0.05));
  std::vector<double> t;
  for (std::size_t f = mesh.numInternalFaces(); f < mesh.numFaces(); ++f) {
    const std::int64_t* p = mesh.facePointsBegin(f);
    const int n = static_cast<int>(mesh.facePointsEnd(f) - p);
    for (int k = 1; k + 1 < n; ++k)
      for (std::int64_t i : {p[0], p[k], p[k + 1]}) {
        const Vec3 x = mesh.point(static_cast<std::size_t>(i));
        t.insert(t.end(), {x[0], x[1], x[2]});
      }
  }
  return t;
}

TEST(SurfaceWalls, StlFilesReadAsciiAndBinaryAlike) {
  const std::vector<double> t = cylinderTriangles();
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream ascii(dir + "/wall_ascii.stl");
    ascii.precision(9);
    ascii << "solid wall\n";
    for (std::size_t k = 0; k < t.size(); k += 9) {
      ascii << " facet normal 0 0 0\n  outer loop\n";
      for (int v = 0; v < 3; ++v) ascii << "   vertex " << t[k + 3 * v] << " " << t[k + 3 * v + 1] << " " << t[k + 3 * v + 2] << "\n";
      ascii << "  endloop\n endfacet\n";
    }
    ascii << "endsolid wall\n";
    std::ofstream binary(dir + "/wall_binary.stl", std::ios::binary);
    binary << std::string(80, ' ');
    const std::uint32_t count = static_cast<std::uint32_t>(t.size() / 9);
    binary.write(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t k = 0; k < t.size(); k += 9) {
      const float record[12] = {0, 0, 0, float(t[k]), float(t[k + 1]), float(t[k + 2]), float(t[k + 3]), float(t[k + 4]),
                                float(t[k + 5]), float(t[k + 6]), float(t[k + 7]), float(t[k + 8])};
      binary.write(reinterpret_cast<const char*>(record), sizeof record);
      binary.write("\0\0", 2);
    }
  }
  const SurfaceWall a = stlWall(dir + "/wall_ascii.stl"), b = stlWall(dir + "/wall_binary.stl", {}, 2.0);
  ASSERT_EQ(a.numTriangles(), t.size() / 9);
  ASSERT_EQ(b.numTriangles(), a.numTriangles());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(a.triangles[k], t[k], 1e-9);
    EXPECT_NEAR(b.triangles[k], 2.0 * t[k], 1e-8);   // float precision, scaled
  }
  std::ofstream(dir + "/wall_bad.stl") << "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 zero 0\n";
  std::ofstream(dir + "/wall_empty.stl") << "solid x\nendsolid x\n";
  const auto error = [](const std::string& path) {
    try {
      stlWall(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(dir + "/missing.stl").find("cannot be read"), std::string::npos);
  EXPECT_NE(error(dir + "/wall_bad.stl").find("'zero' where a vertex coordinate belongs"), std::string::npos);
  EXPECT_NE(error(dir + "/wall_empty.stl").find("holds no triangle"), std::string::npos);
}

TEST(SurfaceWalls, TheTriangleIndexGivesEveryContactWithinItsReach) {
  // Bucketed triangles (indexTriangles): the same nearest point as all the
  // triangles for every point within the reach of the surface, and no
  // contact (distance +inf) only where every triangle is further than it.
  SurfaceWall all;
  all.shape = SurfaceShape::Triangles;
  all.triangles = cylinderTriangles();
  SurfaceWall indexed = all;
  const double reach = 2e-3;
  indexTriangles(indexed, reach);
  ASSERT_TRUE(indexed.index);
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int near = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 r(0.035 * u(rng), 0.035 * u(rng), 0.025 + 0.03 * u(rng));
    const SurfaceContact exact = nearestContact(all, r), fast = nearestContact(indexed, r);
    if (exact.distance <= reach) {
      ++near;
      EXPECT_EQ(fast.distance, exact.distance);
      EXPECT_EQ((fast.normal - exact.normal).norm(), 0.0);
    } else {
      EXPECT_GT(fast.distance, reach);
    }
  }
  EXPECT_GT(near, 500);
}

}  // namespace
}  // namespace cpm
