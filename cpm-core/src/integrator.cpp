// cpm-core: velocity Verlet with implicit drag (docs/model.md section 8).
#include "cpm/integrator.hpp"

#include <algorithm>

namespace cpm {

Vec3 implicitDragHalfKick(const Vec3& v, const Vec3& nonDragForce, double k, const Vec3& uf, double mass, double dt) {
  const double halfStepOverMass = 0.5 * dt / mass;
  // Table 2, steps 1 and 5: [v + dt/(2m)(F_nd + K u_f)] / (1 + K dt/(2m))
  return (v + halfStepOverMass * (nonDragForce + k * uf)) / (1.0 + k * halfStepOverMass);
}

namespace {

// The half kick of particle i, for the loops below.
struct HalfKick {
  const ParticleArrays& p;
  const ParticleForcing& f;
  double dt;
  bool haveForce = !f.nonDragForce.empty(), haveExplicit = !f.explicitForce.empty(),
       haveDrag = !f.dragCoefficient.empty(), haveFluid = !f.fluidVelocity.empty();
  void operator()(std::size_t i) const {
    const double m = p.mass[i];
    Vec3 force = m * f.gravity;   // F_nd = m g + explicit non-drag force
    if (haveForce && haveExplicit)   // the same sum as a caller's f + f_explicit array
      force += Vec3(f.nonDragForce.get(i) + f.explicitForce.get(i));
    else if (haveForce)
      force += f.nonDragForce.get(i);
    const double k = haveDrag ? f.dragCoefficient[i] : 0.0;
    const Vec3 uf = haveFluid ? Vec3(f.fluidVelocity.get(i)) : Vec3::Zero();
    mutableVec(p.velocity, i) = implicitDragHalfKick(p.velocity.get(i), force, k, uf, m, dt);
  }
};

}  // namespace

void halfKick(const ParticleArrays& p, const ParticleForcing& f, double dt) {
  const HalfKick kick{p, f, dt};
  for (std::size_t i = 0; i < p.size(); ++i) kick(i);
}

void drift(Vec3View position, ConstVec3View velocity, double dt) {
  for (std::size_t k = 0; k < 3 * position.n; ++k) position.data[k] += dt * velocity.data[k];   // Table 2, step 2
}

std::size_t halfKickAndDrift(const ParticleArrays& p, const ParticleForcing& f, double dt, const Grid* grid,
                             const WallSet* walls, double* largestSpeedSquared) {
  const HalfKick kick{p, f, dt};
  std::size_t collisions = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    kick(i);   // Table 2, step 1
    double* r = p.position.at(i);
    double* v = p.velocity.at(i);
    for (int a = 0; a < 3; ++a) r[a] += dt * v[a];   // step 2
    largest = std::max(largest, v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (walls) collisions += applyWallsToParticle(*grid, *walls, r, v, p.radius[i]);   // section 9
  }
  if (largestSpeedSquared) *largestSpeedSquared = largest;
  return collisions;
}

void recordAndHalfKick(const ParticleArrays& p, const ParticleForcing& f, double dt, double* velocityBefore) {
  const HalfKick kick{p, f, dt};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* v = p.velocity.at(i);
    for (int a = 0; a < 3; ++a) velocityBefore[3 * i + a] = v[a];
    kick(i);   // Table 2, step 5
  }
}

}  // namespace cpm
