/* ----------------------------------------------------------------------
   CFD-CPM: per-cell CPM fields as a legacy VTK file (ParaView, VisIt).

   STRUCTURED_POINTS with CELL_DATA: eps_s (SCALARS), U_s (VECTORS), and
   p_s, Theta, |S| (docs/model.md sections 4-6) and the particle count per cell as
   FIELD arrays, which every VTK reader loads. ASCII with 17 significant
   digits, so files of different runs compare to round-off. The file is
   written to PATH.tmp and renamed, so a crash never leaves a half file.
------------------------------------------------------------------------- */
#ifndef CFDCPM_CPM_CELL_VTK_H
#define CFDCPM_CPM_CELL_VTK_H

#include <string>

#include "cpm/cell_statistics.hpp"
#include "cpm/grid.hpp"

namespace cfdcpm {

// Throws std::runtime_error naming the path if it cannot be written.
void writeCellFieldsVtk(const std::string& path, const cpm::Grid& grid, const cpm::CellFields& cells, long step);

}  // namespace cfdcpm

#endif
