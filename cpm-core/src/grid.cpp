// cpm-core: grid and stencils (docs/model.md section 4).
#include "cpm/grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cpm {

Grid::Grid(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& cells)
    : lo_(lo), hi_(hi), n_(cells) {
  static const char* axisName = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (!(hi[a] > lo[a]) || !std::isfinite(lo[a]) || !std::isfinite(hi[a]))
      throw std::invalid_argument(std::string("cpm::Grid: upper bound must exceed lower bound along ") + axisName[a]);
    if (cells[a] < 1)
      throw std::invalid_argument(std::string("cpm::Grid: need at least one cell along ") + axisName[a]);
    h_[a] = (hi[a] - lo[a]) / cells[a];
    invH_[a] = 1.0 / h_[a];
  }
  numCells_ = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  for (int a = 0; a < 3; ++a) faceCount_[a] = numCells_ / n_[a] * (n_[a] + 1);
}

double Grid::minSpacing() const { return std::min({h_[0], h_[1], h_[2]}); }

std::array<int, 3> Grid::ijk(std::size_t c) const {
  const int i = static_cast<int>(c % n_[0]);
  const std::size_t jk = c / n_[0];
  return {i, static_cast<int>(jk % n_[1]), static_cast<int>(jk / n_[1])};
}

Vec3 Grid::cellCentre(std::size_t c) const {
  const auto v = ijk(c);
  return Vec3(lo_[0] + (v[0] + 0.5) * h_[0], lo_[1] + (v[1] + 0.5) * h_[1], lo_[2] + (v[2] + 0.5) * h_[2]);
}

int Grid::cellCoordinate(int axis, double x) const {
  // The same expression as the stencils' (axisStencil below): a point within
  // an ulp of a face lands in the same cell on both sides of the coupling.
  const double s = (x - lo_[axis]) * invH_[axis];
  if (!(s > 0.0)) return 0;   // also a NaN
  return s >= n_[axis] ? n_[axis] - 1 : static_cast<int>(s);
}

std::size_t Grid::cellOf(const double* p) const {
  return index(cellCoordinate(0, p[0]), cellCoordinate(1, p[1]), cellCoordinate(2, p[2]));
}

namespace {

// Mirror of a ghost index one layer beyond a wall (docs/model.md section 4, folding).
inline std::int32_t foldIntoGrid(std::int32_t i, std::int32_t n) {
  if (i < 0) return std::min(-1 - i, n - 1);
  if (i >= n) return std::max(2 * n - 1 - i, 0);
  return i;
}

AxisStencil axisStencil(double x, double lo, double invH, std::int32_t n) {
  AxisStencil a;
  double s = (x - lo) * invH;   // in cell units, clamped into the grid (a NaN goes to 0)
  if (!(s > 0.0)) s = 0.0;
  if (s > n) s = n;
  a.cell = std::min(static_cast<std::int32_t>(s), n - 1);
  a.frac = s - a.cell;
  // Trilinear between centres (centre of cell i sits at s = i + 1/2).
  const double t = s - 0.5;
  const std::int32_t below = static_cast<std::int32_t>(std::floor(t));   // in [-1, n-1]
  a.wHi = t - below;
  a.lo = foldIntoGrid(below, n);
  a.hi = foldIntoGrid(below + 1, n);
  return a;
}

}  // namespace

ParticleStencil computeStencil(const Grid& grid, const double* p) {
  ParticleStencil s;
  for (int a = 0; a < 3; ++a) s.axis[a] = axisStencil(p[a], grid.lo(a), grid.inverseSpacing(a), grid.cells(a));
  s.homeCell = static_cast<std::int32_t>(grid.index(s.axis[0].cell, s.axis[1].cell, s.axis[2].cell));
  return s;
}

void computeStencils(const Grid& grid, ConstVec3View positions, ParticleStencil* out) {
  for (std::size_t i = 0; i < positions.n; ++i) out[i] = computeStencil(grid, positions.at(i));
}

}  // namespace cpm
