// cpm-core: uniform Cartesian grid and the particle stencils of docs/model.md section 4.
//
// Cell fields are flat arrays, cell index c = i + nx*(j + ny*k). Vector cell
// fields are interleaved (3c .. 3c+2), tensors 9c .. 9c+8 row-major.
// Face fields of axis a hold one value per a-face: the along-axis index runs
// 0..n_a (faces 0 and n_a are the walls), the other two over cells:
//     faceIndex(a, i, j, k) = i + (nx+dx)*(j + (ny+dy)*k),  d = unit vector of a.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "cpm/views.hpp"

namespace cpm {

class Grid {
 public:
  // Box [lo, hi] split into cells[0] x cells[1] x cells[2] equal cells.
  // Throws std::invalid_argument for hi <= lo or a cell count < 1.
  Grid(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& cells);

  int cells(int axis) const { return n_[axis]; }
  std::size_t numCells() const { return numCells_; }
  double lo(int axis) const { return lo_[axis]; }
  double hi(int axis) const { return hi_[axis]; }
  double spacing(int axis) const { return h_[axis]; }
  double inverseSpacing(int axis) const { return invH_[axis]; }
  // Coordinate along axis of the centre of cell layer i.
  double cellCentreCoordinate(int axis, int i) const { return lo_[axis] + (i + 0.5) * h_[axis]; }
  double minSpacing() const;
  double cellVolume() const { return h_[0] * h_[1] * h_[2]; }
  // Area of one face normal to axis.
  double faceArea(int axis) const { return cellVolume() / h_[axis]; }

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k);
  }
  std::array<int, 3> ijk(std::size_t c) const;
  Vec3 cellCentre(std::size_t c) const;

  // Index along axis of the cell holding coordinate x (clamped into the grid).
  int cellCoordinate(int axis, double x) const;
  // Cell holding point p (clamped into the grid).
  std::size_t cellOf(const double* p) const;

  std::size_t numFaces(int axis) const { return faceCount_[axis]; }
  std::size_t faceIndex(int axis, int i, int j, int k) const {
    const std::size_t ex = n_[0] + (axis == 0), ey = n_[1] + (axis == 1);
    return static_cast<std::size_t>(i) + ex * (j + ey * static_cast<std::size_t>(k));
  }

 private:
  std::array<double, 3> lo_, hi_, h_, invH_;
  std::array<int, 3> n_;
  std::size_t numCells_;
  std::array<std::size_t, 3> faceCount_;
};

// One axis of a particle's stencil (docs/model.md section 4).
struct AxisStencil {
  // Trilinear pair between cell centres: cells lo and hi with weights
  // (1 - wHi) and wHi. Within half a cell of a wall the missing neighbour is
  // the ghost cell beyond the wall; it is folded onto its mirror cell (the
  // wall is the fold line), so lo == hi there and the weight stays in the grid.
  // For interpolation that is the wall-side (zero-gradient) boundary value.
  std::int32_t lo = 0, hi = 0;
  double wHi = 0.0;
  // Cell that holds the particle centre and the centre's fractional position
  // inside it, in [0, 1]: the linear weights between its two faces.
  std::int32_t cell = 0;
  double frac = 0.0;
};

struct ParticleStencil {
  AxisStencil axis[3];
  std::int32_t homeCell = 0;   // c of the cell holding the particle centre (section 5)
};

// Stencil of point p (p is clamped into the grid first).
ParticleStencil computeStencil(const Grid& grid, const double* p);
// Stencils for all positions, into out[0 .. positions.n).
void computeStencils(const Grid& grid, ConstVec3View positions, ParticleStencil* out);

// Calls f(cell, weight) for the 8 corners of the trilinear stencil; the
// weights are in [0, 1] and sum to 1 (folded corners repeat a cell).
template <class F>
inline void forEachCorner(const Grid& grid, const ParticleStencil& s, F&& f) {
  const AxisStencil &ax = s.axis[0], &ay = s.axis[1], &az = s.axis[2];
  const std::int32_t xs[2] = {ax.lo, ax.hi}, ys[2] = {ay.lo, ay.hi}, zs[2] = {az.lo, az.hi};
  const double wx[2] = {1.0 - ax.wHi, ax.wHi}, wy[2] = {1.0 - ay.wHi, ay.wHi}, wz[2] = {1.0 - az.wHi, az.wHi};
  for (int c = 0; c < 8; ++c) {
    const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
    f(grid.index(xs[bx], ys[by], zs[bz]), wx[bx] * wy[by] * wz[bz]);
  }
}

// Calls f(face, weight) for the 8 face nodes that interpolate a field stored
// on the faces normal to `axis` (a face gradient component): linear between
// the two faces of the home cell along `axis`, trilinear between cell
// centres along the other two axes. Weights are in [0, 1] and sum to 1.
template <class F>
inline void forEachFaceNode(const Grid& grid, const ParticleStencil& s, int axis, F&& f) {
  std::int32_t idx[3][2];
  double w[3][2];
  for (int a = 0; a < 3; ++a) {
    const AxisStencil& as = s.axis[a];
    if (a == axis) {
      idx[a][0] = as.cell;
      idx[a][1] = as.cell + 1;
      w[a][0] = 1.0 - as.frac;
      w[a][1] = as.frac;
    } else {
      idx[a][0] = as.lo;
      idx[a][1] = as.hi;
      w[a][0] = 1.0 - as.wHi;
      w[a][1] = as.wHi;
    }
  }
  for (int c = 0; c < 8; ++c) {
    const int bx = c & 1, by = (c >> 1) & 1, bz = (c >> 2) & 1;
    f(grid.faceIndex(axis, idx[0][bx], idx[1][by], idx[2][bz]), w[0][bx] * w[1][by] * w[2][bz]);
  }
}

}  // namespace cpm
