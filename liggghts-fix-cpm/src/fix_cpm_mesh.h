/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm on any OpenFOAM mesh (keyword `mesh`, issue 29;
   doc/fix_cpm.txt, docs/fix_cpm.md "Any mesh").

   The mesh, its walls (keyword `surface`) and cpm-core's PolyStepper, the
   general path beside the uniform grid's Stepper. No LIGGGHTS header (and
   C++11 here: fix_cpm.h, which LIGGGHTS' own sources see, names it).
------------------------------------------------------------------------- */
#ifndef CFDCPM_FIX_CPM_MESH_H
#define CFDCPM_FIX_CPM_MESH_H

#include <cstddef>
#include <memory>
#include <string>

#include "fix_cpm_options.h"

namespace cpm { class PolyMesh; class PolyStepper; struct SurfaceWall; }

namespace cfdcpm {

class FixCpmMesh {
 public:
  // Reads options.meshPath (OpenFOAM's polyMesh, ascii or binary) and makes
  // the surfaces, each on the side of the cells whose boundary faces lie on
  // it (of the mesh's centroid where none does). Throws
  // std::runtime_error or std::invalid_argument naming what is wrong.
  explicit FixCpmMesh(const FixCpmOptions& options);
  ~FixCpmMesh();

  std::size_t numCells() const;
  double volume() const { return volume_; }   // of all cells [m^3]
  double smallestCellSize() const { return smallestCell_; }
  void boundingBox(double lo[3], double hi[3]) const;
  // Every boundary face must lie on a surface, or particles leave the
  // mesh there: "" when each does, else a message naming the first face
  // that lies on none and how many do not.
  std::string boundaryOffSurfaces() const;

  // The stepper of this run: dt and the particles' mean diameter and
  // density (the stress models' parameters). Throws std::invalid_argument
  // for an option the general path does not have yet.
  void build(const FixCpmOptions& options, double dt, double meanDiameter, double meanDensity);
  cpm::PolyStepper& stepper() { return *stepper_; }
  const cpm::PolyStepper& stepper() const { return *stepper_; }
  bool built() const { return static_cast<bool>(stepper_); }
  // Over the cells of the last finalise(): the largest packing, and the
  // sums of M Theta and M for the mass-weighted mean Theta.
  void cellTotals(double& maxPacking, double& massTheta, double& mass) const;
  double bytes() const;

 private:
  std::unique_ptr<cpm::PolyMesh> mesh_;
  struct Surfaces;
  std::unique_ptr<Surfaces> surfaces_;
  std::unique_ptr<cpm::PolyStepper> stepper_;
  double smallestCell_ = 0.0, volume_ = 0.0;
  bool onSurface(const cpm::SurfaceWall& wall, std::size_t boundaryFace) const;
};

}  // namespace cfdcpm

#endif
