// cpm-core: uniform Cartesian grid and the particle stencils of docs/model.md section 4.
//
// Cell fields are flat arrays, cell index c = i + nx*(j + ny*k). Vector cell
// fields are interleaved (3c .. 3c+2), tensors 9c .. 9c+8 row-major.
// Face fields of axis a hold one value per a-face: the along-axis index runs
// 0..n_a (faces 0 and n_a are the walls), the other two over cells:
//     faceIndex(a, i, j, k) = i + (nx+dx)*(j + (ny+dy)*k),  d = unit vector of a.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "cpm/views.hpp"

namespace cpm {

// A box of cells [lo, hi) in the cell indices of a grid, per axis (a
// rank's sub-domain, its window with halo: docs/parallel.md).
struct CellBox {
  std::array<int, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
  int extent(int axis) const { return std::max(hi[axis] - lo[axis], 0); }
  bool empty() const { return extent(0) == 0 || extent(1) == 0 || extent(2) == 0; }
  std::size_t numCells() const {
    return static_cast<std::size_t>(extent(0)) * static_cast<std::size_t>(extent(1)) * static_cast<std::size_t>(extent(2));
  }
  bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  // Index of cell (i, j, k) (global indices, inside the box) in an array of
  // the box's cells, x fastest: the index in the grid window() gives.
  std::size_t indexOf(int i, int j, int k) const {
    return static_cast<std::size_t>(i - lo[0]) +
           static_cast<std::size_t>(extent(0)) * (static_cast<std::size_t>(j - lo[1]) +
                                                  static_cast<std::size_t>(extent(1)) * static_cast<std::size_t>(k - lo[2]));
  }
  bool operator==(const CellBox& o) const { return lo == o.lo && hi == o.hi; }
};

CellBox intersection(const CellBox& a, const CellBox& b);

class Grid {
 public:
  // Box [lo, hi] split into cells[0] x cells[1] x cells[2] equal cells.
  // Throws std::invalid_argument for hi <= lo or a cell count < 1.
  Grid(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& cells);

  int cells(int axis) const { return n_[axis]; }
  std::size_t numCells() const { return numCells_; }
  double lo(int axis) const { return lo_[axis]; }
  // A window's coordinates are those of its whole grid: origin() is the
  // whole grid's lower bound and offset() the window's first cell layer
  // there (0 and lo() for a whole grid). Every position-to-cell expression
  // below computes (x - origin) / h - offset, exact in the subtraction of
  // the integer, so a window gives the whole grid's numbers bit for bit.
  double origin(int axis) const { return origin_[axis]; }
  int offset(int axis) const { return offset_[axis]; }
  double hi(int axis) const { return hi_[axis]; }
  double spacing(int axis) const { return h_[axis]; }
  double inverseSpacing(int axis) const { return invH_[axis]; }
  // Coordinate along axis of the centre of cell layer i.
  double cellCentreCoordinate(int axis, int i) const { return origin_[axis] + (i + offset_[axis] + 0.5) * h_[axis]; }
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
  // The same expression as the stencils' (detail::axisStencil): a point
  // within an ulp of a face lands in the same cell on both sides of the coupling.
  int cellCoordinate(int axis, double x) const {
    const double s = (x - origin_[axis]) * invH_[axis] - offset_[axis];
    if (!(s > 0.0)) return 0;   // also a NaN
    return s >= n_[axis] ? n_[axis] - 1 : static_cast<int>(s);
  }
  // Cell holding point p (clamped into the grid).
  std::size_t cellOf(const double* p) const {
    return index(cellCoordinate(0, p[0]), cellCoordinate(1, p[1]), cellCoordinate(2, p[2]));
  }

  // The whole grid as a CellBox, and the grid of the cells of `box` (inside
  // this grid, not empty): the same spacing, bit for bit, so a particle's
  // stencil weights are those of the whole grid up to the rounding of its
  // offset; a bound of the box on a bound of this grid is that bound exactly.
  CellBox allCells() const { return CellBox{{{0, 0, 0}}, n_}; }
  Grid window(const CellBox& box) const;

  std::size_t numFaces(int axis) const { return faceCount_[axis]; }
  std::size_t faceIndex(int axis, int i, int j, int k) const {
    const std::size_t ex = n_[0] + (axis == 0), ey = n_[1] + (axis == 1);
    return static_cast<std::size_t>(i) + ex * (j + ey * static_cast<std::size_t>(k));
  }

 private:
  Grid() = default;
  std::array<double, 3> lo_, hi_, h_, invH_, origin_;
  std::array<int, 3> offset_{{0, 0, 0}};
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

namespace detail {

// Mirror of a ghost index one layer beyond a wall (docs/model.md section 4, folding).
inline std::int32_t foldIntoGrid(std::int32_t i, std::int32_t n) {
  if (i < 0) return std::min(-1 - i, n - 1);
  if (i >= n) return std::max(2 * n - 1 - i, 0);
  return i;
}

// floor(t) for |t| < 2^31, exact, without the libm call (t >= -1 here).
inline std::int32_t floorToInt(double t) {
  const std::int32_t truncated = static_cast<std::int32_t>(t);
  return truncated - (t < truncated);
}

inline AxisStencil axisStencil(double x, double origin, double invH, std::int32_t n, std::int32_t offset = 0) {
  AxisStencil a;
  double s = (x - origin) * invH - offset;   // in cell units, clamped into the grid (a NaN goes to 0)
  if (!(s > 0.0)) s = 0.0;
  if (s > n) s = n;
  a.cell = std::min(static_cast<std::int32_t>(s), n - 1);
  a.frac = s - a.cell;
  // Trilinear between centres (centre of cell i sits at s = i + 1/2).
  const double t = s - 0.5;
  const std::int32_t below = floorToInt(t);   // in [-1, n-1]
  a.wHi = t - below;
  a.lo = foldIntoGrid(below, n);
  a.hi = foldIntoGrid(below + 1, n);
  return a;
}

}  // namespace detail

// Stencil of point p (p is clamped into the grid first). Inline: every
// particle loop of both adaptors computes one per particle and step.
inline ParticleStencil computeStencil(const Grid& grid, const double* p) {
  ParticleStencil s;
  for (int a = 0; a < 3; ++a) s.axis[a] = detail::axisStencil(p[a], grid.origin(a), grid.inverseSpacing(a), grid.cells(a), grid.offset(a));
  s.homeCell = static_cast<std::int32_t>(grid.index(s.axis[0].cell, s.axis[1].cell, s.axis[2].cell));
  return s;
}
// Stencils for all positions, into out[0 .. positions.n).
void computeStencils(const Grid& grid, ConstVec3View positions, ParticleStencil* out);

// Calls f(cell, weight) for the 8 corners of the trilinear stencil, corner
// c = bx + 2 by + 4 bz (bx: 0 = lo, 1 = hi along x); the weights are in
// [0, 1] and sum to 1 (folded corners repeat a cell). Weight (wx wy) wz,
// index i + nx (j + ny k) as Grid::index, with the x-y products shared.
template <class F>
inline void forEachCorner(const Grid& grid, const ParticleStencil& s, F&& f) {
  const AxisStencil &ax = s.axis[0], &ay = s.axis[1], &az = s.axis[2];
  const std::size_t nx = static_cast<std::size_t>(grid.cells(0)), nxy = nx * static_cast<std::size_t>(grid.cells(1));
  const std::size_t x0 = static_cast<std::size_t>(ax.lo), x1 = static_cast<std::size_t>(ax.hi);
  const std::size_t y0 = nx * ay.lo, y1 = nx * ay.hi, z0 = nxy * az.lo, z1 = nxy * az.hi;
  const double wx0 = 1.0 - ax.wHi, wx1 = ax.wHi, wy0 = 1.0 - ay.wHi, wy1 = ay.wHi;
  const double wz0 = 1.0 - az.wHi, wz1 = az.wHi;
  const double w00 = wx0 * wy0, w10 = wx1 * wy0, w01 = wx0 * wy1, w11 = wx1 * wy1;
  f(x0 + y0 + z0, w00 * wz0);
  f(x1 + y0 + z0, w10 * wz0);
  f(x0 + y1 + z0, w01 * wz0);
  f(x1 + y1 + z0, w11 * wz0);
  f(x0 + y0 + z1, w00 * wz1);
  f(x1 + y0 + z1, w10 * wz1);
  f(x0 + y1 + z1, w01 * wz1);
  f(x1 + y1 + z1, w11 * wz1);
}

// Calls f(face, weight) for the 8 face nodes that interpolate a field stored
// on the faces normal to `axis` (a face gradient component): linear between
// the two faces of the home cell along `axis`, trilinear between cell
// centres along the other two axes. Weights are in [0, 1] and sum to 1;
// node order and products as forEachCorner's, index as Grid::faceIndex.
template <class F>
inline void forEachFaceNode(const Grid& grid, const ParticleStencil& s, int axis, F&& f) {
  std::size_t idx[3][2];
  double w[3][2];
  for (int a = 0; a < 3; ++a) {
    const AxisStencil& as = s.axis[a];
    if (a == axis) {
      idx[a][0] = static_cast<std::size_t>(as.cell);
      idx[a][1] = static_cast<std::size_t>(as.cell) + 1;
      w[a][0] = 1.0 - as.frac;
      w[a][1] = as.frac;
    } else {
      idx[a][0] = static_cast<std::size_t>(as.lo);
      idx[a][1] = static_cast<std::size_t>(as.hi);
      w[a][0] = 1.0 - as.wHi;
      w[a][1] = as.wHi;
    }
  }
  const std::size_t ex = static_cast<std::size_t>(grid.cells(0)) + (axis == 0);
  const std::size_t exy = ex * (static_cast<std::size_t>(grid.cells(1)) + (axis == 1));
  const std::size_t x0 = idx[0][0], x1 = idx[0][1], y0 = ex * idx[1][0], y1 = ex * idx[1][1];
  const std::size_t z0 = exy * idx[2][0], z1 = exy * idx[2][1];
  const double w00 = w[0][0] * w[1][0], w10 = w[0][1] * w[1][0], w01 = w[0][0] * w[1][1], w11 = w[0][1] * w[1][1];
  f(x0 + y0 + z0, w00 * w[2][0]);
  f(x1 + y0 + z0, w10 * w[2][0]);
  f(x0 + y1 + z0, w01 * w[2][0]);
  f(x1 + y1 + z0, w11 * w[2][0]);
  f(x0 + y0 + z1, w00 * w[2][1]);
  f(x1 + y0 + z1, w10 * w[2][1]);
  f(x0 + y1 + z1, w01 * w[2][1]);
  f(x1 + y1 + z1, w11 * w[2][1]);
}

}  // namespace cpm
