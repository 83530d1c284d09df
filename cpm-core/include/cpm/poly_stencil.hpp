// cpm-core: the particle stencil of docs/model.md section 4 on a PolyMesh
// (issue 29; docs/cpm-core.md, "Meshes": the stencil on a PolyMesh).
//
// On the uniform Grid a particle's stencil is the trilinear block of the 8
// cell centres around it, folded at the walls (grid.hpp). On a PolyMesh the
// same block is found from the mesh's own connectivity: for a point in a
// hexahedral cell c, the face of each of c's three face pairs on the point's
// side of c meet at one vertex V of c, and the cells around V are the block.
// Its weights are the trilinear ones in the point's local coordinates in the
// hexahedron of their centres (Newton's inverse of the trilinear map, exact
// in one step where the centres form a box). A boundary face folds its side
// of the block onto the cell: the missing centre is the cell's centre
// mirrored in its boundary face, as the Grid's ghost cell is, and its weight
// goes to the cell. So on a uniform mesh the weights are the Grid's to
// round-off (tests PolyStencil.*), and on any structured hexahedral mesh a
// linear field is interpolated exactly between the centres.
//
// Where no such block exists (an O-grid's block corners, where 3 or 5 cells
// meet an edge; a cell that is not a hexahedron; a centre hexahedron the
// point is not inside of), the weights fall back to inverse distance over
// the cells that share V (for a cell that is not a hexahedron, its vertex
// nearest the point). Both kinds of weights are positive and sum to 1, so
// the mapping, the same weights transposed, conserves the particle volume.
//
// A face-normal field (one value per face along its normal out of its owner,
// as polyFaceNormalGradient() gives) is interpolated as the Grid interpolates
// a face-staggered vector: along each of the home cell's directions, linear
// between the two faces of that direction of the block's cells in c's layer,
// with the other two directions' trilinear weights; the vector is the one
// whose components along the three interpolated face normals are the three
// interpolated values. Without the block (the fallback) it is the
// interpolation of OpenFOAM's cell reconstruction (fvc::reconstruct).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "cpm/poly_mesh.hpp"
#include "cpm/surface_walls.hpp"

namespace cpm {

// The most cells one stencil holds: a fallback vertex shared by more
// (snappyHexMesh's refinement interfaces) keeps its nearest cells.
constexpr int kPolyStencilCells = 24;

struct PolyStencil {
  std::int32_t homeCell = -1;   // the cell holding the point (section 5)
  int size = 0;                 // cells in cell[] / weight[]; a cell may repeat (folded corners)
  bool trilinear = false;       // the block's trilinear weights (else inverse distance)
  bool staggered = false;       // face[] / faceWeight[] hold the face-staggered interpolation
  std::array<std::int32_t, kPolyStencilCells> cell{};
  std::array<double, kPolyStencilCells> weight{};
  // Per home-cell direction d, 8 faces and their weights, the sign of the
  // face's normal against the direction included: value_d = sum w g_f and
  // normal_d = sum w n_f over them.
  std::array<std::array<std::int32_t, 8>, 3> face{};
  std::array<std::array<double, 8>, 3> faceWeight{};
  // The inverse of the matrix whose rows are the interpolated face normals
  // of the three directions: the vector from its three components.
  Eigen::Matrix3d normalsInverse = Eigen::Matrix3d::Zero();
};

// What a trilinear stencil was made of: its block (8 c + sides; -1: the
// fallback) and the clamped local coordinates. A caller that keeps it per
// particle between the mapping and the collision update (the positions do
// not change between them) rebuilds the stencil from it without the search
// (PolyStencilMesh::stencilFromKey): 32 bytes per particle.
struct PolyStencilKey {
  std::int32_t block = -1;
  Vec3 xi = Vec3::Zero();
};

class PolyStencilMesh {
 public:
  // Keeps a reference to `mesh`, which must outlive it.
  explicit PolyStencilMesh(const PolyMesh& mesh);

  const PolyMesh& mesh() const { return mesh_; }
  // The stencil of point p in cell c (the caller located it: PolyMesh::cellOf).
  // Without faces, only the cell weights (a mapping needs no more; faceVector
  // then reads the reconstruction).
  // key (not nullptr) gets what stencilFromKey needs to make it again.
  void stencil(std::size_t c, const double* p, PolyStencil& out, bool withFaces = true,
               PolyStencilKey* key = nullptr) const;
  // The stencil (with faces) of p in c from the key its stencil() gave, for
  // the same p: the same weights, without the search.
  void stencilFromKey(std::size_t c, const double* p, const PolyStencilKey& key, PolyStencil& out) const;
  // Locates p from `hint` and fills `out`; false (out.homeCell = -1) when p
  // is in no cell.
  bool locate(const double* p, long hint, PolyStencil& out, bool withFaces = true) const;

  // c is a hexahedron: 6 quadrilateral faces in 3 pairs that share no point.
  bool isHexahedron(std::size_t c) const { return directions_[c].valid; }
  // A hexahedron's d-th pair of opposite faces (d < 3; c a hexahedron).
  const std::array<std::int64_t, 2>& oppositeFaces(std::size_t c, int d) const { return directions_[c].faces[d]; }
  // The cells that share point i.
  const std::int64_t* pointCellsBegin(std::size_t i) const { return pointCells_.data() + pointCellStart_[i]; }
  const std::int64_t* pointCellsEnd(std::size_t i) const { return pointCells_.data() + pointCellStart_[i + 1]; }

  // OpenFOAM's fvc::reconstruct of a face-normal field g (per face, along
  // its normal out of the owner): per cell, (sum S_f S_f / |S_f|)^-1 sum S_f g_f
  // over all its faces. cellVectors: 3 per cell.
  void reconstruct(const double* faceNormalValues, double* cellVectors) const;
  // The face-normal field g at the stencil's point (the header comment);
  // `reconstructed` is reconstruct(g), read only where !s.staggered.
  Vec3 faceVector(const PolyStencil& s, const double* faceNormalValues, const double* reconstructed) const;

  // A hexahedron's points in the order of a trilinear map, bx + 2 by + 4 bz
  // (its first face counter-cyclic as the mesh lists it, then the point
  // across the edge from each); c must be a hexahedron.
  std::array<std::int64_t, 8> hexPoints(std::size_t c) const;

  std::size_t bytes() const;

 private:
  // A hexahedron's three pairs of opposite faces, [d][0] and [d][1].
  struct Directions {
    bool valid = false;
    std::array<std::array<std::int64_t, 2>, 3> faces{};
  };
  // The block of 2 x 2 x 2 cells about one vertex of a hexahedron c, the
  // one where c's faces of `sides` meet (bit d: the upper face of pair d),
  // built once per cell and side: the topology search and the mirrored
  // centres are the costly part of a stencil. Corner o = bx + 2 by + 4 bz
  // in c's frame (bit d: across c's side face of pair d).
  struct Block {
    bool valid = false;                      // the cells about the vertex form such a block
    bool affine = false;                     // its centres form a parallelepiped: xi = inverse (p - corner[0])
    bool staggered = false;                  // the layer cells are hexahedra aligned with c: face[] holds them
    std::int64_t vertex = -1;                // where the side faces meet (the fallback's cells are about it)
    std::array<std::int32_t, 8> source{};    // the cell of each corner (a mirrored corner: its cell)
    std::array<Vec3, 8> corner{};            // the centres, mirrored in the boundary beyond a boundary side
    Eigen::Matrix3d inverse = Eigen::Matrix3d::Zero();
    // per direction d, for the 4 corners with bit d clear in order: their
    // cell's lower and upper face along c's direction d, and the sign of
    // each face's normal against it
    std::array<std::array<std::int32_t, 8>, 3> face{};
    std::array<std::array<std::int8_t, 8>, 3> sign{};
    // the faces of each direction have one normal (a box): the matrix of
    // the face vector's solve is the inverse of those, whatever the weights
    bool constantNormals = false;
    Eigen::Matrix3d normalsInverse = Eigen::Matrix3d::Zero();
  };
  Block buildBlock(std::size_t c, int sides) const;
  // p's local coordinates in the hexahedron of the block's centres, not
  // clamped; false where Newton's iteration fails (a degenerate block).
  bool localCoordinates(const Block& block, const Vec3& p, Vec3& xi) const;
  void inverseDistance(std::size_t c, const double* p, std::int64_t vertex, PolyStencil& out) const;
  void staggeredFaces(std::size_t c, const Vec3& p, const Block& block, const std::array<double, 8>& weight,
                      PolyStencil& out) const;
  Vec3 outwardNormal(std::size_t c, std::int64_t f) const;   // unit normal of f out of c

  const PolyMesh& mesh_;
  std::vector<Directions> directions_;
  std::vector<std::int64_t> pointCellStart_, pointCells_;
  std::vector<double> reconstructInverse_;   // 9 per cell, row-major
  std::vector<double> faceUnitNormal_;       // 3 per face, out of its owner
  // per hexahedron: its axes C_f1 - C_f0 of the 3 pairs (9), and the planes
  // of its 6 faces out of it, pair by pair (n, n . C_f: 24)
  std::vector<double> cellAxes_, cellFacePlanes_;
  std::vector<Block> blocks_;                // 8 per cell (empty for a cell that is not a hexahedron)
};

// The stencil volume of each cell, W_c: the integral of its weight w_c(p)
// over where particle centres can be (the mesh, less a band of width
// `reach` along the walls), so that a uniform packing of centres maps to
// eps_s,c = sum_i w_ic V_i / W_c, one value in every cell. On a uniform
// mesh W_c is V_c (and V_c f_c with the walls' reachable fractions f_c of
// surface_walls.hpp: the fold gives a wall cell h - r of h along its
// normal). On a graded or O-grid mesh the weights of a cell spread over its
// neighbours' centres, so V_c is not what it collects: on an O-grid W_c / V_c
// runs from 0.72 (the square's corners) to 1.15 (where its blocks meet;
// docs/cpm-core.md "Meshes"). Cells clear of every wall are integrated by
// 2-point Gauss on each eighth of the hexahedron (exact where the cell's
// eighths lie in one block each, as on a uniform mesh), scaled to V_c; cells
// within `reach` of a wall, and cells that are not hexahedra, by a lattice
// of wallSamplesPerAxis^3 points over their bounding box.
std::vector<double> stencilVolumes(const PolyStencilMesh& stencils, const std::vector<SurfaceWall>& walls, double reach,
                                   int wallSamplesPerAxis = 16);

// Interpolation (section 4) of a cell field with N values per cell, and
// the mapping, its transpose: cellSums[c * stride + k] += w_c values[k].
template <int N>
inline void polyInterpolate(const PolyStencil& s, const double* field, double* out) {
  for (int k = 0; k < N; ++k) out[k] = 0.0;
  for (int q = 0; q < s.size; ++q)
    for (int k = 0; k < N; ++k) out[k] += s.weight[q] * field[static_cast<std::size_t>(s.cell[q]) * N + k];
}
template <int N, int Stride>
inline void polyMap(const PolyStencil& s, const double* values, double* cellSums) {
  for (int q = 0; q < s.size; ++q)
    for (int k = 0; k < N; ++k) cellSums[static_cast<std::size_t>(s.cell[q]) * Stride + k] += s.weight[q] * values[k];
}

}  // namespace cpm
