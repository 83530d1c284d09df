/* ----------------------------------------------------------------------
   CFD-CPM: per-cell CPM fields as a legacy VTK file (see cpm_cell_vtk.h).
------------------------------------------------------------------------- */
#include "cpm_cell_vtk.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace cfdcpm {

namespace {

void writeScalars(std::FILE* out, const char* name, const std::vector<double>& values) {
  std::fprintf(out, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
  for (double v : values) std::fprintf(out, "%.17g\n", v);
}

// A FIELD array: every reader reads all of them (only the first SCALARS and
// VECTORS of a legacy file are read unless a reader asks for all).
void writeFieldArray(std::FILE* out, const char* name, const std::vector<double>& values) {
  std::fprintf(out, "%s 1 %zu double\n", name, values.size());
  for (double v : values) std::fprintf(out, "%.17g\n", v);
}

void writeVectors(std::FILE* out, const char* name, const std::vector<double>& values) {
  std::fprintf(out, "VECTORS %s double\n", name);
  for (std::size_t i = 0; i + 2 < values.size(); i += 3)
    std::fprintf(out, "%.17g %.17g %.17g\n", values[i], values[i + 1], values[i + 2]);
}

}  // namespace

void writeCellFieldsVtk(const std::string& path, const cpm::Grid& grid, const cpm::CellFields& cells, long step) {
  const std::string tmp = path + ".tmp";
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write the cell field file '" + tmp + "' (does its folder exist?)");
  std::fprintf(out, "# vtk DataFile Version 3.0\nCFD-CPM fix cpm cell fields, step %ld\nASCII\n", step);
  std::fprintf(out, "DATASET STRUCTURED_POINTS\nDIMENSIONS %d %d %d\n", grid.cells(0) + 1, grid.cells(1) + 1,
               grid.cells(2) + 1);
  std::fprintf(out, "ORIGIN %.17g %.17g %.17g\n", grid.lo(0), grid.lo(1), grid.lo(2));
  std::fprintf(out, "SPACING %.17g %.17g %.17g\n", grid.spacing(0), grid.spacing(1), grid.spacing(2));
  std::fprintf(out, "CELL_DATA %zu\n", grid.numCells());   // cell order i + nx (j + ny k), as VTK's
  writeScalars(out, "eps_s", cells.epsS);
  writeVectors(out, "U_s", cells.solidsVelocity);
  std::fprintf(out, "FIELD cpmCellFields 4\n");
  writeFieldArray(out, "p_s", cells.pressure);
  writeFieldArray(out, "Theta", cells.theta);
  writeFieldArray(out, "strain_rate", cells.strainRate);
  writeFieldArray(out, "particles", cells.count);
  const bool ok = std::ferror(out) == 0;
  if (std::fclose(out) != 0 || !ok) throw std::runtime_error("writing '" + tmp + "' failed (disk full?)");
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
}

}  // namespace cfdcpm
