// cpm-core: hard-sphere walls (docs/model.md section 9).
#include "cpm/walls.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

Vec3 wallCollisionVelocity(const Vec3& v, const Vec3& n, const WallParameters& wall) {
  const double vn = v.dot(n);   // < 0: moving into the wall
  const Vec3 normal = vn * n;
  const Vec3 tangential = v - normal;
  const double vt = tangential.norm();
  const Vec3 normalAfter = -wall.restitution * normal;   // eq. 31
  const double stick = 2.0 / 7.0 * (1.0 + wall.tangentialRestitution);
  const double slide = wall.friction * (1.0 + wall.restitution) * std::abs(vn);
  Vec3 tangentialAfter;
  if (slide >= stick * vt)   // eq. 32, sticking
    tangentialAfter = tangential - stick * tangential;
  else   // eq. 32, sliding (vt > 0 here)
    tangentialAfter = tangential - slide / vt * tangential;
  return normalAfter + tangentialAfter;
}

int applyWallsToParticle(const Grid& grid, const WallSet& walls, double* r, double* velocity, double radius) {
  int collisions = 0;
  for (int face = 0; face < 6; ++face) {
    const WallParameters& wall = walls[face];
    if (!wall.enabled) continue;
    const int axis = face / 2;
    const double side = face % 2 == 0 ? 1.0 : -1.0;   // inward normal along the axis
    const double plane = face % 2 == 0 ? grid.lo(axis) : grid.hi(axis);
    const double gap = side * (r[axis] - plane) - radius;   // < 0: overlapping the wall
    if (!(gap < 0.0)) continue;
    Eigen::Map<Vec3> v(velocity);
    if (side * v[axis] < 0.0) {
      Vec3 n = Vec3::Zero();
      n[axis] = side;
      v = wallCollisionVelocity(v, n, wall);   // section 9
      ++collisions;
    }
    r[axis] = plane + side * radius;   // back to contact [choice]
  }
  return collisions;
}

std::size_t applyWalls(const Grid& grid, const WallSet& walls, const ParticleArrays& p) {
  std::size_t collisions = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    collisions += applyWallsToParticle(grid, walls, p.position.at(i), p.velocity.at(i), p.radius[i]);
  return collisions;
}

}  // namespace cpm
