// cpm-core: hard-sphere particle-wall collisions (docs/model.md section 9, eqs. 31-32).
#pragma once

#include <array>
#include <cstddef>

#include "cpm/grid.hpp"

namespace cpm {

// Table 3 defaults.
struct WallParameters {
  double restitution = 0.97;            // e_w
  double friction = 0.35;               // mu_w
  double tangentialRestitution = 0.0;   // beta0
  bool enabled = true;                  // false: no collision on this face
};

// Faces in the order xlo, xhi, ylo, yhi, zlo, zhi (2*axis + side).
using WallSet = std::array<WallParameters, 6>;

// Eqs. 31-32 for velocity v and inward unit normal n (pointing into the
// domain) of a particle touching the wall; returns the post-collision velocity.
//   v_n' = -e_w v_n
//   mu_w (1+e_w)|v_n| >= 2/7 (1+beta0)|v_t| :  v_t' = v_t - 2/7 (1+beta0) v_t         (sticking)
//   otherwise                              :  v_t' = v_t - mu_w (1+e_w)|v_n| t_hat   (sliding)
Vec3 wallCollisionVelocity(const Vec3& v, const Vec3& inwardNormal, const WallParameters& wall);

// Applies the walls of the grid box to every particle. A particle collides
// with a face when its centre is closer than its radius to the face and it
// moves towards it; the velocity then follows eqs. 31-32. Any particle
// closer than its radius to a face is put back to contact distance
// [choice], so no particle leaves the box. Returns the number of collisions.
std::size_t applyWalls(const Grid& grid, const WallSet& walls, const ParticleArrays& particles);

// applyWalls for one particle (position r, velocity v, both changed in
// place): the number of wall collisions, for the fused particle loops.
int applyWallsToParticle(const Grid& grid, const WallSet& walls, double* r, double* v, double radius);

}  // namespace cpm
