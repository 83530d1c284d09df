// cpm-core: velocity Verlet with implicit drag (docs/model.md section 8, paper Table 2).
//
//   1. v(t+dt/2) = [v(t) + dt/(2m) (F_nd(t) + K u_f)] / (1 + K dt/(2m))
//   2. r(t+dt)   = r(t) + dt v(t+dt/2)
//   3. recompute eps_s from the new positions          (stepper: map phase)
//   4. F_nd, K at t+dt                                  (caller: forcing)
//   5. v(t+dt)   = [v(t+dt/2) + dt/(2m) (F_nd + K u_f)] / (1 + K dt/(2m))
// The drag term is implicit, so the scheme is unconditionally stable in K dt/m.
#pragma once

#include "cpm/views.hpp"
#include "cpm/walls.hpp"

namespace cpm {

// Forces on the particles other than the collision stress (section 8):
// F_nd = nonDragForce + m g, and the drag K_i (u_f|_i - u_i). Empty views
// mean zero (a dry granular run has only gravity).
struct ParticleForcing {
  ConstVec3View nonDragForce;       // e.g. -V_i grad p|_i, or LIGGGHTS' f [N]
  ConstVec3View explicitForce;      // optional second part of F_nd, added to it (fix cpm: the coupling's) [N]
  ConstScalarView dragCoefficient;  // K_i = V_i beta / eps_s [kg/s]
  ConstVec3View fluidVelocity;      // u_f|_i [m/s]
  Vec3 gravity = Vec3::Zero();      // g [m/s^2], added as m_i g
};

// Table 2 steps 1 / 5 for one particle.
Vec3 implicitDragHalfKick(const Vec3& v, const Vec3& nonDragForce, double dragCoefficient, const Vec3& fluidVelocity,
                          double mass, double dt);

// Table 2 step 1 or 5 for every particle.
void halfKick(const ParticleArrays& particles, const ParticleForcing& forcing, double dt);

// Table 2 step 2: r += dt v.
void drift(Vec3View position, ConstVec3View velocity, double dt);

// The same steps fused into one pass over the particles (the same
// arithmetic per particle as the separate calls):
// halfKick then drift (Table 2 steps 1-2), with walls (not nullptr) each
// particle's wall collisions (section 9) right after its drift; returns
// their number, and (largestSpeedSquared not nullptr) the largest |v|^2 of
// the drift there, for fix cpm's check of steps longer than a cell ...
std::size_t halfKickAndDrift(const ParticleArrays& particles, const ParticleForcing& forcing, double dt,
                             const Grid* grid = nullptr, const WallSet* walls = nullptr,
                             double* largestSpeedSquared = nullptr);
// ... and step 5 after copying each v(t+dt/2) to velocityBefore (3 per particle).
void recordAndHalfKick(const ParticleArrays& particles, const ParticleForcing& forcing, double dt,
                       double* velocityBefore);

}  // namespace cpm
