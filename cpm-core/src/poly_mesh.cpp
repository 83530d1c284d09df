// cpm-core: the polyhedral mesh (poly_mesh.hpp; docs/cpm-core.md, "Meshes").
#include "cpm/poly_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "cpm/grid.hpp"

namespace cpm {

std::size_t UniformLocator::numCells() const { return grid_.numCells(); }

long UniformLocator::cellOf(const double* p) const {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] >= grid_.lo(a) && p[a] <= grid_.hi(a))) return -1;   // also a NaN
  return static_cast<long>(grid_.cellOf(p));
}

namespace {

constexpr double kRelativeTolerance = 1e-9;   // of a cell's size: the face-plane test's slack

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument("PolyMesh: " + what); }

Vec3 pointAt(const std::vector<double>& points, std::int64_t i) { return Eigen::Map<const Vec3>(points.data() + 3 * i); }

}  // namespace

PolyMesh::PolyMesh(PolyMeshData data) : data_(std::move(data)) {
  const std::size_t nFaces = data_.owner.size(), nInternal = data_.neighbour.size();
  const auto nPoints = static_cast<std::int64_t>(data_.points.size() / 3);
  if (data_.points.size() % 3 != 0) invalid("the point list is not 3 numbers per point");
  if (data_.faceStart.size() != nFaces + 1) invalid("faceStart has " + std::to_string(data_.faceStart.size()) +
                                                    " entries for " + std::to_string(nFaces) + " faces (needs one more)");
  if (nInternal > nFaces) invalid("more neighbours than faces");
  if (data_.faceStart.front() != 0 || data_.faceStart.back() != static_cast<std::int64_t>(data_.facePoints.size()))
    invalid("faceStart does not span facePoints");
  std::int64_t nCells = 0;
  for (std::size_t f = 0; f < nFaces; ++f) {
    if (data_.faceStart[f + 1] - data_.faceStart[f] < 3) invalid("face " + std::to_string(f) + " has fewer than 3 points");
    for (auto k = data_.faceStart[f]; k < data_.faceStart[f + 1]; ++k)
      if (data_.facePoints[k] < 0 || data_.facePoints[k] >= nPoints)
        invalid("face " + std::to_string(f) + " names point " + std::to_string(data_.facePoints[k]) + " of " +
                std::to_string(nPoints));
    if (data_.owner[f] < 0) invalid("face " + std::to_string(f) + " has owner " + std::to_string(data_.owner[f]));
    nCells = std::max(nCells, data_.owner[f] + 1);
  }
  for (std::size_t f = 0; f < nInternal; ++f) {
    if (data_.neighbour[f] < 0 || data_.neighbour[f] == data_.owner[f])
      invalid("internal face " + std::to_string(f) + " has neighbour " + std::to_string(data_.neighbour[f]));
    nCells = std::max(nCells, data_.neighbour[f] + 1);
  }
  if (nCells == 0) invalid("no cells");

  // Faces: OpenFOAM's centre and area vector (triangles about the point average).
  faceCentre_.assign(3 * nFaces, 0.0);
  faceArea_.assign(3 * nFaces, 0.0);
  for (std::size_t f = 0; f < nFaces; ++f) {
    const auto b = data_.faceStart[f], e = data_.faceStart[f + 1];
    const auto n = static_cast<double>(e - b);
    Vec3 average = Vec3::Zero();
    for (auto k = b; k < e; ++k) average += pointAt(data_.points, data_.facePoints[k]);
    average /= n;
    Vec3 sumN = Vec3::Zero(), sumAc = Vec3::Zero();
    double sumA = 0.0;
    for (auto k = b; k < e; ++k) {
      const Vec3 p0 = pointAt(data_.points, data_.facePoints[k]);
      const Vec3 p1 = pointAt(data_.points, data_.facePoints[k + 1 < e ? k + 1 : b]);
      const Vec3 normal = (p1 - p0).cross(average - p0);
      const double a = normal.norm();
      sumN += normal;
      sumA += a;
      sumAc += a * (p0 + p1 + average);
    }
    const Vec3 centre = sumA > 0.0 ? Vec3(sumAc / (3.0 * sumA)) : average;
    Eigen::Map<Vec3>(faceCentre_.data() + 3 * f) = centre;
    Eigen::Map<Vec3>(faceArea_.data() + 3 * f) = 0.5 * sumN;
  }

  faceNormal_.assign(3 * nFaces, 0.0);
  facePlane_.assign(nFaces, 0.0);
  for (std::size_t f = 0; f < nFaces; ++f) {
    const double area = faceArea(f).norm();
    if (!(area > 0.0)) invalid("face " + std::to_string(f) + " has no area");
    const Vec3 n = faceArea(f) / area;
    Eigen::Map<Vec3>(faceNormal_.data() + 3 * f) = n;
    facePlane_[f] = n.dot(faceCentre(f));
  }

  // Cell -> faces (compressed rows, in face order).
  cellFaceStart_.assign(nCells + 1, 0);
  for (std::size_t f = 0; f < nFaces; ++f) {
    ++cellFaceStart_[data_.owner[f] + 1];
    if (f < nInternal) ++cellFaceStart_[data_.neighbour[f] + 1];
  }
  for (std::int64_t c = 0; c < nCells; ++c) cellFaceStart_[c + 1] += cellFaceStart_[c];
  cellFaces_.resize(cellFaceStart_.back());
  std::vector<std::int64_t> fill(cellFaceStart_.begin(), cellFaceStart_.end() - 1);
  for (std::size_t f = 0; f < nFaces; ++f) {
    cellFaces_[fill[data_.owner[f]]++] = static_cast<std::int64_t>(f);
    if (f < nInternal) cellFaces_[fill[data_.neighbour[f]]++] = static_cast<std::int64_t>(f);
  }
  // Each cell's face planes facing out of it, in its face order: the
  // face-plane test then reads one contiguous row per cell. Negating n and
  // n . C_f is exact, so the distances are the owner-signed ones to the bit.
  cellPlanes_.resize(4 * cellFaces_.size());
  for (std::int64_t c = 0; c < nCells; ++c)
    for (auto k = cellFaceStart_[c]; k < cellFaceStart_[c + 1]; ++k) {
      const auto f = static_cast<std::size_t>(cellFaces_[k]);
      const double sign = data_.owner[f] == c ? 1.0 : -1.0;
      for (int a = 0; a < 3; ++a) cellPlanes_[4 * k + a] = sign * faceNormal_[3 * f + a];
      cellPlanes_[4 * k + 3] = sign * facePlane_[f];
    }

  // Cells: OpenFOAM's centroid and volume (pyramids about the mean face centre).
  cellCentre_.assign(3 * nCells, 0.0);
  cellVolume_.assign(nCells, 0.0);
  cellSize_.assign(nCells, 0.0);
  std::vector<double> box(6 * nCells);
  for (std::int64_t c = 0; c < nCells; ++c) {
    const auto fb = cellFaceStart_[c], fe = cellFaceStart_[c + 1];
    if (fe - fb < 4) invalid("cell " + std::to_string(c) + " has " + std::to_string(fe - fb) + " faces");
    Vec3 estimate = Vec3::Zero();
    for (auto k = fb; k < fe; ++k) estimate += faceCentre(cellFaces_[k]);
    estimate /= static_cast<double>(fe - fb);
    Vec3 centre = Vec3::Zero();
    double volume3 = 0.0;
    Vec3 cLo = Vec3::Constant(std::numeric_limits<double>::max()), cHi = -cLo;
    for (auto k = fb; k < fe; ++k) {
      const auto f = static_cast<std::size_t>(cellFaces_[k]);
      const double sign = data_.owner[f] == c ? 1.0 : -1.0;
      const double pyramid3 = std::max(sign * faceArea(f).dot(faceCentre(f) - estimate), 0.0);
      centre += pyramid3 * (0.75 * faceCentre(f) + 0.25 * estimate);
      volume3 += pyramid3;
      for (auto q = data_.faceStart[f]; q < data_.faceStart[f + 1]; ++q) {
        const Vec3 x = pointAt(data_.points, data_.facePoints[q]);
        cLo = cLo.cwiseMin(x);
        cHi = cHi.cwiseMax(x);
      }
    }
    if (!(volume3 > 0.0)) invalid("cell " + std::to_string(c) + " has no volume");
    Eigen::Map<Vec3>(cellCentre_.data() + 3 * c) = centre / volume3;
    cellVolume_[c] = volume3 / 3.0;
    cellSize_[c] = (cHi - cLo).maxCoeff();
    for (int a = 0; a < 3; ++a) {
      box[6 * c + a] = cLo[a];
      box[6 * c + 3 + a] = cHi[a];
    }
  }

  // The bounding box and the bucket lattice: about one cell per bucket.
  lo_ = Vec3::Constant(std::numeric_limits<double>::max());
  hi_ = -lo_;
  for (std::int64_t c = 0; c < nCells; ++c)
    for (int a = 0; a < 3; ++a) {
      lo_[a] = std::min(lo_[a], box[6 * c + a]);
      hi_[a] = std::max(hi_[a], box[6 * c + 3 + a]);
    }
  const Vec3 span = (hi_ - lo_).cwiseMax(1e-300);
  const double side = std::cbrt(span.prod() / static_cast<double>(nCells));
  for (int a = 0; a < 3; ++a) {
    buckets_[a] = std::clamp(static_cast<int>(std::lround(span[a] / side)), 1, 1 << 10);
    bucketSize_[a] = span[a] / buckets_[a];
  }
  const std::size_t nBuckets = static_cast<std::size_t>(buckets_[0]) * buckets_[1] * buckets_[2];
  auto bucketRange = [&](std::int64_t c, std::array<int, 3>& b0, std::array<int, 3>& b1) {
    for (int a = 0; a < 3; ++a) {
      const double slack = kRelativeTolerance * cellSize_[c];
      b0[a] = std::clamp(static_cast<int>(std::floor((box[6 * c + a] - slack - lo_[a]) / bucketSize_[a])), 0, buckets_[a] - 1);
      b1[a] = std::clamp(static_cast<int>(std::floor((box[6 * c + 3 + a] + slack - lo_[a]) / bucketSize_[a])), 0,
                         buckets_[a] - 1);
    }
  };
  bucketStart_.assign(nBuckets + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::int64_t> cursor;
    if (pass == 1) {
      for (std::size_t b = 0; b < nBuckets; ++b) bucketStart_[b + 1] += bucketStart_[b];
      bucketCells_.resize(bucketStart_.back());
      cursor.assign(bucketStart_.begin(), bucketStart_.end() - 1);
    }
    for (std::int64_t c = 0; c < nCells; ++c) {
      std::array<int, 3> b0, b1;
      bucketRange(c, b0, b1);
      for (int k = b0[2]; k <= b1[2]; ++k)
        for (int j = b0[1]; j <= b1[1]; ++j)
          for (int i = b0[0]; i <= b1[0]; ++i) {
            const std::size_t b = i + static_cast<std::size_t>(buckets_[0]) * (j + static_cast<std::size_t>(buckets_[1]) * k);
            if (pass == 0)
              ++bucketStart_[b + 1];
            else
              bucketCells_[cursor[b]++] = c;
          }
    }
  }
}

// The largest signed distance of p outside c's face planes (<= 0: inside
// every one), and the face it is for.
double PolyMesh::outsideDistance(std::size_t c, const double* p, std::int64_t* worstFace) const {
  double worst = -std::numeric_limits<double>::max();
  const auto begin = cellFaceStart_[c], end = cellFaceStart_[c + 1];
  for (auto k = begin; k < end; ++k) {
    const double* plane = cellPlanes_.data() + 4 * k;   // n and n . C_f, out of c
    const double d = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] - plane[3];
    if (d > worst) {
      worst = d;
      if (worstFace) *worstFace = cellFaces_[k];
    }
  }
  return worst;
}

void PolyMesh::cellBounds(std::size_t c, Vec3& lo, Vec3& hi) const {
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const std::int64_t* f = cellFacesBegin(c); f != cellFacesEnd(c); ++f)
    for (const std::int64_t* i = facePointsBegin(static_cast<std::size_t>(*f)); i != facePointsEnd(static_cast<std::size_t>(*f)); ++i) {
      lo = lo.cwiseMin(point(static_cast<std::size_t>(*i)));
      hi = hi.cwiseMax(point(static_cast<std::size_t>(*i)));
    }
}

bool PolyMesh::contains(std::size_t c, const double* p) const {
  if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) return false;
  return outsideDistance(c, p, nullptr) <= kRelativeTolerance * cellSize_[c];
}

long PolyMesh::searchBuckets(const double* p) const {
  std::array<int, 3> b;
  for (int a = 0; a < 3; ++a) {
    const double slack = kRelativeTolerance * (hi_[a] - lo_[a]);
    if (!(p[a] >= lo_[a] - slack && p[a] <= hi_[a] + slack)) return -1;   // also a NaN
    b[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo_[a]) / bucketSize_[a])), 0, buckets_[a] - 1);
  }
  const std::size_t bucket = b[0] + static_cast<std::size_t>(buckets_[0]) * (b[1] + static_cast<std::size_t>(buckets_[1]) * b[2]);
  for (auto k = bucketStart_[bucket]; k < bucketStart_[bucket + 1]; ++k)
    if (contains(static_cast<std::size_t>(bucketCells_[k]), p)) return static_cast<long>(bucketCells_[k]);
  return -1;
}

long PolyMesh::walk(const double* p, std::size_t start, std::int64_t* exitFace, int maxSteps) const {
  *exitFace = -1;
  if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) return -1;
  // across the face p is most outside of, as OpenFOAM's findCell walks from a seed
  auto c = static_cast<std::int64_t>(start);
  for (int step = 0; step < maxSteps; ++step) {
    std::int64_t face = -1;
    if (outsideDistance(static_cast<std::size_t>(c), p, &face) <= kRelativeTolerance * cellSize_[c])
      return static_cast<long>(c);
    if (face < 0) return -1;
    if (static_cast<std::size_t>(face) >= numInternalFaces()) {
      *exitFace = face;
      return -1;
    }
    c = data_.owner[face] == c ? data_.neighbour[face] : data_.owner[face];
  }
  return -1;
}

long PolyMesh::cellOf(const double* p, long hint) const {   // a NaN: -1 from both walk and search
  if (hint >= 0 && static_cast<std::size_t>(hint) < numCells()) {
    std::int64_t exitFace;   // a few steps for a particle that moved less than a cell
    const long c = walk(p, static_cast<std::size_t>(hint), &exitFace);
    if (c >= 0) return c;
  }
  return searchBuckets(p);
}

std::size_t PolyMesh::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return b(data_.points) + b(data_.faceStart) + b(data_.facePoints) + b(data_.owner) + b(data_.neighbour) +
         b(faceCentre_) + b(faceArea_) + b(faceNormal_) + b(facePlane_) + b(cellCentre_) + b(cellVolume_) + b(cellSize_) + b(cellFaceStart_) + b(cellPlanes_) +
         b(cellFaces_) + b(bucketStart_) + b(bucketCells_);
}

PolyMeshData structuredHexMesh(int nx, int ny, int nz, const std::function<Vec3(double, double, double)>& at) {
  PolyMeshData m;
  auto point = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Vec3 x = at(i, j, k);
        m.points.insert(m.points.end(), {x[0], x[1], x[2]});
      }
  auto cell = [&](int i, int j, int k) { return static_cast<std::int64_t>(i + nx * (j + ny * k)); };
  struct Face { std::array<std::int64_t, 4> p; std::int64_t owner, neighbour; };
  std::vector<Face> internal, boundary;
  // the face on lattice plane `at` of axis a through lattice corner (i, j, k),
  // ordered so that its normal is +a
  auto quad = [&](int a, int i, int j, int k) {
    std::array<int, 3> c0{{i, j, k}};
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    std::array<int, 3> c1 = c0, c2 = c0, c3 = c0;
    c1[u] += 1; c2[u] += 1; c2[v] += 1; c3[v] += 1;
    return std::array<std::int64_t, 4>{{point(c0[0], c0[1], c0[2]), point(c1[0], c1[1], c1[2]),
                                         point(c2[0], c2[1], c2[2]), point(c3[0], c3[1], c3[2])}};
  };
  const std::array<int, 3> n{{nx, ny, nz}};
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int s = 0; s <= n[a]; ++s)
      for (int q = 0; q < n[v]; ++q)
        for (int r = 0; r < n[u]; ++r) {
          std::array<int, 3> c{};
          c[a] = s; c[u] = r; c[v] = q;
          auto pts = quad(a, c[0], c[1], c[2]);
          std::array<int, 3> below = c, above = c;
          below[a] -= 1;
          if (s == 0) {
            std::swap(pts[1], pts[3]);   // out of cell `above`: normal -a
            boundary.push_back({pts, cell(above[0], above[1], above[2]), -1});
          } else if (s == n[a]) {
            boundary.push_back({pts, cell(below[0], below[1], below[2]), -1});
          } else {
            internal.push_back({pts, cell(below[0], below[1], below[2]), cell(above[0], above[1], above[2])});
          }
        }
  }
  m.faceStart.push_back(0);
  for (const auto* list : {&internal, &boundary})
    for (const Face& f : *list) {
      m.facePoints.insert(m.facePoints.end(), f.p.begin(), f.p.end());
      m.faceStart.push_back(static_cast<std::int64_t>(m.facePoints.size()));
      m.owner.push_back(f.owner);
      if (f.neighbour >= 0) m.neighbour.push_back(f.neighbour);
    }
  return m;
}

PolyMeshData gridAsPolyMesh(const Grid& grid) {
  return structuredHexMesh(grid.cells(0), grid.cells(1), grid.cells(2), [&](double i, double j, double k) {
    // the Grid's own face coordinates, lo + i h
    return Vec3(grid.lo(0) + i * grid.spacing(0), grid.lo(1) + j * grid.spacing(1), grid.lo(2) + k * grid.spacing(2));
  });
}

}  // namespace cpm
