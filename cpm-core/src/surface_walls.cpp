// cpm-core: hard-sphere walls of any shape (docs/model.md section 9).
#include "cpm/surface_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "names.hpp"

namespace cpm {

const std::vector<std::string>& primitiveWallNames() {
  static const std::vector<std::string> names = {"xplane", "yplane", "zplane", "xcylinder", "ycylinder", "zcylinder"};
  return names;
}

SurfaceWall primitiveWall(const std::string& type, const std::vector<double>& values, bool particlesAbove,
                          const WallParameters& parameters) {
  const int index = detail::nameIndex("wall primitive", type, primitiveWallNames());
  const int axis = index % 3;
  SurfaceWall wall;
  wall.parameters = parameters;
  wall.axis = axis;
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("cpm: wall primitive '" + type + "': a value is not finite");
  if (index < 3) {   // a plane
    if (values.size() != 1)
      throw std::invalid_argument("cpm: wall primitive '" + type + "' takes 1 value (its position), got " +
                                  std::to_string(values.size()));
    wall.shape = SurfaceShape::Plane;
    wall.point = Vec3::Zero();
    wall.point[axis] = values[0];
    wall.normal = Vec3::Zero();
    wall.normal[axis] = particlesAbove ? 1.0 : -1.0;
    return wall;
  }
  if (values.size() != 3)
    throw std::invalid_argument("cpm: wall primitive '" + type +
                                "' takes 3 values (radius and the centre's two coordinates), got " +
                                std::to_string(values.size()));
  if (!(values[0] > 0.0))
    throw std::invalid_argument("cpm: wall primitive '" + type + "': radius " + std::to_string(values[0]) +
                                " must be > 0");
  wall.shape = SurfaceShape::Cylinder;
  wall.radius = values[0];
  wall.centre[0] = values[1];
  wall.centre[1] = values[2];
  wall.particlesInside = true;
  return wall;
}

Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Barycentric regions (Ericson, Real-Time Collision Detection, 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

namespace {

SurfaceContact cylinderContact(const SurfaceWall& wall, const Vec3& r) {
  const int u = wall.axis == 0 ? 1 : 0, w = wall.axis == 2 ? 1 : 2;   // the two radial coordinates, in axis order
  Vec3 radial = Vec3::Zero();
  radial[u] = r[u] - wall.centre[0];
  radial[w] = r[w] - wall.centre[1];
  const double rho = radial.norm();
  SurfaceContact contact;
  if (rho > 0.0) {
    radial /= rho;
  } else {   // on the axis: every direction is as near; any one will do
    radial = Vec3::Zero();
    radial[u] = 1.0;
  }
  if (wall.particlesInside) {
    contact.distance = wall.radius - rho;
    contact.normal = -radial;
  } else {
    contact.distance = rho - wall.radius;
    contact.normal = radial;
  }
  return contact;
}

}  // namespace

struct TriangleIndex {
  Vec3 lo = Vec3::Zero(), size = Vec3::Ones();
  std::array<int, 3> n{{1, 1, 1}};
  std::vector<std::uint32_t> start, triangles;   // compressed rows: the triangles of each bucket
  // the bucket of r, or -1 outside the lattice (further than reach from every triangle)
  long bucket(const Vec3& r) const {
    long b = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      const double s = (r[a] - lo[a]) / size[a];
      if (!(s >= 0.0) || s >= n[a]) return -1;   // also a NaN
      b += stride * static_cast<long>(s);
      stride *= n[a];
    }
    return b;
  }
};

void indexTriangles(SurfaceWall& wall, double reach) {
  if (wall.shape != SurfaceShape::Triangles || wall.triangles.empty()) return;
  if (!(reach >= 0.0)) throw std::invalid_argument("cpm: indexTriangles needs a reach >= 0");
  auto index = std::make_shared<TriangleIndex>();
  const std::size_t count = wall.numTriangles();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  double edges = 0.0;
  for (std::size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 x = Eigen::Map<const Vec3>(wall.triangles.data() + 9 * t + 3 * k);
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
      edges += (x - Eigen::Map<const Vec3>(wall.triangles.data() + 9 * t + 3 * ((k + 1) % 3))).norm();
    }
  const double margin = reach * (1.0 + 1e-9) + 1e-12 * (hi - lo).norm();
  lo.array() -= margin;
  hi.array() += margin;
  // buckets about the size of a triangle (and of the reach), at most 2^21 of them
  double side = std::max(edges / (3.0 * count), reach);
  const Vec3 span = hi - lo;
  while ((span / side).array().ceil().prod() > double(1 << 21)) side *= 1.26;
  for (int a = 0; a < 3; ++a) {
    index->n[a] = std::max(1, static_cast<int>(std::ceil(span[a] / side)));
    index->size[a] = span[a] / index->n[a];
  }
  index->lo = lo;
  const std::size_t buckets = static_cast<std::size_t>(index->n[0]) * index->n[1] * index->n[2];
  std::vector<std::vector<std::uint32_t>> lists(buckets);
  for (std::size_t t = 0; t < count; ++t) {
    Vec3 tlo = Vec3::Constant(std::numeric_limits<double>::max()), thi = -tlo;
    for (int k = 0; k < 3; ++k) {
      const Vec3 x = Eigen::Map<const Vec3>(wall.triangles.data() + 9 * t + 3 * k);
      tlo = tlo.cwiseMin(x);
      thi = thi.cwiseMax(x);
    }
    std::array<int, 3> b0, b1;   // the buckets its box, grown by the reach, overlaps
    for (int a = 0; a < 3; ++a) {
      b0[a] = std::clamp(static_cast<int>(std::floor((tlo[a] - margin - lo[a]) / index->size[a])), 0, index->n[a] - 1);
      b1[a] = std::clamp(static_cast<int>(std::floor((thi[a] + margin - lo[a]) / index->size[a])), 0, index->n[a] - 1);
    }
    for (int k = b0[2]; k <= b1[2]; ++k)
      for (int j = b0[1]; j <= b1[1]; ++j)
        for (int i = b0[0]; i <= b1[0]; ++i)
          lists[i + static_cast<std::size_t>(index->n[0]) * (j + static_cast<std::size_t>(index->n[1]) * k)].push_back(
              static_cast<std::uint32_t>(t));
  }
  index->start.assign(buckets + 1, 0);
  for (std::size_t b = 0; b < buckets; ++b) index->start[b + 1] = index->start[b] + static_cast<std::uint32_t>(lists[b].size());
  index->triangles.reserve(index->start.back());
  for (const auto& l : lists) index->triangles.insert(index->triangles.end(), l.begin(), l.end());
  wall.index = index;
}

namespace {

SurfaceContact triangleContact(const SurfaceWall& wall, const Vec3& r, std::size_t t, SurfaceContact best) {
  const double* x = wall.triangles.data() + 9 * t;
  const Vec3 a(x[0], x[1], x[2]), b(x[3], x[4], x[5]), c(x[6], x[7], x[8]);
  const Vec3 q = nearestPointOnTriangle(r, a, b, c);
  const double d = (r - q).norm();
  if (!(d < best.distance)) return best;
  best.distance = d;
  const Vec3 faceNormal = (b - a).cross(c - a).normalized();
  // From the surface to the centre; a centre on the surface takes the
  // side its face normal points to (the caller then pushes it out along it).
  best.normal = d > 1e-14 * (b - a).norm() ? Vec3((r - q) / d) : faceNormal;
  return best;
}

SurfaceContact trianglesContact(const SurfaceWall& wall, const Vec3& r) {
  SurfaceContact best;
  best.distance = std::numeric_limits<double>::infinity();
  if (wall.index) {   // the triangles of r's bucket: all those within the reach
    const long b = wall.index->bucket(r);
    if (b < 0) return best;
    for (auto k = wall.index->start[b]; k < wall.index->start[b + 1]; ++k)
      best = triangleContact(wall, r, wall.index->triangles[k], best);
    return best;
  }
  for (std::size_t t = 0; t < wall.numTriangles(); ++t) best = triangleContact(wall, r, t, best);
  return best;
}

}  // namespace

SurfaceContact nearestContact(const SurfaceWall& wall, const Vec3& r) {
  switch (wall.shape) {
    case SurfaceShape::Plane:
      return {wall.normal.dot(r - wall.point), wall.normal};
    case SurfaceShape::Cylinder:
      return cylinderContact(wall, r);
    case SurfaceShape::Triangles:
      return trianglesContact(wall, r);
  }
  return {};
}

int applySurfaceWallsToParticle(const std::vector<SurfaceWall>& walls, double* r, double* velocity, double radius) {
  int impacts = 0;
  Eigen::Map<Vec3> x(r), v(velocity);
  for (const SurfaceWall& wall : walls) {
    if (!wall.parameters.enabled) continue;
    const SurfaceContact contact = nearestContact(wall, x);
    const double gap = contact.distance - radius;   // < 0: overlapping the wall
    if (!(gap < 0.0)) continue;
    if (v.dot(contact.normal) < 0.0) {
      v = wallCollisionVelocity(v, contact.normal, wall.parameters);   // eqs. 31-32 with the local normal
      ++impacts;
    }
    x -= gap * contact.normal;   // back to contact [choice, as the box walls]
  }
  return impacts;
}

std::size_t applySurfaceWalls(const std::vector<SurfaceWall>& walls, const ParticleArrays& p) {
  std::size_t impacts = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    impacts += applySurfaceWallsToParticle(walls, p.position.at(i), p.velocity.at(i), p.radius[i]);
  return impacts;
}

bool clearOfWalls(const std::vector<SurfaceWall>& walls, const Vec3& p, double reach) {
  for (const SurfaceWall& wall : walls)
    if (wall.parameters.enabled && nearestContact(wall, p).distance < reach) return false;
  return true;
}

bool cellClearOfWalls(const PolyMesh& mesh, const std::vector<SurfaceWall>& walls, std::size_t c, double reach) {
  for (const SurfaceWall& w : walls)
    if (w.parameters.enabled && w.shape == SurfaceShape::Triangles) return false;
  for (const std::int64_t* f = mesh.cellFacesBegin(c); f != mesh.cellFacesEnd(c); ++f)
    for (const std::int64_t* i = mesh.facePointsBegin(*f); i != mesh.facePointsEnd(*f); ++i)
      if (!clearOfWalls(walls, mesh.point(static_cast<std::size_t>(*i)), reach)) return false;
  return true;
}

std::vector<double> reachableFractions(const PolyMesh& mesh, const std::vector<SurfaceWall>& walls, double reach,
                                       int samplesPerAxis) {
  if (samplesPerAxis < 1) throw std::invalid_argument("cpm: reachableFractions needs at least 1 sample per axis");
  const auto reachable = [&](const Vec3& p) { return clearOfWalls(walls, p, reach); };
  std::vector<double> fraction(mesh.numCells(), 1.0);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    if (cellClearOfWalls(mesh, walls, c, reach)) continue;   // f = 1
    Vec3 lo, hi;
    mesh.cellBounds(c, lo, hi);
    std::size_t inside = 0, inReach = 0;
    for (int k = 0; k < samplesPerAxis; ++k)
      for (int j = 0; j < samplesPerAxis; ++j)
        for (int i = 0; i < samplesPerAxis; ++i) {
          const Vec3 s((i + 0.5) / samplesPerAxis, (j + 0.5) / samplesPerAxis, (k + 0.5) / samplesPerAxis);
          const Vec3 p = lo + s.cwiseProduct(hi - lo);
          if (!mesh.contains(c, p.data())) continue;
          ++inside;
          if (reachable(p)) ++inReach;
        }
    fraction[c] = inside > 0 ? static_cast<double>(inReach) / static_cast<double>(inside) : 1.0;
  }
  return fraction;
}

SurfaceWall stlWall(const std::string& path, const WallParameters& parameters, double scale) {
  const auto fail = [&](const std::string& what) { throw std::runtime_error("STL file " + path + " " + what); };
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot be read (missing?)");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string data = all.str();
  SurfaceWall wall;
  wall.shape = SurfaceShape::Triangles;
  wall.parameters = parameters;
  // binary: an 80-byte header, a 32-bit count, 50 bytes per triangle (normal, 3 vertices as floats, 2 spare)
  std::uint32_t count = 0;
  if (data.size() >= 84) std::memcpy(&count, data.data() + 80, 4);
  const bool binary = data.size() >= 84 && data.size() == 84 + 50 * static_cast<std::size_t>(count);
  if (binary) {
    for (std::uint32_t t = 0; t < count; ++t)
      for (int k = 0; k < 9; ++k) {
        float x;
        std::memcpy(&x, data.data() + 84 + 50 * static_cast<std::size_t>(t) + 12 + 4 * k, 4);
        wall.triangles.push_back(scale * static_cast<double>(x));
      }
  } else {   // ASCII: solid ... facet normal n n n outer loop vertex x y z (3) endloop endfacet ... endsolid
    std::istringstream words(data);
    std::string w;
    if (!(words >> w) || w != "solid") fail("is neither binary STL nor ASCII STL (no 'solid' at its start)");
    while (words >> w) {
      if (w != "vertex") continue;
      for (int k = 0; k < 3; ++k) {
        std::string number;
        if (!(words >> number)) fail("ends inside a vertex: cut short");
        char* end = nullptr;
        const double x = std::strtod(number.c_str(), &end);
        if (*end != '\0' || !std::isfinite(x)) fail("has '" + number + "' where a vertex coordinate belongs");
        wall.triangles.push_back(scale * x);
      }
    }
    if (wall.triangles.size() % 9 != 0) fail("has a facet without its 3 vertices");
  }
  if (wall.triangles.empty()) fail("holds no triangle");
  for (double x : wall.triangles)
    if (!std::isfinite(x)) fail("has a vertex that is not finite");
  return wall;
}

}  // namespace cpm
