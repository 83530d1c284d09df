// cpm-core: the cell sums and statistics of docs/model.md sections 4-5 on a
// PolyMesh (issue 29; docs/cpm-core.md "Meshes"). The same 29 sums per cell
// as cell_statistics.hpp, with the mapped entries spread by the polyhedral
// stencil (poly_stencil.hpp) and the moments taken about the home cell's
// OpenFOAM centroid; the same finaliseCell per cell. On a uniform mesh they
// are the Grid's sums and fields to round-off (tests PolyStatistics.*).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpm/cell_statistics.hpp"
#include "cpm/poly_stencil.hpp"

namespace cpm {

// Clears sums (kCellSumStride per cell) and adds every particle. homeCell
// holds one entry per particle: on entry the cell to start its search from
// (its last one; -1: none), on return the cell holding it, or -1 when it is
// in no cell, which then adds nothing. Returns the number of those.
// keys (not nullptr): each particle's stencil key, for the collision update.
std::size_t accumulatePolyCellSums(const PolyStencilMesh& stencils, const ParticleArrays& particles, double* sums,
                                   std::int32_t* homeCell, PolyStencilKey* keys = nullptr);

// The smallest edge of each cell, for the spread threshold of section 5: a
// hexahedron's smallest distance between the centres of opposite faces;
// the cube root of the volume for any other cell.
std::vector<double> polyCellEdges(const PolyStencilMesh& stencils);

// Sums -> the fields of finaliseCellStatistics (eps_s and the bulk density
// over V_c, as the gas sees them), and packing[c] = mapped volume / W_c, the
// packing a uniform spread of centres reads as one value (stencilVolumes();
// docs/model.md section 4, "Any mesh"). out and packing get numCells entries.
void finalisePolyCellStatistics(const PolyStencilMesh& stencils, const double* sums, const std::vector<double>& edges,
                                const std::vector<double>& stencilVolume, const StatisticsOptions& options,
                                CellFields& out, std::vector<double>& packing);

}  // namespace cpm
