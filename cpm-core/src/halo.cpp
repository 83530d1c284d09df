// cpm-core: ranks' cells and their shared halos (see cpm/halo.hpp).
#include "cpm/halo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cpm {

namespace {

// First cell layer whose centre is at or above x (0 .. n).
int firstCentreAtOrAbove(const Grid& grid, int axis, double x) {
  const double s = (x - grid.lo(axis)) * grid.inverseSpacing(axis) - 0.5;
  if (!(s > 0.0)) return 0;
  const double up = std::ceil(s);
  return up >= grid.cells(axis) ? grid.cells(axis) : static_cast<int>(up);
}

}  // namespace

CellBox ownedCells(const Grid& grid, const SubDomain& sub) {
  CellBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = sub.lowEnd[a] ? 0 : firstCentreAtOrAbove(grid, a, sub.lo[a]);
    box.hi[a] = sub.highEnd[a] ? grid.cells(a) : firstCentreAtOrAbove(grid, a, sub.hi[a]);
    box.hi[a] = std::max(box.hi[a], box.lo[a]);
  }
  return box;
}

CellBox windowCells(const Grid& grid, const SubDomain& sub, int layers) {
  const CellBox owned = ownedCells(grid, sub);
  CellBox box;
  for (int a = 0; a < 3; ++a) {
    int lo = grid.cellCoordinate(a, sub.lo[a]), hi = grid.cellCoordinate(a, sub.hi[a]) + 1;
    if (!owned.empty()) {
      lo = std::min(lo, owned.lo[a]);
      hi = std::max(hi, owned.hi[a]);
    }
    box.lo[a] = std::max(lo - layers, 0);
    box.hi[a] = std::min(hi + layers, grid.cells(a));
  }
  return box;
}

int layersOutside(const Grid& grid, const CellBox& box, const double* lo, const double* hi) {
  int layers = 0;
  for (int a = 0; a < 3; ++a) {
    if (!(lo[a] <= hi[a])) continue;   // no points (or a NaN: the finite checks report it)
    layers = std::max(layers, box.lo[a] - grid.cellCoordinate(a, lo[a]));
    layers = std::max(layers, grid.cellCoordinate(a, hi[a]) - (box.hi[a] - 1));
  }
  return layers;
}

int layersPastSubDomain(const Grid& grid, const CellBox& subDomainCells, const double* x, std::size_t n) {
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::max();
    hi[a] = -std::numeric_limits<double>::max();
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], x[3 * i + a]);
      hi[a] = std::max(hi[a], x[3 * i + a]);
    }
  return layersOutside(grid, subDomainCells, lo, hi);
}

int MarginPolicy::next(int margin, int required, bool changed) {
  const int wanted = std::max(required, 1);
  if (wanted > margin) {
    quietCalls = 0;
    return wanted;
  }
  if (wanted == margin) {
    quietCalls = 0;
    return changed ? margin : 0;
  }
  largestQuiet = quietCalls == 0 ? wanted : std::max(largestQuiet, wanted);
  if (++quietCalls < patience) return changed ? margin : 0;
  quietCalls = 0;
  return largestQuiet;   // the widest of the quiet calls: enough for all of them
}

std::vector<std::uint32_t> windowIndices(const CellBox& window, const CellBox& part) {
  std::vector<std::uint32_t> out;
  out.reserve(part.numCells());
  for (int k = part.lo[2]; k < part.hi[2]; ++k)
    for (int j = part.lo[1]; j < part.hi[1]; ++j)
      for (int i = part.lo[0]; i < part.hi[0]; ++i) out.push_back(static_cast<std::uint32_t>(window.indexOf(i, j, k)));
  return out;
}

std::vector<HaloLink> haloLinks(int me, const std::vector<CellBox>& owned, const std::vector<CellBox>& windows) {
  std::vector<HaloLink> links;
  for (int r = 0; r < static_cast<int>(owned.size()); ++r) {
    if (r == me) continue;
    const CellBox mineInTheirs = intersection(owned[me], windows[r]);
    const CellBox theirsInMine = intersection(owned[r], windows[me]);
    if (mineInTheirs.empty() && theirsInMine.empty()) continue;
    HaloLink link;
    link.rank = r;
    if (!mineInTheirs.empty()) link.owned = windowIndices(windows[me], mineInTheirs);
    if (!theirsInMine.empty()) link.halo = windowIndices(windows[me], theirsInMine);
    links.push_back(std::move(link));
  }
  return links;
}

bool partitionsGrid(const Grid& grid, const std::vector<CellBox>& boxes) {
  std::size_t total = 0;
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    total += boxes[a].numCells();
    for (std::size_t b = a + 1; b < boxes.size(); ++b)
      if (!intersection(boxes[a], boxes[b]).empty()) return false;
  }
  return total == grid.numCells();
}

}  // namespace cpm
