// cpm-core: a polyhedral mesh from OpenFOAM's face-based description
// (points, faces, owner, neighbour), for the coupling on any OpenFOAM mesh
// (issue 29; docs/cpm-core.md, "Meshes").
//
// The uniform Cartesian Grid (grid.hpp) stays the fast path: index
// arithmetic, bit for bit what every committed result used. PolyMesh is the
// general path: cells of any shape (graded blockMesh, O-grid cylinders,
// snappyHexMesh), located by a bucket search and OpenFOAM's face-plane test.
// Both answer the one question the mappings ask, "which cell holds this
// point" (CellLocator).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "cpm/views.hpp"

namespace cpm {

class Grid;

// The mesh-dependent question of a mapping: the cell that holds a point.
// -1: in no cell (outside the mesh). Implementations are read-only after
// construction, so one locator may serve several threads.
class CellLocator {
 public:
  virtual ~CellLocator() = default;
  virtual std::size_t numCells() const = 0;
  virtual long cellOf(const double* p) const = 0;
};

// The uniform grid as a CellLocator: a point outside the grid's box is in no
// cell (Grid::cellOf itself clamps, as the stencils need).
class UniformLocator final : public CellLocator {
 public:
  explicit UniformLocator(const Grid& grid) : grid_(grid) {}
  std::size_t numCells() const override;
  long cellOf(const double* p) const override;

 private:
  const Grid& grid_;
};

// OpenFOAM's primitive mesh, in compressed rows: face f has the points
// facePoints[faceStart[f] .. faceStart[f+1]), ordered so that their right-hand
// normal points out of owner[f] (into neighbour[f] for an internal face).
// The internal faces come first (f < neighbour.size()), as in OpenFOAM.
struct PolyMeshData {
  std::vector<double> points;              // 3 per point
  std::vector<std::int64_t> faceStart;     // numFaces + 1
  std::vector<std::int64_t> facePoints;
  std::vector<std::int64_t> owner;         // numFaces
  std::vector<std::int64_t> neighbour;     // numInternalFaces
};

class PolyMesh final : public CellLocator {
 public:
  // Throws std::invalid_argument naming the first inconsistency (a point or
  // cell index out of range, a face of fewer than 3 points, a cell with no
  // faces or no volume).
  explicit PolyMesh(PolyMeshData data);

  std::size_t numCells() const override { return cellVolume_.size(); }
  std::size_t numFaces() const { return data_.owner.size(); }
  std::size_t numInternalFaces() const { return data_.neighbour.size(); }
  std::size_t numPoints() const { return data_.points.size() / 3; }

  // OpenFOAM's face geometry: centre and area vector from the triangles about
  // the face's point average (primitiveMeshFaceCentresAndAreas).
  Vec3 faceCentre(std::size_t f) const { return Eigen::Map<const Vec3>(faceCentre_.data() + 3 * f); }
  Vec3 faceArea(std::size_t f) const { return Eigen::Map<const Vec3>(faceArea_.data() + 3 * f); }
  // Cell centroid and volume from the pyramids on its faces about the mean
  // of its face centres (primitiveMeshCellCentresAndVols).
  Vec3 cellCentre(std::size_t c) const { return Eigen::Map<const Vec3>(cellCentre_.data() + 3 * c); }
  double cellVolume(std::size_t c) const { return cellVolume_[c]; }
  std::int64_t owner(std::size_t f) const { return data_.owner[f]; }
  std::int64_t neighbour(std::size_t f) const { return data_.neighbour[f]; }
  // The faces of cell c (internal and boundary), in face order.
  const std::int64_t* cellFacesBegin(std::size_t c) const { return cellFaces_.data() + cellFaceStart_[c]; }
  const std::int64_t* cellFacesEnd(std::size_t c) const { return cellFaces_.data() + cellFaceStart_[c + 1]; }
  // The points of face f, in its order, and point i's position.
  const std::int64_t* facePointsBegin(std::size_t f) const { return data_.facePoints.data() + data_.faceStart[f]; }
  const std::int64_t* facePointsEnd(std::size_t f) const { return data_.facePoints.data() + data_.faceStart[f + 1]; }
  Vec3 point(std::size_t i) const { return Eigen::Map<const Vec3>(data_.points.data() + 3 * i); }
  // The bounding box of cell c's points.
  void cellBounds(std::size_t c, Vec3& lo, Vec3& hi) const;
  // The mesh's bounding box.
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

  // OpenFOAM's face-plane test (polyMesh::pointInCell, FACE_PLANES): p is on
  // the inner side of every face plane of c. Exact for convex cells; two
  // cells that share a face share its plane, so inside the mesh the cells
  // tile space without gaps or overlaps up to the tolerance, which is
  // 1e-9 of the cell's size (a point on a shared face is in both).
  bool contains(std::size_t c, const double* p) const;
  // The face planes of cell c facing out of it, one row of 4 per face (unit
  // normal n, then n . C_f), numCellFaces(c) rows: the face-plane test is
  // n . p - n . C_f <= tolerance() on every row.
  std::size_t numCellFaces(std::size_t c) const { return static_cast<std::size_t>(cellFaceStart_[c + 1] - cellFaceStart_[c]); }
  const double* cellPlanes(std::size_t c) const { return cellPlanes_.data() + 4 * cellFaceStart_[c]; }
  // How deep p lies inside c: the smallest distance to c's face planes
  // (negative outside one). A ball of that radius about p is in c by the
  // same face-plane test, so a particle's parts within it need no search.
  double insideDepth(std::size_t c, const double* p) const { return -outsideDistance(c, p, nullptr); }
  // The cell holding p, or -1 when no cell does (outside the mesh). Starts
  // at `hint` (a cell, e.g. the particle's last one) and walks across the
  // face it is most outside of, as OpenFOAM's findCell does from a seed;
  // falls back to the bucket search when the walk leaves the mesh.
  long cellOf(const double* p, long hint) const;
  // The walk alone, from cell `start`, at most maxSteps faces: the cell
  // holding p, or -1 with *exitFace the boundary face the walk left the
  // mesh through (-1 when the step limit ended it). The coupling tells a
  // point past a processor face (another rank's) from one outside the
  // domain by that face's patch.
  long walk(const double* p, std::size_t start, std::int64_t* exitFace, int maxSteps = 8) const;
  long cellOf(const double* p) const override { return cellOf(p, -1); }

  std::size_t bytes() const;

 private:
  long searchBuckets(const double* p) const;
  double outsideDistance(std::size_t c, const double* p, std::int64_t* worstFace) const;

  PolyMeshData data_;
  std::vector<double> faceCentre_, faceArea_, cellCentre_, cellVolume_, cellSize_;
  std::vector<double> faceNormal_, facePlane_;   // unit normal (3) and n . C_f per face: the face-plane test
  std::vector<std::int64_t> cellFaceStart_, cellFaces_;
  std::vector<double> cellPlanes_;   // 4 per entry of cellFaces_: the face's unit normal and n . C_f, out of the cell
  Vec3 lo_, hi_;
  // Buckets: a uniform lattice over the bounding box, each listing the
  // cells whose bounding boxes overlap it (compressed rows).
  std::array<int, 3> buckets_{{1, 1, 1}};
  Vec3 bucketSize_;
  std::vector<std::int64_t> bucketStart_, bucketCells_;
};

// A structured nx x ny x nz mesh of hexahedra in OpenFOAM's layout (internal
// faces first, each face's normal out of its owner, the boundary faces axis
// by axis), cell i + nx (j + ny k) as the Grid's, its points at at(i, j, k)
// of the lattice: graded boxes and mapped cylinders for the tests, and
// ...
PolyMeshData structuredHexMesh(int nx, int ny, int nz, const std::function<Vec3(double, double, double)>& at);
// ... the uniform Grid as a PolyMesh (the general path on the fast path's
// mesh: bench/cpm_core_bench --mesh general, PolyStepper's tests).
PolyMeshData gridAsPolyMesh(const Grid& grid);

}  // namespace cpm
