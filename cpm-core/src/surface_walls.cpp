// cpm-core: hard-sphere walls of any shape (docs/model.md section 9).
#include "cpm/surface_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

SurfaceContact trianglesContact(const SurfaceWall& wall, const Vec3& r) {
  SurfaceContact best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < wall.numTriangles(); ++t) {
    const double* x = wall.triangles.data() + 9 * t;
    const Vec3 a(x[0], x[1], x[2]), b(x[3], x[4], x[5]), c(x[6], x[7], x[8]);
    const Vec3 q = nearestPointOnTriangle(r, a, b, c);
    const double d = (r - q).norm();
    if (!(d < best.distance)) continue;
    best.distance = d;
    const Vec3 faceNormal = (b - a).cross(c - a).normalized();
    // From the surface to the centre; a centre on the surface takes the
    // side its face normal points to (the caller then pushes it out along it).
    best.normal = d > 1e-14 * (b - a).norm() ? Vec3((r - q) / d) : faceNormal;
  }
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

std::vector<double> reachableFractions(const PolyMesh& mesh, const std::vector<SurfaceWall>& walls, double reach,
                                       int samplesPerAxis) {
  if (samplesPerAxis < 1) throw std::invalid_argument("cpm: reachableFractions needs at least 1 sample per axis");
  const auto reachable = [&](const Vec3& p) {
    for (const SurfaceWall& wall : walls)
      if (wall.parameters.enabled && nearestContact(wall, p).distance < reach) return false;
    return true;
  };
  const bool vertexTestExact = std::none_of(walls.begin(), walls.end(), [](const SurfaceWall& w) {
    return w.parameters.enabled && w.shape == SurfaceShape::Triangles;
  });
  std::vector<double> fraction(mesh.numCells(), 1.0);
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    bool allVerticesReachable = true;
    for (const std::int64_t* f = mesh.cellFacesBegin(c); f != mesh.cellFacesEnd(c); ++f)
      for (const std::int64_t* i = mesh.facePointsBegin(*f); i != mesh.facePointsEnd(*f); ++i) {
        const Vec3 x = mesh.point(static_cast<std::size_t>(*i));
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        if (allVerticesReachable && !reachable(x)) allVerticesReachable = false;
      }
    if (allVerticesReachable && vertexTestExact) continue;   // f = 1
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

}  // namespace cpm
