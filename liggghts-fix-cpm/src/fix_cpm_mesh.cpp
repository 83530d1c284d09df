/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm on any OpenFOAM mesh (see fix_cpm_mesh.h).
------------------------------------------------------------------------- */
#include "fix_cpm_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "cpm/openfoam_mesh.hpp"
#include "cpm/poly_statistics.hpp"
#include "cpm/poly_stepper.hpp"
#include "fix_cpm_stepper_options.h"

namespace cfdcpm {

struct FixCpmMesh::Surfaces {
  std::vector<cpm::SurfaceWall> walls;
};

FixCpmMesh::FixCpmMesh(const FixCpmOptions& options) : surfaces_(new Surfaces) {
  mesh_.reset(new cpm::PolyMesh(cpm::readOpenFoamPolyMesh(options.meshPath)));
  volume_ = 0.0;
  for (std::size_t c = 0; c < mesh_->numCells(); ++c) volume_ += mesh_->cellVolume(c);
  const cpm::PolyStencilMesh stencils(*mesh_);
  const std::vector<double> edges = cpm::polyCellEdges(stencils);
  smallestCell_ = *std::min_element(edges.begin(), edges.end());
  // an STL wall's triangles in buckets: a contact reads those within this
  // reach, which covers a particle (its diameter is at most the smallest
  // cell, checkParticleSizes) and the boundary check's tolerance
  double reach = smallestCell_;
  for (std::size_t f = mesh_->numInternalFaces(); f < mesh_->numFaces(); ++f)
    reach = std::max(reach, 0.25 * std::sqrt(mesh_->faceArea(f).norm()));
  cpm::WallParameters parameters;   // keyword 'wall all e mu beta0' (the parser refuses one face's)
  parameters.restitution = options.walls[XLO].restitution;
  parameters.friction = options.walls[XLO].friction;
  parameters.tangentialRestitution = options.walls[XLO].tangentialRestitution;
  for (const SurfaceOption& s : options.surfaces) {
    if (s.type == "stl") {   // two-sided: a particle stays on its centre's side
      surfaces_->walls.push_back(cpm::stlWall(s.file, parameters));
      cpm::indexTriangles(surfaces_->walls.back(), reach);
      continue;
    }
    cpm::SurfaceWall wall = cpm::primitiveWall(s.type, s.values, true, parameters);
    // the particles' side: that of the cells whose boundary faces lie on the
    // surface (an annulus' inner cylinder has its cells outside); a surface
    // that no face lies on keeps the side of the mesh's centroid
    double side = 0.0;
    for (std::size_t f = mesh_->numInternalFaces(); f < mesh_->numFaces(); ++f)
      if (onSurface(wall, f)) side += cpm::nearestContact(wall, mesh_->cellCentre(std::size_t(mesh_->owner(f)))).distance;
    if (side == 0.0) {
      cpm::Vec3 centroid = cpm::Vec3::Zero();
      for (std::size_t c = 0; c < mesh_->numCells(); ++c) centroid += mesh_->cellVolume(c) * mesh_->cellCentre(c);
      side = cpm::nearestContact(wall, centroid / volume_).distance;
    }
    if (side < 0.0) {   // the mesh is on the other side
      if (wall.shape == cpm::SurfaceShape::Plane)
        wall.normal = -wall.normal;
      else
        wall.particlesInside = !wall.particlesInside;
    }
    surfaces_->walls.push_back(wall);
  }
}

FixCpmMesh::~FixCpmMesh() = default;

std::size_t FixCpmMesh::numCells() const { return mesh_->numCells(); }

void FixCpmMesh::boundingBox(double lo[3], double hi[3]) const {
  for (int a = 0; a < 3; ++a) {
    lo[a] = mesh_->lo()[a];
    hi[a] = mesh_->hi()[a];
  }
}

// On a surface: the face's centre within a quarter of the face's size of
// it (a chord of a cylinder's polygon lies a few percent of its width
// inside the circle).
bool FixCpmMesh::onSurface(const cpm::SurfaceWall& wall, std::size_t f) const {
  const double tolerance = 0.25 * std::sqrt(mesh_->faceArea(f).norm());
  return std::abs(cpm::nearestContact(wall, mesh_->faceCentre(f)).distance) <= tolerance;
}

std::string FixCpmMesh::boundaryOffSurfaces() const {
  std::size_t off = 0, first = 0;
  for (std::size_t f = mesh_->numInternalFaces(); f < mesh_->numFaces(); ++f) {
    bool on = false;
    for (const cpm::SurfaceWall& w : surfaces_->walls) on = on || onSurface(w, f);
    if (!on && off++ == 0) first = f;
  }
  if (off == 0) return "";
  const cpm::Vec3 c = mesh_->faceCentre(first);
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "boundary face %zu of the mesh, at (%g, %g, %g), lies on none of the walls given by 'surface' (%zu of "
                "its %zu boundary faces do not): particles would leave the mesh there; add that wall, e.g. 'surface "
                "primitive zplane Z' for a plane at z = Z",
                first, c[0], c[1], c[2], off, mesh_->numFaces() - mesh_->numInternalFaces());
  return msg;
}

void FixCpmMesh::build(const FixCpmOptions& options, double dt, double meanDiameter, double meanDensity) {
  stepper_.reset();
  ParticleProperties particles;
  if (meanDiameter > 0.0) {
    particles.meanDiameter = meanDiameter;
    particles.meanDensity = meanDensity;
  }
  stepper_.reset(new cpm::PolyStepper(*mesh_, surfaces_->walls, toStepperOptions(options, dt, particles)));
}

void FixCpmMesh::cellTotals(double& maxPacking, double& massTheta, double& mass) const {
  maxPacking = massTheta = mass = 0.0;
  const cpm::CellFields& cells = stepper_->cells();
  const std::vector<double>& packing = stepper_->packing();
  for (std::size_t c = 0; c < cells.numCells(); ++c) {
    maxPacking = std::max(maxPacking, c < packing.size() ? packing[c] : 0.0);
    massTheta += cells.mass[c] * cells.theta[c];
    mass += cells.mass[c];
  }
}

double FixCpmMesh::bytes() const {
  return double(mesh_->bytes()) + (stepper_ ? double(stepper_->stencils().bytes()) : 0.0);
}

}  // namespace cfdcpm
