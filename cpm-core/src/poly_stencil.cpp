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
      if (count != 1) valid = false;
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
}

Vec3 PolyStencilMesh::outwardNormal(std::size_t c, std::int64_t f) const {
  const Vec3 n = mesh_.faceArea(static_cast<std::size_t>(f)).normalized();
  return mesh_.owner(static_cast<std::size_t>(f)) == static_cast<std::int64_t>(c) ? n : Vec3(-n);
}

bool PolyStencilMesh::locate(const double* p, long hint, PolyStencil& out) const {
  const long c = mesh_.cellOf(p, hint);
  if (c < 0) {
    out = PolyStencil{};
    return false;
  }
  stencil(static_cast<std::size_t>(c), p, out);
  return true;
}

std::int64_t PolyStencilMesh::commonVertex(const std::array<std::int64_t, 3>& side) const {
  for (const std::int64_t* q = mesh_.facePointsBegin(side[0]); q != mesh_.facePointsEnd(side[0]); ++q)
    if (faceHasPoint(mesh_, side[1], *q) && faceHasPoint(mesh_, side[2], *q)) return *q;
  return -1;
}

void PolyStencilMesh::stencil(std::size_t c, const double* p, PolyStencil& out) const {
  out = PolyStencil{};
  out.homeCell = static_cast<std::int32_t>(c);
  const Vec3 x(p[0], p[1], p[2]);
  std::int64_t vertex = -1;
  const Directions& dir = directions_[c];
  if (dir.valid) {
    // The block of the centre hexahedron that holds p: first guess, the
    // face of each pair on p's side of c's centre (the lower face on the
    // centre plane itself, as the Grid's lower pair there); where p's local
    // coordinate along d is below 0 (a curved mesh's centre surfaces are not
    // c's planes) the block on the other side of d, at most three times,
    // keeping the block p is least outside of.
    const Vec3 centre = mesh_.cellCentre(c);
    std::array<std::int64_t, 3> side;
    for (int d = 0; d < 3; ++d) {
      const Vec3 axis = mesh_.faceCentre(dir.faces[d][1]) - mesh_.faceCentre(dir.faces[d][0]);
      side[d] = axis.dot(x - centre) > 0.0 ? dir.faces[d][1] : dir.faces[d][0];
    }
    Block best, block;
    double bestExcess = std::numeric_limits<double>::max();
    for (int attempt = 0; attempt < 4; ++attempt) {
      const std::int64_t v = commonVertex(side);
      if (v < 0) break;
      if (vertex < 0) vertex = v;
      if (!solveBlock(c, p, side, v, block)) break;
      double excess = 0.0;
      for (int d = 0; d < 3; ++d) excess = std::max({excess, -block.xi[d], block.xi[d] - 1.0});
      if (excess < bestExcess) {
        bestExcess = excess;
        best = block;
      }
      if (excess <= 1e-12) break;
      bool flipped = false;
      for (int d = 0; d < 3; ++d)
        if (block.xi[d] < 0.0) {
          side[d] = side[d] == dir.faces[d][0] ? dir.faces[d][1] : dir.faces[d][0];
          flipped = true;
        }
      if (!flipped) break;
    }
    if (bestExcess <= kLocalCoordinateSlack) {
      out.size = 8;
      out.trilinear = true;
      std::array<double, 8> w;
      for (int o = 0; o < 8; ++o) {
        const Vec3 xi = best.xi.cwiseMax(0.0).cwiseMin(1.0);
        w[o] = (o & 1 ? xi[0] : 1.0 - xi[0]) * (o & 2 ? xi[1] : 1.0 - xi[1]) * (o & 4 ? xi[2] : 1.0 - xi[2]);
        out.cell[o] = best.source[o];
        out.weight[o] = w[o];
      }
      staggeredFaces(c, p, out, best.source, w);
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

bool PolyStencilMesh::solveBlock(std::size_t c, const double* p, const std::array<std::int64_t, 3>& side,
                                 std::int64_t vertex, Block& block) const {
  const Vec3 x(p[0], p[1], p[2]);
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
  if (count != 1 << (3 - walls)) return false;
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
    if (octant[i] < 0 || (octant[i] & wallMask) != 0 || blockCell[octant[i]] >= 0) return false;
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

  // Newton's inverse of the trilinear map of the corners.
  Vec3& xi = block.xi;
  xi = Vec3::Constant(0.5);
  for (int iteration = 0; iteration < 20; ++iteration) {
    Vec3 at = Vec3::Zero();
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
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
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
    const Vec3 step = jacobian.inverse() * (at - x);
    xi -= step;
    if (!xi.allFinite() || xi.cwiseAbs().maxCoeff() > 10.0) return false;
    if (step.cwiseAbs().maxCoeff() < 1e-14) break;
  }
  return true;
}

void PolyStencilMesh::staggeredFaces(std::size_t c, const double* p, PolyStencil& out,
                                     const std::array<std::int32_t, 8>& source, const std::array<double, 8>& w) const {
  const Vec3 x(p[0], p[1], p[2]);
  const Directions& dc = directions_[c];
  for (int d = 0; d < 3; ++d) {
    const std::int64_t minus = dc.faces[d][0], plus = dc.faces[d][1];
    const Vec3 axis = mesh_.faceCentre(plus) - mesh_.faceCentre(minus);
    // c's local coordinate between its two faces of d, from the face planes
    const double toMinus = outwardNormal(c, minus).dot(mesh_.faceCentre(minus) - x);
    const double toPlus = outwardNormal(c, plus).dot(mesh_.faceCentre(plus) - x);
    const double frac = std::clamp(toMinus / (toMinus + toPlus), 0.0, 1.0);
    int q = 0;
    for (int o = 0; o < 8; ++o) {
      if (o & (1 << d)) continue;   // c's layer along d
      const auto cell = static_cast<std::size_t>(source[o]);
      const Directions& dx = directions_[cell];
      if (!dx.valid) return;   // out.staggered stays false
      // the pair of the layer's cell that runs along c's direction d
      int best = -1;
      double bestCosine = 0.5;
      for (int e = 0; e < 3; ++e) {
        const Vec3 ax = mesh_.faceCentre(dx.faces[e][1]) - mesh_.faceCentre(dx.faces[e][0]);
        const double cosine = ax.dot(axis) / (ax.norm() * axis.norm());
        if (std::abs(cosine) > bestCosine) {
          bestCosine = std::abs(cosine);
          best = e;
        }
      }
      if (best < 0) return;
      const Vec3 ax = mesh_.faceCentre(dx.faces[best][1]) - mesh_.faceCentre(dx.faces[best][0]);
      const bool flipped = ax.dot(axis) < 0.0;
      const std::int64_t lower = dx.faces[best][flipped ? 1 : 0], upper = dx.faces[best][flipped ? 0 : 1];
      const double layerWeight = w[o] + w[o | (1 << d)];
      for (const auto& [f, weight] : {std::pair{lower, layerWeight * (1.0 - frac)}, std::pair{upper, layerWeight * frac}}) {
        const double sign = mesh_.faceArea(static_cast<std::size_t>(f)).dot(axis) < 0.0 ? -1.0 : 1.0;
        out.face[d][q] = static_cast<std::int32_t>(f);
        out.faceWeight[d][q] = sign * weight;
        ++q;
      }
    }
  }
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
  Eigen::Matrix3d normals;
  Vec3 along;
  for (int d = 0; d < 3; ++d) {
    Vec3 n = Vec3::Zero();
    double value = 0.0;
    for (int q = 0; q < 8; ++q) {
      const auto f = static_cast<std::size_t>(s.face[d][q]);
      n += s.faceWeight[d][q] * mesh_.faceArea(f).normalized();
      value += s.faceWeight[d][q] * g[f];
    }
    normals.row(d) = n.transpose();
    along[d] = value;
  }
  return normals.inverse() * along;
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
  const auto inReach = [&](const Vec3& p) {
    for (const SurfaceWall& wall : walls)
      if (wall.parameters.enabled && nearestContact(wall, p).distance < reach) return false;
    return true;
  };
  // Clear of the walls where every vertex is (exact for planes and
  // cylinders, as in reachableFractions; a triangle wall is sampled).
  const bool triangles = std::any_of(walls.begin(), walls.end(), [](const SurfaceWall& w) {
    return w.parameters.enabled && w.shape == SurfaceShape::Triangles;
  });
  const auto clear = [&](std::size_t c) {
    if (triangles) return false;
    for (const std::int64_t* f = mesh.cellFacesBegin(c); f != mesh.cellFacesEnd(c); ++f)
      for (const std::int64_t* i = mesh.facePointsBegin(*f); i != mesh.facePointsEnd(*f); ++i)
        if (!inReach(mesh.point(static_cast<std::size_t>(*i)))) return false;
    return true;
  };
  std::vector<double> volume(mesh.numCells(), 0.0);
  std::vector<std::pair<Vec3, double>> samples;   // position and weight, of one cell
  PolyStencil s;
  const double gauss = 0.5 / std::sqrt(3.0);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    samples.clear();
    double sum = 0.0;
    if (stencils.isHexahedron(c) && clear(c)) {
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
        Vec3 at = Vec3::Zero();
        Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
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
        const double w = std::abs(jacobian.determinant());
        samples.emplace_back(at, w);
        sum += w;
      }
      for (auto& sample : samples) sample.second *= mesh.cellVolume(c) / sum;   // the mesh's own V_c
    } else {
      // a lattice over the bounding box: the points in the cell, those in reach
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const std::int64_t* f = mesh.cellFacesBegin(c); f != mesh.cellFacesEnd(c); ++f)
        for (const std::int64_t* i = mesh.facePointsBegin(*f); i != mesh.facePointsEnd(*f); ++i) {
          lo = lo.cwiseMin(mesh.point(static_cast<std::size_t>(*i)));
          hi = hi.cwiseMax(mesh.point(static_cast<std::size_t>(*i)));
        }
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
      stencils.stencil(c, p.data(), s);
      for (int q = 0; q < s.size; ++q) volume[static_cast<std::size_t>(s.cell[q])] += w * s.weight[q];
    }
  }
  return volume;
}

std::size_t PolyStencilMesh::bytes() const {
  return directions_.capacity() * sizeof(Directions) +
         (pointCellStart_.capacity() + pointCells_.capacity()) * sizeof(std::int64_t) +
         reconstructInverse_.capacity() * sizeof(double);
}

}  // namespace cpm
