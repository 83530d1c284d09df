// cpm-core: the particle stencil of section 4 on a PolyMesh (issue 29;
// poly_stencil.hpp, docs/cpm-core.md "Meshes").
#include "cpm/poly_stencil.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace cpm {

namespace {

bool faceHasPoint(const PolyMesh& mesh, std::int64_t f, std::int64_t point) {
  return std::find(mesh.facePointsBegin(static_cast<std::size_t>(f)), mesh.facePointsEnd(static_cast<std::size_t>(f)),
                   point) != mesh.facePointsEnd(static_cast<std::size_t>(f));
}

// How far a centre hexahedron's local coordinates may reach past [0, 1]
// before the block is not taken (a point outside its centres' hexahedron:
// a skewed or strongly curved block); within it they are clamped.
constexpr double kLocalCoordinateSlack = 0.25;

// The trilinear map of a hexahedron's 8 corners (bx + 2 by + 4 bz) at the
// local coordinates xi: the point, and the Jacobian d x / d xi by columns.
void trilinearMap(const std::array<Vec3, 8>& corner, const Vec3& xi, Vec3& at, Eigen::Matrix3d& jacobian) {
  at = Vec3::Zero();
  jacobian = Eigen::Matrix3d::Zero();
  for (int o = 0; o < 8; ++o) {
    double f[3], df[3];
    for (int d = 0; d < 3; ++d) {
      const bool hi = (o >> d) & 1;
      f[d] = hi ? xi[d] : 1.0 - xi[d];
      df[d] = hi ? 1.0 : -1.0;
    }
    at += f[0] * f[1] * f[2] * corner[o];
    jacobian.col(0) += df[0] * f[1] * f[2] * corner[o];
    jacobian.col(1) += f[0] * df[1] * f[2] * corner[o];
    jacobian.col(2) += f[0] * f[1] * df[2] * corner[o];
  }
}

}  // namespace

PolyStencilMesh::PolyStencilMesh(const PolyMesh& mesh) : mesh_(mesh) {
  const std::size_t nCells = mesh.numCells();
  directions_.resize(nCells);
  reconstructInverse_.resize(9 * nCells);
  std::vector<std::int64_t> points;
  std::vector<std::vector<std::int64_t>> cellPoints(nCells);
  for (std::size_t c = 0; c < nCells; ++c) {
    const std::int64_t* fb = mesh.cellFacesBegin(c);
    const std::int64_t* fe = mesh.cellFacesEnd(c);
    points.clear();
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    bool quads = true;
    for (const std::int64_t* f = fb; f != fe; ++f) {
      points.insert(points.end(), mesh.facePointsBegin(*f), mesh.facePointsEnd(*f));
      quads = quads && mesh.facePointsEnd(*f) - mesh.facePointsBegin(*f) == 4;
      const Vec3 s = mesh.faceArea(static_cast<std::size_t>(*f));
      m += s * s.transpose() / s.norm();
    }
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(reconstructInverse_.data() + 9 * c) = m.inverse();
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    cellPoints[c] = points;
    // A hexahedron: 6 quadrilaterals on 8 points, each face with exactly one
    // face that shares none of its points (its opposite).
    if (fe - fb != 6 || !quads || points.size() != 8) continue;
    Directions dir;
    std::array<bool, 6> paired{};
    int d = 0;
    bool valid = true;
    for (int i = 0; i < 6 && valid; ++i) {
      int opposite = -1, count = 0;
      for (int j = 0; j < 6; ++j) {
        if (j == i) continue;
        bool shares = false;
        for (const std::int64_t* q = mesh.facePointsBegin(fb[i]); q != mesh.facePointsEnd(fb[i]); ++q)
          shares = shares || faceHasPoint(mesh, fb[j], *q);
        if (!shares) {
          opposite = j;
          ++count;
        }
      }
      // a degenerate cell: no single opposite, a 4th pair, or an opposite already in another pair
      if (count != 1 || (!paired[i] && (d == 3 || paired[opposite]))) valid = false;
      else if (!paired[i]) {
        paired[i] = paired[opposite] = true;
        dir.faces[d++] = {{fb[i], fb[opposite]}};
      }
    }
    dir.valid = valid && d == 3;
    directions_[c] = dir;
  }
  pointCellStart_.assign(mesh.numPoints() + 1, 0);
  for (const auto& list : cellPoints)
    for (std::int64_t i : list) ++pointCellStart_[i + 1];
  for (std::size_t i = 0; i < mesh.numPoints(); ++i) pointCellStart_[i + 1] += pointCellStart_[i];
  pointCells_.resize(pointCellStart_.back());
  std::vector<std::int64_t> fill(pointCellStart_.begin(), pointCellStart_.end() - 1);
  for (std::size_t c = 0; c < nCells; ++c)
    for (std::int64_t i : cellPoints[c]) pointCells_[fill[i]++] = static_cast<std::int64_t>(c);
  // What a stencil reads of the mesh, once: unit face normals, each
  // hexahedron's axes and face planes, and its 8 blocks.
  faceUnitNormal_.resize(3 * mesh.numFaces());
  for (std::size_t f = 0; f < mesh.numFaces(); ++f)
    Eigen::Map<Vec3>(faceUnitNormal_.data() + 3 * f) = mesh.faceArea(f).normalized();
  cellAxes_.assign(9 * nCells, 0.0);
  cellFacePlanes_.assign(24 * nCells, 0.0);
  blocks_.resize(8 * nCells);
  for (std::size_t c = 0; c < nCells; ++c) {
    if (!directions_[c].valid) continue;
    for (int d = 0; d < 3; ++d) {
      const auto& pair = directions_[c].faces[d];
      Eigen::Map<Vec3>(cellAxes_.data() + 9 * c + 3 * d) = mesh.faceCentre(pair[1]) - mesh.faceCentre(pair[0]);
      for (int side = 0; side < 2; ++side) {
        double* plane = cellFacePlanes_.data() + 24 * c + 8 * d + 4 * side;
        const Vec3 n = outwardNormal(c, pair[side]);
        for (int a = 0; a < 3; ++a) plane[a] = n[a];
        plane[3] = n.dot(mesh.faceCentre(pair[side]));
      }
    }
    for (int sides = 0; sides < 8; ++sides) blocks_[8 * c + sides] = buildBlock(c, sides);
  }
}

Vec3 PolyStencilMesh::outwardNormal(std::size_t c, std::int64_t f) const {
  const Vec3 n = mesh_.faceArea(static_cast<std::size_t>(f)).normalized();
  return mesh_.owner(static_cast<std::size_t>(f)) == static_cast<std::int64_t>(c) ? n : Vec3(-n);
}

bool PolyStencilMesh::locate(const double* p, long hint, PolyStencil& out, bool withFaces) const {
  const long c = mesh_.cellOf(p, hint);
  if (c < 0) {
    out.homeCell = -1;
    out.size = 0;
    out.trilinear = out.staggered = false;
    return false;
  }
  stencil(static_cast<std::size_t>(c), p, out, withFaces);
  return true;
}

void PolyStencilMesh::stencilFromKey(std::size_t c, const double* p, const PolyStencilKey& key, PolyStencil& out) const {
  if (key.block < 0) {
    stencil(c, p, out, true);
    return;
  }
  const Block& block = blocks_[static_cast<std::size_t>(key.block)];
  out.homeCell = static_cast<std::int32_t>(c);
  out.size = 8;
  out.trilinear = true;
  out.staggered = false;
  const Vec3& t = key.xi;
  std::array<double, 8> w;
  for (int o = 0; o < 8; ++o) {
    w[o] = (o & 1 ? t[0] : 1.0 - t[0]) * (o & 2 ? t[1] : 1.0 - t[1]) * (o & 4 ? t[2] : 1.0 - t[2]);
    out.cell[o] = block.source[o];
    out.weight[o] = w[o];
  }
  if (block.staggered) staggeredFaces(c, Vec3(p[0], p[1], p[2]), block, w, out);
}

void PolyStencilMesh::stencil(std::size_t c, const double* p, PolyStencil& out, bool withFaces,
                              PolyStencilKey* key) const {
  if (key) key->block = -1;
  // only the fields the stencil sets (its arrays are filled up to size, and
  // face[] only where staggered): a reset of the whole struct would cost a
  // good part of a stencil
  out.homeCell = static_cast<std::int32_t>(c);
  out.size = 0;
  out.trilinear = out.staggered = false;
  const Vec3 x(p[0], p[1], p[2]);
  std::int64_t vertex = -1;
  if (directions_[c].valid) {
    // The block of the centre hexahedron that holds p: first guess, the
    // face of each pair on p's side of c's centre (the lower face on the
    // centre plane itself, as the Grid's lower pair there); where p's local
    // coordinate along d is below 0 (a curved mesh's centre surfaces are not
    // c's planes) the block on the other side of d, at most three times,
    // keeping the block p is least outside of.
    const Vec3 offset = x - mesh_.cellCentre(c);
    int sides = 0;
    for (int d = 0; d < 3; ++d)
      if (Eigen::Map<const Vec3>(cellAxes_.data() + 9 * c + 3 * d).dot(offset) > 0.0) sides |= 1 << d;
    const Block* best = nullptr;
    Vec3 bestXi = Vec3::Zero(), xi;
    double bestExcess = std::numeric_limits<double>::max();
    for (int attempt = 0; attempt < 4; ++attempt) {
      const Block& block = blocks_[8 * c + sides];
      if (vertex < 0) vertex = block.vertex;
      if (!block.valid || !localCoordinates(block, x, xi)) break;
      double excess = 0.0;
      for (int d = 0; d < 3; ++d) excess = std::max({excess, -xi[d], xi[d] - 1.0});
      if (excess < bestExcess) {
        bestExcess = excess;
        best = &block;
        bestXi = xi;
      }
      if (excess <= 1e-12) break;
      int flip = 0;
      for (int d = 0; d < 3; ++d)
        if (xi[d] < 0.0) flip |= 1 << d;
      if (flip == 0) break;
      sides ^= flip;
    }
    if (best && bestExcess <= kLocalCoordinateSlack) {
      out.size = 8;
      out.trilinear = true;
      const Vec3 t = bestXi.cwiseMax(0.0).cwiseMin(1.0);
      std::array<double, 8> w;
      for (int o = 0; o < 8; ++o) {
        w[o] = (o & 1 ? t[0] : 1.0 - t[0]) * (o & 2 ? t[1] : 1.0 - t[1]) * (o & 4 ? t[2] : 1.0 - t[2]);
        out.cell[o] = best->source[o];
        out.weight[o] = w[o];
      }
      if (withFaces && best->staggered) staggeredFaces(c, x, *best, w, out);
      if (key) {
        key->block = static_cast<std::int32_t>(best - blocks_.data());
        key->xi = t;
      }
      return;
    }
  }
  if (vertex < 0) {   // not a hexahedron: the cell's vertex nearest the point
    double nearest = std::numeric_limits<double>::max();
    for (const std::int64_t* f = mesh_.cellFacesBegin(c); f != mesh_.cellFacesEnd(c); ++f)
      for (const std::int64_t* q = mesh_.facePointsBegin(*f); q != mesh_.facePointsEnd(*f); ++q) {
        const double d = (mesh_.point(static_cast<std::size_t>(*q)) - x).squaredNorm();
        if (d < nearest) {
          nearest = d;
          vertex = *q;
        }
      }
  }
  inverseDistance(c, p, vertex, out);
}

PolyStencilMesh::Block PolyStencilMesh::buildBlock(std::size_t c, int sides) const {
  Block block;
  const Directions& dir = directions_[c];
  std::array<std::int64_t, 3> side;
  for (int d = 0; d < 3; ++d) side[d] = dir.faces[d][(sides >> d) & 1];
  for (const std::int64_t* q = mesh_.facePointsBegin(side[0]); q != mesh_.facePointsEnd(side[0]); ++q)
    if (faceHasPoint(mesh_, side[1], *q) && faceHasPoint(mesh_, side[2], *q)) block.vertex = *q;
  if (block.vertex < 0) return block;
  const std::int64_t vertex = block.vertex;
  std::array<Vec3, 3> normal, onFace;   // c's side faces: out of c, and a point on each
  int wallMask = 0;
  for (int d = 0; d < 3; ++d) {
    normal[d] = outwardNormal(c, side[d]);
    onFace[d] = mesh_.faceCentre(static_cast<std::size_t>(side[d]));
    if (static_cast<std::size_t>(side[d]) >= mesh_.numInternalFaces()) wallMask |= 1 << d;
  }
  // The cells around the vertex as a block of 2 x 2 x 2 (fewer by the
  // boundary sides), by their faces, not their positions (an O-grid's cells
  // are skewed where its blocks meet): c, the neighbour across each side
  // face, then each cell that shares a face with two of those (two bits),
  // then the cell that shares a face with three of the latter.
  const std::int64_t* around = pointCellsBegin(static_cast<std::size_t>(vertex));
  const int count = static_cast<int>(pointCellsEnd(static_cast<std::size_t>(vertex)) - around);
  const int walls = (wallMask & 1) + ((wallMask >> 1) & 1) + ((wallMask >> 2) & 1);
  if (count != 1 << (3 - walls)) return block;
  std::array<int, 8> octant;
  octant.fill(-1);
  for (int i = 0; i < count; ++i)
    if (around[i] == static_cast<std::int64_t>(c)) octant[i] = 0;
  for (int d = 0; d < 3; ++d) {
    if (wallMask & (1 << d)) continue;
    const auto f = static_cast<std::size_t>(side[d]);
    const std::int64_t across = mesh_.owner(f) == static_cast<std::int64_t>(c) ? mesh_.neighbour(f) : mesh_.owner(f);
    for (int i = 0; i < count; ++i)
      if (around[i] == across) octant[i] = 1 << d;
  }
  const auto sharesFace = [&](std::int64_t a, std::int64_t b) {
    for (const std::int64_t* f = mesh_.cellFacesBegin(static_cast<std::size_t>(a)); f != mesh_.cellFacesEnd(static_cast<std::size_t>(a)); ++f)
      if (static_cast<std::size_t>(*f) < mesh_.numInternalFaces() &&
          (mesh_.owner(static_cast<std::size_t>(*f)) == b || mesh_.neighbour(static_cast<std::size_t>(*f)) == b))
        return true;
    return false;
  };
  for (int bits = 2; bits <= 3; ++bits) {
    std::array<int, 8> assigned = octant;
    for (int i = 0; i < count; ++i) {
      if (octant[i] >= 0) continue;
      int combined = 0, touching = 0;
      for (int j = 0; j < count; ++j)
        if (octant[j] > 0 && __builtin_popcount(static_cast<unsigned>(octant[j])) == bits - 1 && sharesFace(around[i], around[j])) {
          combined |= octant[j];
          ++touching;
        }
      if (touching == bits && __builtin_popcount(static_cast<unsigned>(combined)) == bits) assigned[i] = combined;
    }
    octant = assigned;
  }
  std::array<std::int32_t, 8> blockCell;
  blockCell.fill(-1);
  for (int i = 0; i < count; ++i) {
    if (octant[i] < 0 || (octant[i] & wallMask) != 0 || blockCell[octant[i]] >= 0) return block;
    blockCell[octant[i]] = static_cast<std::int32_t>(around[i]);
  }

  // The centres' hexahedron; an octant beyond a boundary side is its cell's
  // centre mirrored in that cell's boundary face at the vertex (the Grid's
  // ghost cell), and its weight goes to the cell (the fold).
  std::array<Vec3, 8> corner;
  for (int o = 0; o < 8; ++o) {
    block.source[o] = blockCell[o & ~wallMask];
    const auto src = static_cast<std::size_t>(block.source[o]);
    Vec3 centre = mesh_.cellCentre(src);
    for (int d = 0; d < 3; ++d) {
      if (!(o & wallMask & (1 << d))) continue;
      Vec3 n = normal[d], at = onFace[d];
      double aligned = -1.0;
      for (const std::int64_t* f = mesh_.cellFacesBegin(src); f != mesh_.cellFacesEnd(src); ++f) {
        if (static_cast<std::size_t>(*f) < mesh_.numInternalFaces() || !faceHasPoint(mesh_, *f, vertex)) continue;
        const Vec3 nf = outwardNormal(src, *f);
        if (nf.dot(normal[d]) > aligned) {
          aligned = nf.dot(normal[d]);
          n = nf;
          at = mesh_.faceCentre(static_cast<std::size_t>(*f));
        }
      }
      centre -= 2.0 * n.dot(centre - at) * n;
    }
    corner[o] = centre;
  }

  block.corner = corner;
  block.valid = true;
  // a parallelepiped (a uniform or graded box): the trilinear map is affine
  const Vec3 e[3] = {corner[1] - corner[0], corner[2] - corner[0], corner[4] - corner[0]};
  double size = 0.0, misfit = 0.0;
  for (int o = 0; o < 8; ++o) {
    Vec3 affine = corner[0];
    for (int d = 0; d < 3; ++d)
      if (o & (1 << d)) affine += e[d];
    misfit = std::max(misfit, (corner[o] - affine).norm());
    size = std::max(size, (corner[o] - corner[0]).norm());
  }
  Eigen::Matrix3d edges;
  for (int d = 0; d < 3; ++d) edges.col(d) = e[d];
  const double det = edges.determinant();
  if (misfit <= 1e-12 * size && std::abs(det) > 1e-30 * size * size * size) {
    block.affine = true;
    block.inverse = edges.inverse();
  }
  // the face-staggered part: the layer cells' faces along each of c's directions
  block.staggered = true;
  for (int d = 0; d < 3 && block.staggered; ++d) {
    const Vec3 axis = Eigen::Map<const Vec3>(cellAxes_.data() + 9 * c + 3 * d);
    int q = 0;
    for (int o = 0; o < 8 && block.staggered; ++o) {
      if (o & (1 << d)) continue;   // c's layer along d
      const auto cell = static_cast<std::size_t>(block.source[o]);
      const Directions& dx = directions_[cell];
      if (!dx.valid) {
        block.staggered = false;
        break;
      }
      // the pair of the layer's cell that runs along c's direction d
      int best = -1;
      double bestCosine = 0.5;
      for (int e2 = 0; e2 < 3; ++e2) {
        const Vec3 ax = mesh_.faceCentre(dx.faces[e2][1]) - mesh_.faceCentre(dx.faces[e2][0]);
        const double cosine = ax.dot(axis) / (ax.norm() * axis.norm());
        if (std::abs(cosine) > bestCosine) {
          bestCosine = std::abs(cosine);
          best = e2;
        }
      }
      if (best < 0) {
        block.staggered = false;
        break;
      }
      const Vec3 ax = mesh_.faceCentre(dx.faces[best][1]) - mesh_.faceCentre(dx.faces[best][0]);
      const bool flipped = ax.dot(axis) < 0.0;
      for (const std::int64_t f : {dx.faces[best][flipped ? 1 : 0], dx.faces[best][flipped ? 0 : 1]}) {
        block.face[d][q] = static_cast<std::int32_t>(f);
        block.sign[d][q] = mesh_.faceArea(static_cast<std::size_t>(f)).dot(axis) < 0.0 ? -1 : 1;
        ++q;
      }
    }
  }
  // faces of one normal per direction (a box, graded or not): the
  // interpolated normals are those, whatever the weights, and so is the
  // matrix a face vector is solved with
  block.constantNormals = block.staggered;
  Eigen::Matrix3d normals;
  for (int d = 0; d < 3 && block.constantNormals; ++d) {
    const auto normalOf = [&](int q) {
      return Vec3(block.sign[d][q] * Eigen::Map<const Vec3>(faceUnitNormal_.data() + 3 * static_cast<std::size_t>(block.face[d][q])));
    };
    for (int q = 1; q < 8; ++q) block.constantNormals = block.constantNormals && (normalOf(q) - normalOf(0)).norm() <= 1e-12;
    normals.row(d) = normalOf(0).transpose();
  }
  if (block.constantNormals) block.normalsInverse = normals.inverse();
  return block;
}

bool PolyStencilMesh::localCoordinates(const Block& block, const Vec3& x, Vec3& xi) const {
  if (block.affine) {
    xi = block.inverse * (x - block.corner[0]);
    return true;
  }
  // Newton's inverse of the trilinear map of the corners
  const auto& corner = block.corner;
  xi = Vec3::Constant(0.5);
  for (int iteration = 0; iteration < 20; ++iteration) {
    Vec3 at;
    Eigen::Matrix3d jacobian;
    trilinearMap(corner, xi, at, jacobian);
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
    const Vec3 step = jacobian.inverse() * (at - x);
    xi -= step;
    if (!xi.allFinite() || xi.cwiseAbs().maxCoeff() > 10.0) return false;
    if (step.cwiseAbs().maxCoeff() < 1e-14) break;
  }
  return true;
}

void PolyStencilMesh::staggeredFaces(std::size_t c, const Vec3& x, const Block& block, const std::array<double, 8>& w,
                                     PolyStencil& out) const {
  Eigen::Matrix3d normals;
  for (int d = 0; d < 3; ++d) {
    // c's local coordinate between its two faces of d, from the face planes
    const double* minus = cellFacePlanes_.data() + 24 * c + 8 * d;
    const double* plus = minus + 4;
    const double toMinus = minus[3] - (minus[0] * x[0] + minus[1] * x[1] + minus[2] * x[2]);
    const double toPlus = plus[3] - (plus[0] * x[0] + plus[1] * x[1] + plus[2] * x[2]);
    const double frac = std::clamp(toMinus / (toMinus + toPlus), 0.0, 1.0);
    Vec3 n = Vec3::Zero();
    int q = 0;
    for (int o = 0; o < 8; ++o) {
      if (o & (1 << d)) continue;
      const double layerWeight = w[o] + w[o | (1 << d)];
      for (const double part : {1.0 - frac, frac}) {
        const std::int32_t f = block.face[d][q];
        const double weight = block.sign[d][q] * layerWeight * part;
        out.face[d][q] = f;
        out.faceWeight[d][q] = weight;
        if (!block.constantNormals) n += weight * Eigen::Map<const Vec3>(faceUnitNormal_.data() + 3 * static_cast<std::size_t>(f));
        ++q;
      }
    }
    normals.row(d) = n.transpose();
  }
  out.normalsInverse = block.constantNormals ? block.normalsInverse : Eigen::Matrix3d(normals.inverse());
  out.staggered = true;
}

void PolyStencilMesh::inverseDistance(std::size_t c, const double* p, std::int64_t vertex, PolyStencil& out) const {
  const Vec3 x(p[0], p[1], p[2]);
  std::vector<std::pair<double, std::int32_t>> near;
  if (vertex >= 0)
    for (const std::int64_t* q = pointCellsBegin(static_cast<std::size_t>(vertex)); q != pointCellsEnd(static_cast<std::size_t>(vertex)); ++q)
      near.emplace_back((mesh_.cellCentre(static_cast<std::size_t>(*q)) - x).norm(), static_cast<std::int32_t>(*q));
  if (near.empty()) near.emplace_back(0.0, static_cast<std::int32_t>(c));
  if (near.size() > static_cast<std::size_t>(kPolyStencilCells)) {
    std::partial_sort(near.begin(), near.begin() + kPolyStencilCells, near.end());
    near.resize(kPolyStencilCells);
  }
  // A point on a centre takes its cell alone (1e-9 of the cell's size).
  const double floor = 1e-9 * std::cbrt(mesh_.cellVolume(c));
  double sum = 0.0;
  out.size = static_cast<int>(near.size());
  for (int q = 0; q < out.size; ++q) {
    out.cell[q] = near[q].second;
    out.weight[q] = 1.0 / std::max(near[q].first, floor);
    sum += out.weight[q];
  }
  for (int q = 0; q < out.size; ++q) out.weight[q] /= sum;
  out.trilinear = false;
  out.staggered = false;
}

void PolyStencilMesh::reconstruct(const double* g, double* cellVectors) const {
  for (std::size_t c = 0; c < mesh_.numCells(); ++c) {
    Vec3 sum = Vec3::Zero();
    for (const std::int64_t* f = mesh_.cellFacesBegin(c); f != mesh_.cellFacesEnd(c); ++f)
      sum += g[*f] * mesh_.faceArea(static_cast<std::size_t>(*f));   // S_f g_f: the same from either cell
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> inverse(reconstructInverse_.data() + 9 * c);
    Eigen::Map<Vec3>(cellVectors + 3 * c) = inverse * sum;
  }
}

Vec3 PolyStencilMesh::faceVector(const PolyStencil& s, const double* g, const double* reconstructed) const {
  if (!s.staggered) {
    Vec3 v;
    polyInterpolate<3>(s, reconstructed, v.data());
    return v;
  }
  Vec3 along;
  for (int d = 0; d < 3; ++d) {
    double value = 0.0;
    for (int q = 0; q < 8; ++q) value += s.faceWeight[d][q] * g[s.face[d][q]];
    along[d] = value;
  }
  return s.normalsInverse * along;
}

std::array<std::int64_t, 8> PolyStencilMesh::hexPoints(std::size_t c) const {
  const std::int64_t bottom = directions_[c].faces[0][0], top = directions_[c].faces[0][1];
  std::array<std::int64_t, 8> points{};
  const std::int64_t* b = mesh_.facePointsBegin(static_cast<std::size_t>(bottom));
  static const int kCyclic[4] = {0, 1, 3, 2};   // the face's i-th point is corner bx + 2 by
  for (int i = 0; i < 4; ++i) {
    points[kCyclic[i]] = b[i];
    // across the edge: the neighbour of b[i] on a side face that is on the top face
    for (const std::int64_t* f = mesh_.cellFacesBegin(c); f != mesh_.cellFacesEnd(c); ++f) {
      if (*f == bottom || *f == top) continue;
      const std::int64_t* fb = mesh_.facePointsBegin(static_cast<std::size_t>(*f));
      const int n = static_cast<int>(mesh_.facePointsEnd(static_cast<std::size_t>(*f)) - fb);
      for (int k = 0; k < n; ++k) {
        if (fb[k] != b[i]) continue;
        for (const std::int64_t q : {fb[(k + 1) % n], fb[(k + n - 1) % n]})
          if (faceHasPoint(mesh_, top, q)) points[4 + kCyclic[i]] = q;
      }
    }
  }
  return points;
}

std::vector<double> stencilVolumes(const PolyStencilMesh& stencils, const std::vector<SurfaceWall>& walls, double reach,
                                   int wallSamplesPerAxis) {
  if (wallSamplesPerAxis < 1) throw std::invalid_argument("cpm: stencilVolumes needs at least 1 sample per axis");
  const PolyMesh& mesh = stencils.mesh();
  std::vector<double> volume(mesh.numCells(), 0.0);
  std::vector<std::pair<Vec3, double>> samples;   // position and weight, of one cell
  PolyStencil s;
  const double gauss = 0.5 / std::sqrt(3.0);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    samples.clear();
    double sum = 0.0;
    if (stencils.isHexahedron(c) && cellClearOfWalls(mesh, walls, c, reach)) {
      // 2-point Gauss on each eighth of the cell's trilinear map, |det J| weights
      const std::array<std::int64_t, 8> points = stencils.hexPoints(c);
      std::array<Vec3, 8> corner;
      for (int o = 0; o < 8; ++o) corner[o] = mesh.point(static_cast<std::size_t>(points[o]));
      for (int g = 0; g < 64; ++g) {
        Vec3 xi;
        for (int d = 0; d < 3; ++d) {
          const int eighth = (g >> d) & 1, node = (g >> (d + 3)) & 1;
          xi[d] = 0.5 * eighth + 0.25 + (node ? gauss : -gauss) * 0.5;
        }
        Vec3 at;
        Eigen::Matrix3d jacobian;
        trilinearMap(corner, xi, at, jacobian);
        const double w = std::abs(jacobian.determinant());
        samples.emplace_back(at, w);
        sum += w;
      }
      for (auto& sample : samples) sample.second *= mesh.cellVolume(c) / sum;   // the mesh's own V_c
    } else {
      // a lattice over the bounding box: the points in the cell, those in reach
      Vec3 lo, hi;
      mesh.cellBounds(c, lo, hi);
      std::size_t inside = 0;
      const int n = wallSamplesPerAxis;
      const Vec3 spacing = (hi - lo) / n;
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const Vec3 p = lo + Vec3(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(spacing);
            if (!mesh.contains(c, p.data())) continue;
            ++inside;
            // the part of the sample's box in reach of every wall: linear in
            // the wall's distance across the box's extent along its normal
            // (exact for a plane across an axis), not the centre's 0 or 1,
            // whose rounding to the lattice would bias a thin band
            double part = 1.0;
            for (const SurfaceWall& wall : walls) {
              if (!wall.parameters.enabled) continue;
              const SurfaceContact contact = nearestContact(wall, p);
              const double halfExtent = 0.5 * contact.normal.cwiseAbs().dot(spacing);
              part *= std::clamp(0.5 + (contact.distance - reach) / (2.0 * halfExtent), 0.0, 1.0);
            }
            if (part > 0.0) samples.emplace_back(p, part);
          }
      for (auto& sample : samples) sample.second *= mesh.cellVolume(c) / static_cast<double>(inside);
    }
    for (const auto& [p, w] : samples) {
      stencils.stencil(c, p.data(), s, false);
      for (int q = 0; q < s.size; ++q) volume[static_cast<std::size_t>(s.cell[q])] += w * s.weight[q];
    }
  }
  return volume;
}

std::size_t PolyStencilMesh::bytes() const {
  return directions_.capacity() * sizeof(Directions) + blocks_.capacity() * sizeof(Block) +
         (pointCellStart_.capacity() + pointCells_.capacity()) * sizeof(std::int64_t) +
         (reconstructInverse_.capacity() + faceUnitNormal_.capacity() + cellAxes_.capacity() + cellFacePlanes_.capacity()) *
             sizeof(double);
}

}  // namespace cpm