// cpm-core: grid and stencils (docs/model.md section 4).
#include "cpm/grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cpm {

Grid::Grid(const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& cells)
    : lo_(lo), hi_(hi), origin_(lo), n_(cells) {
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

CellBox intersection(const CellBox& a, const CellBox& b) {
  CellBox c;
  for (int d = 0; d < 3; ++d) {
    c.lo[d] = std::max(a.lo[d], b.lo[d]);
    c.hi[d] = std::max(c.lo[d], std::min(a.hi[d], b.hi[d]));
  }
  return c;
}

Grid Grid::window(const CellBox& box) const {
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] < 0 || box.hi[a] > n_[a] || box.hi[a] <= box.lo[a])
      throw std::invalid_argument("cpm::Grid::window: the box is empty or reaches outside the grid");
  Grid w;
  w.h_ = h_;
  w.invH_ = invH_;
  w.origin_ = origin_;
  for (int a = 0; a < 3; ++a) {
    w.n_[a] = box.extent(a);
    w.offset_[a] = offset_[a] + box.lo[a];
    w.lo_[a] = box.lo[a] == 0 ? lo_[a] : origin_[a] + w.offset_[a] * h_[a];
    w.hi_[a] = box.hi[a] == n_[a] ? hi_[a] : origin_[a] + (offset_[a] + box.hi[a]) * h_[a];
  }
  w.numCells_ = box.numCells();
  for (int a = 0; a < 3; ++a) w.faceCount_[a] = w.numCells_ / w.n_[a] * (w.n_[a] + 1);
  return w;
}

double Grid::minSpacing() const { return std::min({h_[0], h_[1], h_[2]}); }

std::array<int, 3> Grid::ijk(std::size_t c) const {
  const int i = static_cast<int>(c % n_[0]);
  const std::size_t jk = c / n_[0];
  return {i, static_cast<int>(jk % n_[1]), static_cast<int>(jk / n_[1])};
}

Vec3 Grid::cellCentre(std::size_t c) const {
  const auto v = ijk(c);
  return Vec3(cellCentreCoordinate(0, v[0]), cellCentreCoordinate(1, v[1]), cellCentreCoordinate(2, v[2]));
}

void computeStencils(const Grid& grid, ConstVec3View positions, ParticleStencil* out) {
  for (std::size_t i = 0; i < positions.n; ++i) out[i] = computeStencil(grid, positions.at(i));
}

}  // namespace cpm
