// cpm-core: collision velocity update (docs/model.md section 7).
#include "cpm/collision.hpp"

#include <algorithm>
#include <cmath>

#include "cpm/mapping.hpp"
#include "names.hpp"

namespace cpm {

const std::vector<std::string>& limiterNames() {
  static const std::vector<std::string> names = {"absolute", "relative", "projected", "approach"};
  return names;
}

const std::vector<std::string>& minModNames() {
  static const std::vector<std::string> names = {"tvd", "openfoam"};
  return names;
}

const std::vector<std::string>& relativeReferenceNames() {
  static const std::vector<std::string> names = {"geometric", "mass"};
  return names;
}

const std::vector<std::string>& packingCorrectionNames() {
  static const std::vector<std::string> names = {"explicit", "implicit"};
  return names;
}

PackingCorrection packingCorrectionFromName(const std::string& name) {
  return static_cast<PackingCorrection>(detail::nameIndex("packing correction", name, packingCorrectionNames()));
}

RelativeReference relativeReferenceFromName(const std::string& name) {
  return static_cast<RelativeReference>(detail::nameIndex("relative velocity reference", name, relativeReferenceNames()));
}

// The enumerators are in the order of the name lists.
MinModVariant minModFromName(const std::string& name) {
  return static_cast<MinModVariant>(detail::nameIndex("minmod", name, minModNames()));
}

LimiterVariant limiterFromName(const std::string& name) {
  return static_cast<LimiterVariant>(detail::nameIndex("limiter", name, limiterNames()));
}

void FaceVectorField::resize(const Grid& grid) {
  for (int a = 0; a < 3; ++a) component[a].assign(grid.numFaces(a), 0.0);
}

void FaceVectorField::pointers(const double* out[3]) const {
  for (int a = 0; a < 3; ++a) out[a] = component[a].data();
}

void faceGradient(const Grid& grid, const double* f, FaceVectorField& out) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  for (int a = 0; a < 3; ++a) {
    const double invH = 1.0 / grid.spacing(a);
    double* g = out.component[a].data();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const int along = a == 0 ? i : a == 1 ? j : k;
          const std::size_t c = grid.index(i, j, k);
          const std::size_t lowFace = grid.faceIndex(a, i, j, k);   // low face of c has c's own ijk
          if (along == 0) {
            g[lowFace] = 0.0;   // wall face: zero gradient (section 4 boundary values)
          } else {
            const std::size_t below = c - (a == 0 ? 1 : a == 1 ? n[0] : std::size_t(n[0]) * n[1]);
            g[lowFace] = (f[c] - f[below]) * invH;   // section 7a: [grad]_f between cell centres
          }
          if (along == n[a] - 1) g[grid.faceIndex(a, i + (a == 0), j + (a == 1), k + (a == 2))] = 0.0;
        }
  }
}

void extrapolateToBoundaryFaces(const Grid& grid, FaceVectorField& field) {
  for (int a = 0; a < 3; ++a) {
    const int na = grid.cells(a);
    if (na < 2) continue;
    std::vector<double>& f = field.component[a];
    const int d[3] = {a == 0, a == 1, a == 2};
    const int last = na - 1;
    // the low face of the first cell along a takes its high face's value, the
    // high face of the last cell its low face's (a cell's low face has the
    // cell's own ijk, grid.hpp)
    for (int k = 0; k < grid.cells(2); ++k)
      for (int j = 0; j < grid.cells(1); ++j)
        for (int i = 0; i < grid.cells(0); ++i) {
          const int along = a == 0 ? i : a == 1 ? j : k;
          if (along == 0) f[grid.faceIndex(a, i, j, k)] = f[grid.faceIndex(a, i + d[0], j + d[1], k + d[2])];
          if (along == last) f[grid.faceIndex(a, i + d[0], j + d[1], k + d[2])] = f[grid.faceIndex(a, i, j, k)];
        }
  }
}

Vec3 minMod(const Vec3& a, const Vec3& b) {
  Vec3 m;
  for (int k = 0; k < 3; ++k)   // eq. 27, MinMod componentwise
    m[k] = a[k] * b[k] <= 0.0 ? 0.0 : (std::abs(a[k]) < std::abs(b[k]) ? a[k] : b[k]);
  return m;
}

Vec3 minModOpenFoam(const Vec3& a, const Vec3& b) {
  Vec3 m;
  for (int k = 0; k < 3; ++k) m[k] = std::abs(a[k]) < std::abs(b[k]) ? a[k] : b[k];   // OpenFOAM Scalar.H minMod
  return m;
}

LimitedCorrection limitPressureCorrection(const Vec3& duI, const Vec3& velocity, const Vec3& relativeVelocity,
                                          const Vec3& gradEpsS, double restitution, LimiterVariant limiter,
                                          MinModVariant minModVariant) {
  LimitedCorrection out;
  if (!(relativeVelocity.dot(gradEpsS) > 0.0)) {   // section 7a: only when moving towards denser packing
    out.wrongDirection = true;
    return out;
  }
  const double relativeSpeed = relativeVelocity.norm();
  if (limiter == LimiterVariant::Approach) {
    const double push = duI.norm();
    if (!(push > 0.0)) return out;
    const Vec3 n = duI / push;
    const double approach = std::max(-velocity.dot(n), 0.0);
    const double s = std::min(push, (1.0 + restitution) * approach);
    out.velocityChange = s * n;
    out.limited = s < push;
    return out;
  }
  if (limiter == LimiterVariant::Projected) {
    // [choice] limit = -(1+e) (u_i . n)^+ n, n = du_rel/|du_rel|; du_I is
    // projected on -n and clipped to [0, (1+e)(u_i . n)^+]. The new velocity
    // is u_i - s n with 0 <= s <= (1+e) u_i . n, so |u_i| never grows.
    const Vec3 n = relativeVelocity / relativeSpeed;
    const double approach = std::max(velocity.dot(n), 0.0);
    const double push = std::clamp(-duI.dot(n), 0.0, (1.0 + restitution) * approach);
    out.velocityChange = -push * n;
    out.limited = out.velocityChange != duI;
    return out;
  }
  // eq. 27: limit = -(1+e)|u_i| du_rel/|du_rel| (absolute) or -(1+e) du_rel (relative)
  const Vec3 limit = limiter == LimiterVariant::Absolute
                         ? Vec3(-(1.0 + restitution) * velocity.norm() / relativeSpeed * relativeVelocity)
                         : Vec3(-(1.0 + restitution) * relativeVelocity);
  out.velocityChange = minModVariant == MinModVariant::OpenFoam ? minModOpenFoam(duI, limit) : minMod(duI, limit);
  out.limited = out.velocityChange != duI;
  return out;
}

bool capCellViscousStress(CellFields& cells, std::size_t c, double cap) {
  const double coefficient = cells.viscousCoefficient[c];
  if (!(coefficient > cap)) return false;
  const double scale = cap / coefficient;
  for (int k = 0; k < 9; ++k) cells.viscousStress[9 * c + k] *= scale;
  cells.viscousCoefficient[c] = cap;
  return true;
}

std::size_t capViscousStress(const Grid& grid, double dt, double maxDiffusionNumber, CellFields& cells,
                             const CellBox* counted) {
  if (!(maxDiffusionNumber > 0.0)) return 0;
  double inverseSquares = 0.0;
  for (int a = 0; a < 3; ++a) inverseSquares += 1.0 / (grid.spacing(a) * grid.spacing(a));
  const double factor = maxDiffusionNumber / (dt * inverseSquares);
  std::size_t capped = 0;
  for (std::size_t c = 0; c < cells.numCells(); ++c) {
    // [choice]: nu dt sum 1/h^2 <= maxDiffusionNumber
    if (!capCellViscousStress(cells, c, factor * cells.bulkDensity[c])) continue;
    if (counted) {
      const auto ijk = grid.ijk(c);
      if (!counted->contains(ijk[0], ijk[1], ijk[2])) continue;
    }
    ++capped;
  }
  return capped;
}

namespace {

// The stick limit of one face component (ViscousLimit::Stick): the momentum
// J = dt A tau_f given to the low cell (and taken from the high one) is
// MinMod-limited against m_red (U_hi - U_lo) / 6, here as the force J / dt
// against m_red (U_hi - U_lo) / (6 dt). With at most six faces
// per cell, the update of the cell means is then the average of six sets of
// disjoint pair exchanges, each of which at most equalises its pair: the
// kinetic energy of the means cannot grow (convexity), momentum is exact.
inline double stickLimited(double force, double massLo, double massHi, double uLo, double uHi, double dt,
                           bool& cut) {
  const double sum = massLo + massHi;
  const double bound = sum > 0.0 ? massLo * massHi / sum * (uHi - uLo) / (6.0 * dt) : 0.0;
  if (!(force * bound > 0.0)) {   // opposite signs: the exchange would drive the pair apart
    cut = force != 0.0;
    return 0.0;
  }
  if (std::abs(force) <= std::abs(bound)) return force;
  cut = true;
  return bound;
}

}  // namespace

std::size_t viscousCellForces(const Grid& grid, const double* tau, const double* epsS, WallFaceStress wall,
                              double* force, const StickLimit* stick, const CellBox* counted) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
  const double area[3] = {grid.faceArea(0), grid.faceArea(1), grid.faceArea(2)};
  const bool adjacentWall = wall == WallFaceStress::AdjacentCell;
  const double cellVolume = grid.cellVolume();
  std::size_t cut = 0;
  // tau_f(b, a) on the a-face between cells lo and hi = lo + stride[a]
  // (section 7b: linear between the centres), stick-limited if asked (as a
  // force, A tau_f); both cells compute the same value, so the sum over
  // cells cancels.
  const auto faceStress = [&](std::size_t lo, std::size_t hi, int a, int b, bool count) {
    const int ba = 3 * b + a;
    const double value = 0.5 * (tau[9 * lo + ba] + tau[9 * hi + ba]);
    if (!stick) return value;
    bool wasCut = false;
    const double force =
        stickLimited(area[a] * value, stick->bulkDensity[lo] * cellVolume, stick->bulkDensity[hi] * cellVolume,
                     stick->solidsVelocity[3 * lo + b], stick->solidsVelocity[3 * hi + b], stick->dt, wasCut);
    if (count) cut += wasCut;
    return wasCut ? force / area[a] : value;
  };
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        const int ijk[3] = {i, j, k};
        const bool countHere = !counted || counted->contains(i, j, k);   // a face counts with its low cell
        Vec3 f = Vec3::Zero();
        for (int a = 0; a < 3; ++a) {
          const bool lowWall = ijk[a] == 0, highWall = ijk[a] == n[a] - 1;
          for (int b = 0; b < 3; ++b) {
            // eq. 28: tau_f . S_f with S_f = +A e_a on the high face, -A e_a on the low face;
            // a wall face carries the cell's own stress (AdjacentCell) or none (Zero)
            const double wallValue = adjacentWall ? tau[9 * c + 3 * b + a] : 0.0;
            const double high = highWall ? wallValue : faceStress(c, c + stride[a], a, b, countHere);
            const double low = lowWall ? wallValue : faceStress(c - stride[a], c, a, b, false);
            f[b] += area[a] * (high - low);
          }
        }
        if (!(epsS[c] > 0.0)) f.setZero();   // no particles to carry it [choice]
        Eigen::Map<Vec3>(force + 3 * c) = f;
      }
  return cut;
}

void packCollisionCell(const CellFields& cells, std::size_t c, double invCellVolume, RelativeReference reference,
                       double* out) {
  const double eps = cells.epsS[c];
  const double perVolume = eps > 0.0 ? invCellVolume / eps : 0.0;   // eq. 29: 1 / (eps_s,c V_cell)
  const double bulk = cells.bulkDensity[c];
  const double velocityScale = reference == RelativeReference::MassWeighted ? bulk : 1.0;
  out[0] = eps;
  for (int a = 0; a < 3; ++a) {
    out[1 + a] = velocityScale * cells.solidsVelocity[3 * c + a];   // U_s, or the momentum per volume
    out[4 + a] = cells.viscousForce[3 * c + a] * perVolume;
  }
  out[7] = bulk;
}

void CollisionFieldStorage::pack(const Grid& grid, const CellFields& cells, const FaceVectorField& pressureGradient,
                                 const FaceVectorField& epsGradient, RelativeReference reference) {
  cell.resize(kCollisionCellStride * grid.numCells());
  const double invCellVolume = 1.0 / grid.cellVolume();
  for (std::size_t c = 0; c < grid.numCells(); ++c)
    packCollisionCell(cells, c, invCellVolume, reference, &cell[kCollisionCellStride * c]);
  for (int a = 0; a < 3; ++a) {
    face[a].resize(kCollisionFaceStride * grid.numFaces(a));
    for (std::size_t f = 0; f < grid.numFaces(a); ++f) {
      face[a][2 * f] = pressureGradient.component[a][f];
      face[a][2 * f + 1] = epsGradient.component[a][f];
    }
  }
}

ParticleCollision collisionFromInterpolated(const double* atParticle, const Vec3& gradP, const Vec3& gradEps,
                                           const Vec3& velocity, double mass, double volume, double dt,
                                           const CollisionOptions& options) {
  ParticleCollision out;
  if (options.pressurePart) {
    if (options.packing == PackingCorrection::Implicit) {   // section 7c: the solve's velocity, as it is
      out.pressureChange = gradP;
    } else {
      const double epsAtParticle = std::max(atParticle[0], 1e-12);
      const double density = mass / volume;
      const Vec3 duI = -dt * gradP / (density * epsAtParticle);   // eq. 26
      // du_rel, section 7a, against sum_c w_ic U_s,c or (MassWeighted) the
      // mapped momentum over the mapped mass at the particle (its own mass is
      // in the latter, so it is positive wherever there is a particle)
      Vec3 reference(atParticle[1], atParticle[2], atParticle[3]);
      if (options.relativeReference == RelativeReference::MassWeighted)
        reference = atParticle[7] > 0.0 ? Vec3(reference / atParticle[7]) : Vec3::Zero();
      const Vec3 relative = velocity - reference;
      const LimitedCorrection limited =
          limitPressureCorrection(duI, velocity, relative, gradEps, options.restitution, options.limiter,
                                  options.minMod);
      out.pressureChange = limited.velocityChange;
      out.limited = limited.limited;
      out.wrongDirection = limited.wrongDirection;
    }
  }
  if (options.viscousPart)   // eqs. 29-30: du_II = dt F_i / m_i, F_i = V_i sum_c w_ic F_c / (eps_s,c V_cell)
    out.viscousChange = dt * volume / mass * Vec3(atParticle[4], atParticle[5], atParticle[6]);
  return out;
}

ParticleCollision collisionUpdate(const Grid& grid, const ParticleStencil& s, const CollisionFields& fields,
                                  const Vec3& velocity, double mass, double volume, double dt,
                                  const CollisionOptions& options) {
  // One pass over the corners: eps_s|_i, sum_c w_ic U_s,c and sum_c w_ic F_c / (eps_s,c V_cell).
  double atParticle[kCollisionCellStride];
  interpolateFixed<kCollisionCellStride>(grid, s, fields.cell, atParticle);
  Vec3 gradP = Vec3::Zero(), gradEps = Vec3::Zero();
  if (options.pressurePart)
    for (int a = 0; a < 3; ++a) {   // section 7a: [grad p_s]_i and [grad eps_s]_i from the faces
      double pair[kCollisionFaceStride] = {0.0, 0.0};   // d p_s / d x_a, d eps_s / d x_a
      forEachFaceNode(grid, s, a, [&](std::size_t f, double w) {
        addScaled<kCollisionFaceStride>(pair, w, fields.face[a] + kCollisionFaceStride * f);
      });
      gradP[a] = pair[0];
      gradEps[a] = pair[1];
    }
  return collisionFromInterpolated(atParticle, gradP, gradEps, velocity, mass, volume, dt, options);
}

CollisionCounts applyCollisionUpdates(const Grid& grid, const CollisionFields& fields, const ParticleArrays& p,
                                      const std::uint32_t* order, const double* vHalf, double dt,
                                      const CollisionOptions& options, bool correctedPosition, const WallSet* walls) {
  CollisionCounts counts;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t i = order ? order[k] : k;
    double* r = p.position.at(i);
    auto u = mutableVec(p.velocity, i);
    const ParticleCollision c =
        collisionUpdate(grid, computeStencil(grid, r), fields, u, p.mass[i], sphereVolume(p.radius[i]), dt, options);
    u += c.pressureChange + c.viscousChange;   // eq. 21: u^{n+1} = u' + du_I' + du_II
    counts.limited += c.limited;
    counts.wrongDirection += c.wrongDirection;
    if (correctedPosition)   // eq. 20 [choice]: r^{n+1} = r^n + dt u^{n+1} = r_drifted + dt (u^{n+1} - v(t+dt/2))
      for (int a = 0; a < 3; ++a) r[a] += dt * (u[a] - vHalf[3 * i + a]);
    if (walls) counts.wallCollisions += applyWallsToParticle(grid, *walls, r, p.velocity.at(i), p.radius[i]);
  }
  return counts;
}

}  // namespace cpm
