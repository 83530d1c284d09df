// cpm-core: cell sums and statistics on a PolyMesh (poly_statistics.hpp).
#include "cpm/poly_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpm/mapping.hpp"

namespace cpm {

std::size_t accumulatePolyCellSums(const PolyStencilMesh& stencils, const ParticleArrays& p, double* sums,
                                   std::int32_t* homeCell, PolyStencilKey* keys) {
  const PolyMesh& mesh = stencils.mesh();
  clearCellSums(sums, mesh.numCells());
  std::size_t outside = 0;
  PolyStencil s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* r = p.position.at(i);
    const double* u = p.velocity.at(i);
    const long c = stencils.mesh().cellOf(r, homeCell[i]);
    if (c < 0) {
      homeCell[i] = -1;
      ++outside;
      continue;
    }
    stencils.stencil(static_cast<std::size_t>(c), r, s, false, keys ? keys + i : nullptr);   // the mapping: cell weights only
    homeCell[i] = s.homeCell;
    const double mass = p.mass[i];
    const double mapped[5] = {sphereVolume(p.radius[i]), mass, mass * u[0], mass * u[1], mass * u[2]};
    polyMap<5, kCellSumStride>(s, mapped, sums + cellsum::kMappedVolume);
    const Vec3 centre = mesh.cellCentre(static_cast<std::size_t>(s.homeCell));
    const double d[3] = {r[0] - centre[0], r[1] - centre[1], r[2] - centre[2]};
    addCellMoments(d, u, mass, sums + static_cast<std::size_t>(s.homeCell) * kCellSumStride);
  }
  return outside;
}

std::vector<double> polyCellEdges(const PolyStencilMesh& stencils) {
  const PolyMesh& mesh = stencils.mesh();
  std::vector<double> edges(mesh.numCells());
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    if (!stencils.isHexahedron(c)) {
      edges[c] = std::cbrt(mesh.cellVolume(c));
      continue;
    }
    double smallest = std::numeric_limits<double>::max();
    for (int d = 0; d < 3; ++d) {
      const auto& pair = stencils.oppositeFaces(c, d);
      smallest = std::min(smallest, (mesh.faceCentre(pair[1]) - mesh.faceCentre(pair[0])).norm());
    }
    edges[c] = smallest;
  }
  return edges;
}

void finalisePolyCellStatistics(const PolyStencilMesh& stencils, const double* sums, const std::vector<double>& edges,
                                const std::vector<double>& stencilVolume, const StatisticsOptions& options,
                                CellFields& out, std::vector<double>& packing) {
  const PolyMesh& mesh = stencils.mesh();
  out.resize(mesh.numCells());
  packing.assign(mesh.numCells(), 0.0);
  out.nonFiniteCells = 0;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    const double* sum = sums + c * kCellSumStride;
    finaliseCellInto(c, sum, mesh.cellCentre(c), 1.0 / mesh.cellVolume(c), edges[c], options, out);
    packing[c] = stencilVolume[c] > 0.0 ? sum[cellsum::kMappedVolume] / stencilVolume[c] : 0.0;
  }
}

}  // namespace cpm
