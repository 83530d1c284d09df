// Test meshes for the polyhedral path (issue 29): structured hexahedra in
// OpenFOAM's layout, mapped onto graded boxes and O-grid-like cylinders.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <functional>
#include <vector>

#include "cpm/poly_mesh.hpp"

namespace cpm::test {

using Mapping = std::function<Vec3(double, double, double)>;   // lattice (i, j, k) -> position

// A structured nx x ny x nz hexahedral mesh in OpenFOAM's layout, its
// points at mapping(i, j, k) of the lattice (cpm::structuredHexMesh).
inline PolyMeshData hexMesh(int nx, int ny, int nz, const Mapping& at) { return structuredHexMesh(nx, ny, nz, at); }

// A cylinder of radius R and height H about the z axis: the square lattice
// mapped onto the disc (the elliptical square-to-disc map), so the cells
// near the rim are curved hexahedra with non-planar faces, as an O-grid's.
inline Mapping cylinder(int n, int nz, double R, double H) {
  return [=](double i, double j, double k) {
    const double u = 2.0 * i / n - 1.0, v = 2.0 * j / n - 1.0;
    return Vec3(R * u * std::sqrt(1.0 - 0.5 * v * v), R * v * std::sqrt(1.0 - 0.5 * u * u), H * k / nz);
  };
}

// Graded box [0,Lx] x [0,Ly] x [0,Lz]: cells grow along x and shrink along z.
inline Mapping gradedBox(int nx, int ny, int nz) {
  return [=](double i, double j, double k) {
    return Vec3(0.1 * std::pow(i / nx, 1.5), 0.05 * j / ny, 0.2 * (1.0 - std::pow(1.0 - k / nz, 2.0)));
  };
}

// A mesh of hexahedra given by their 8 points each (OpenFOAM's hex order:
// 0-3 the bottom quad counter-clockwise seen from the top, 4-7 above them),
// in OpenFOAM's layout: each face owned by its lower cell, internal faces first.
inline PolyMeshData hexCellsMesh(const std::vector<Vec3>& points, const std::vector<std::array<std::int64_t, 8>>& cells) {
  static const int kFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  struct Face { std::array<std::int64_t, 4> p; std::int64_t owner, neighbour; };
  std::vector<Face> faces;
  std::map<std::array<std::int64_t, 4>, std::size_t> byPoints;
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (const auto& local : kFace) {
      std::array<std::int64_t, 4> p{{cells[c][local[0]], cells[c][local[1]], cells[c][local[2]], cells[c][local[3]]}};
      std::array<std::int64_t, 4> key = p;
      std::sort(key.begin(), key.end());
      const auto found = byPoints.find(key);
      if (found == byPoints.end()) {
        byPoints[key] = faces.size();
        faces.push_back({p, static_cast<std::int64_t>(c), -1});
      } else {
        faces[found->second].neighbour = static_cast<std::int64_t>(c);
      }
    }
  PolyMeshData m;
  for (const Vec3& x : points) m.points.insert(m.points.end(), {x[0], x[1], x[2]});
  m.faceStart.push_back(0);
  for (bool internal : {true, false})
    for (const Face& f : faces) {
      if ((f.neighbour >= 0) != internal) continue;
      m.facePoints.insert(m.facePoints.end(), f.p.begin(), f.p.end());
      m.faceStart.push_back(static_cast<std::int64_t>(m.facePoints.size()));
      m.owner.push_back(f.owner);
      if (internal) m.neighbour.push_back(f.neighbour);
    }
  return m;
}

// A cylinder of radius R and height H about the z axis as CFDEM's
// ErgunTestMPI meshes it: a 5-block O-grid, a square of n x n cells of
// half-width R/2 in the middle and four blocks of n x m cells from its
// sides to the circle, nz layers. At the square's corners three cells meet
// an edge of the mesh (the block corners).
inline PolyMeshData oGridCylinder(int n, int m, int nz, double R, double H) {
  std::vector<Vec3> points2;
  std::map<std::pair<long, long>, std::int64_t> index;
  auto pointAt = [&](double x, double y) {
    const std::pair<long, long> key{std::lround(x * 1e9 / R), std::lround(y * 1e9 / R)};
    const auto found = index.find(key);
    if (found != index.end()) return found->second;
    points2.emplace_back(x, y, 0.0);
    return index[key] = static_cast<std::int64_t>(points2.size() - 1);
  };
  const double a = 0.5 * R;
  std::vector<std::array<std::int64_t, 4>> quads;
  auto addQuad = [&](std::array<std::int64_t, 4> q) {
    const Vec3 e1 = points2[q[1]] - points2[q[0]], e2 = points2[q[3]] - points2[q[0]];
    if (e1[0] * e2[1] - e1[1] * e2[0] < 0.0) std::swap(q[1], q[3]);   // counter-clockwise from the top
    quads.push_back(q);
  };
  std::vector<std::int64_t> square((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) square[i + (n + 1) * j] = pointAt(-a + 2 * a * i / n, -a + 2 * a * j / n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      addQuad({{square[i + (n + 1) * j], square[i + 1 + (n + 1) * j], square[i + 1 + (n + 1) * (j + 1)], square[i + (n + 1) * (j + 1)]}});
  for (int side = 0; side < 4; ++side) {
    const double angle0 = -0.25 * M_PI + 0.5 * M_PI * side;
    std::vector<std::int64_t> ring((n + 1) * (m + 1));
    for (int t = 0; t <= n; ++t) {
      const double angle = angle0 + 0.5 * M_PI * t / n;
      // the square's side point at this t: rotate (a, -a + 2a t/n) by side * 90 degrees
      const double sx = a, sy = -a + 2 * a * t / n;
      const double c = std::cos(0.5 * M_PI * side), s = std::sin(0.5 * M_PI * side);
      const Vec3 inner(c * sx - s * sy, s * sx + c * sy, 0.0), outer(R * std::cos(angle), R * std::sin(angle), 0.0);
      for (int r = 0; r <= m; ++r) {
        const Vec3 x = inner + (outer - inner) * (static_cast<double>(r) / m);
        ring[t + (n + 1) * r] = pointAt(x[0], x[1]);
      }
    }
    for (int r = 0; r < m; ++r)
      for (int t = 0; t < n; ++t)
        addQuad({{ring[t + (n + 1) * r], ring[t + 1 + (n + 1) * r], ring[t + 1 + (n + 1) * (r + 1)], ring[t + (n + 1) * (r + 1)]}});
  }
  const auto np2 = static_cast<std::int64_t>(points2.size());
  std::vector<Vec3> points;
  for (int k = 0; k <= nz; ++k)
    for (const Vec3& x : points2) points.emplace_back(x[0], x[1], H * k / nz);
  std::vector<std::array<std::int64_t, 8>> cells;
  for (int k = 0; k < nz; ++k)
    for (const auto& q : quads)
      cells.push_back({{q[0] + np2 * k, q[1] + np2 * k, q[2] + np2 * k, q[3] + np2 * k, q[0] + np2 * (k + 1),
                        q[1] + np2 * (k + 1), q[2] + np2 * (k + 1), q[3] + np2 * (k + 1)}});
  return hexCellsMesh(points, cells);
}

}  // namespace cpm::test
