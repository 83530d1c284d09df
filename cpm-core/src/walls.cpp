// cpm-core: hard-sphere walls (docs/model.md section 9).
#include "cpm/walls.hpp"

#include <algorithm>
#include <cmath>

#include "names.hpp"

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

const std::vector<std::string>& wallFrictionNames() {
  static const std::vector<std::string> names = {"impulse", "approach", "continuum"};
  return names;
}

WallFriction wallFrictionFromName(const std::string& name) {
  return static_cast<WallFriction>(detail::nameIndex("wall friction", name, wallFrictionNames()));
}

WallSet impactWalls(const WallSet& walls, WallFriction friction, bool afterCollisionUpdate) {
  WallSet out = walls;
  const bool frictionless = friction == WallFriction::Continuum ||   // the traction of wallFrictionForces instead
                            (friction == WallFriction::Approach && afterCollisionUpdate);   // once per step
  if (frictionless)
    for (auto& w : out) w.friction = 0.0;   // section 9
  return out;
}

void reachableFraction(const Grid& grid, const WallSet& walls, double reach, const double* epsS, double* out) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  // 1 / f per axis and layer: the first and the last layer of each axis
  // (the same layer when n = 1, where both walls take their share)
  double inverse[3][2];
  for (int a = 0; a < 3; ++a) {
    const double share = reach / grid.spacing(a);
    const double lo = walls[2 * a].enabled ? share : 0.0, hi = walls[2 * a + 1].enabled ? share : 0.0;
    inverse[a][0] = 1.0 / (1.0 - lo - (n[a] == 1 ? hi : 0.0));
    inverse[a][1] = 1.0 / (1.0 - hi - (n[a] == 1 ? lo : 0.0));
  }
  const auto factor = [&](int a, int i) {
    return i == 0 ? inverse[a][0] : i == n[a] - 1 ? inverse[a][1] : 1.0;
  };
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) out[c] = epsS[c] * (factor(0, i) * factor(1, j) * factor(2, k));
}

std::size_t wallFrictionForces(const Grid& grid, const WallSet& walls, const double* pressure,
                               const double* bulkDensity, const double* solidsVelocity, double dt, double* force) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  const auto rubs = [&](int face) { return walls[face].enabled && walls[face].friction > 0.0; };
  const double cellVolume = grid.cellVolume();
  std::size_t bounded = 0;
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        if (!(pressure[c] > 0.0)) continue;   // no contact stress: nothing presses on the wall
        const int ijk[3] = {i, j, k};
        int faces[6], count = 0;
        for (int a = 0; a < 3; ++a) {
          if (ijk[a] == 0 && rubs(2 * a)) faces[count++] = 2 * a;
          if (ijk[a] == n[a] - 1 && rubs(2 * a + 1)) faces[count++] = 2 * a + 1;
        }
        if (count == 0) continue;
        const double mass = bulkDensity[c] * cellVolume;
        bool hit = false;
        for (int q = 0; q < count; ++q) {
          const int axis = faces[q] / 2;
          Vec3 slip(solidsVelocity + 3 * c);
          slip[axis] = 0.0;   // the wall layer's tangential velocity
          const double speed = slip.norm();
          if (!(speed > 0.0)) continue;
          const double coulomb = walls[faces[q]].friction * pressure[c] * grid.faceArea(axis);   // mu_w p_s A
          const double bound = mass * speed / (count * dt);   // never reverses the slip within a step
          hit = hit || coulomb > bound;
          Eigen::Map<Vec3>(force + 3 * c) -= std::min(coulomb, bound) / speed * slip;
        }
        bounded += hit;
      }
  return bounded;
}

std::size_t applyWalls(const Grid& grid, const WallSet& walls, const ParticleArrays& p) {
  std::size_t collisions = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    collisions += applyWallsToParticle(grid, walls, p.position.at(i), p.velocity.at(i), p.radius[i]);
  return collisions;
}

const std::vector<std::string>& wallGradientNames() {
  static const std::vector<std::string> names = {"zero", "moment"};
  return names;
}

WallGradient wallGradientFromName(const std::string& name) {
  return static_cast<WallGradient>(detail::nameIndex("wall gradient", name, wallGradientNames()));
}

void wallLayerGradients(const Grid& grid, const WallSet& walls, double reach, const StressModel& model,
                        const double* epsS, const double* centreOfMass, const double* count, const double* theta,
                        int minCount, double* const epsGradient[3], double* const pressureGradient[3]) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  for (int a = 0; a < 3; ++a) {
    if (n[a] < 2) continue;
    const double h = grid.spacing(a), span = h - reach;
    if (!(span > 0.0)) continue;
    for (int side = 0; side < 2; ++side) {
      if (!walls[2 * a + side].enabled) continue;
      const int layer = side == 0 ? 0 : n[a] - 1;
      // the middle of the span that centres can reach: reach + span/2 from the wall
      const double toMiddle = 0.5 * (h + reach) * (side == 0 ? 1.0 : -1.0);
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      for (int jb = 0; jb < n[b]; ++jb)
        for (int jd = 0; jd < n[d]; ++jd) {
          int ijk[3];
          ijk[a] = layer;
          ijk[b] = jb;
          ijk[d] = jd;
          const std::size_t c = grid.index(ijk[0], ijk[1], ijk[2]);
          int fijk[3] = {ijk[0], ijk[1], ijk[2]};
          fijk[a] += side;   // the high wall is the high face of the last layer
          const std::size_t f = grid.faceIndex(a, fijk[0], fijk[1], fijk[2]);
          epsGradient[a][f] = 0.0;
          pressureGradient[a][f] = 0.0;
          if (count[c] < minCount || !(epsS[c] > 0.0)) continue;
          const double wall = grid.cellCentreCoordinate(a, layer) + (side == 0 ? -0.5 : 0.5) * h;
          const double offset = std::clamp(centreOfMass[3 * c + a] - (wall + toMiddle), -span / 6.0, span / 6.0);
          const double gradient = 12.0 * epsS[c] * offset / (span * span);
          const double lo = std::max(epsS[c] - 0.5 * span * gradient, 0.0);
          const double hi = std::max(epsS[c] + 0.5 * span * gradient, 0.0);
          epsGradient[a][f] = gradient;
          pressureGradient[a][f] = (model.pressure(hi, theta[c]) - model.pressure(lo, theta[c])) / span;
        }
    }
  }
}

}  // namespace cpm
