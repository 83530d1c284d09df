// Test meshes for the polyhedral path (issue 29): structured hexahedra in
// OpenFOAM's layout, mapped onto graded boxes and O-grid-like cylinders.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "cpm/poly_mesh.hpp"

namespace cpm::test {

using Mapping = std::function<Vec3(double, double, double)>;   // lattice (i, j, k) -> position

// A structured nx x ny x nz hexahedral mesh in OpenFOAM's layout (internal
// faces first, each face's normal out of its owner), cell i + nx (j + ny k),
// its points at mapping(i, j, k) of the lattice.
inline PolyMeshData hexMesh(int nx, int ny, int nz, const Mapping& at) {
  PolyMeshData m;
  auto point = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Vec3 x = at(i, j, k);
        m.points.insert(m.points.end(), {x[0], x[1], x[2]});
      }
  auto cell = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + nx * (j + ny * k)); };
  struct Face { std::array<std::int64_t, 4> p; std::int64_t owner, neighbour; };
  std::vector<Face> internal, boundary;
  // the face on lattice plane `at` of axis a through lattice corner (i, j, k),
  // ordered so that its normal is +a
  auto quad = [&](int a, int i, int j, int k) {
    std::array<int, 3> c0{{i, j, k}};
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    std::array<int, 3> c1 = c0, c2 = c0, c3 = c0;
    c1[u] += 1; c2[u] += 1; c2[v] += 1; c3[v] += 1;
    return std::array<std::int64_t, 4>{{point(c0[0], c0[1], c0[2]), point(c1[0], c1[1], c1[2]),
                                         point(c2[0], c2[1], c2[2]), point(c3[0], c3[1], c3[2])}};
  };
  const std::array<int, 3> n{{nx, ny, nz}};
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int s = 0; s <= n[a]; ++s)
      for (int q = 0; q < n[v]; ++q)
        for (int r = 0; r < n[u]; ++r) {
          std::array<int, 3> c{};
          c[a] = s; c[u] = r; c[v] = q;
          auto pts = quad(a, c[0], c[1], c[2]);
          std::array<int, 3> below = c, above = c;
          below[a] -= 1;
          if (s == 0) {
            std::swap(pts[1], pts[3]);   // out of cell `above`: normal -a
            boundary.push_back({pts, cell(above[0], above[1], above[2]), -1});
          } else if (s == n[a]) {
            boundary.push_back({pts, cell(below[0], below[1], below[2]), -1});
          } else {
            internal.push_back({pts, cell(below[0], below[1], below[2]), cell(above[0], above[1], above[2])});
          }
        }
  }
  m.faceStart.push_back(0);
  for (const auto* list : {&internal, &boundary})
    for (const Face& f : *list) {
      m.facePoints.insert(m.facePoints.end(), f.p.begin(), f.p.end());
      m.faceStart.push_back(static_cast<std::int64_t>(m.facePoints.size()));
      m.owner.push_back(f.owner);
      if (f.neighbour >= 0) m.neighbour.push_back(f.neighbour);
    }
  return m;
}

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

}  // namespace cpm::test
