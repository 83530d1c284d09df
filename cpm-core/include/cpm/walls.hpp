// cpm-core: hard-sphere particle-wall collisions (docs/model.md section 9, eqs. 31-32).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "cpm/grid.hpp"
#include "cpm/stress.hpp"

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

// How the wall friction mu_w acts (docs/model.md section 9) [choice]:
// Impulse (the paper's eq. 32, default): at every hard-sphere impact, with
// the impact's own normal impulse as the load; a step checks the walls
// twice, after the drift and after the collision update's corrected
// position. Approach: eq. 32 at the impacts of the drift only (the
// particle's own approach to the wall); the impacts that the collision
// update's push causes keep e_w but are frictionless, so a particle rubs
// at most once per step. Continuum: every impact is frictionless, and each
// wall cell feels the Coulomb traction mu_w p_s A against the slip of its
// solids (wallFrictionForces): the load is the solids stress the bed puts
// on the wall, as in the Johnson-Jackson wall condition of two-fluid models.
enum class WallFriction { Impulse, Approach, Continuum };
WallFriction wallFrictionFromName(const std::string& name);   // wallFrictionNames(): "impulse" | "approach" | "continuum"
const std::vector<std::string>& wallFrictionNames();

// The walls the hard-sphere impacts see under `friction`, after the drift
// (afterCollisionUpdate false) or after the collision update (true): the
// set itself, or the set with mu_w = 0 where `friction` takes it off.
WallSet impactWalls(const WallSet& walls, WallFriction friction, bool afterCollisionUpdate);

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

// WallPacking::Reachable (stepper.hpp, docs/model.md section 4): out[c] =
// epsS[c] / prod_a f_a, f_a = 1 - reach/h_a in a cell layer at an enabled
// wall of axis a (1 - 2 reach/h_a with walls on both sides of a one-cell
// axis), else 1. Particle centres stay `reach` from a wall: uniformly
// spread centres then read the same in wall cells as in the bulk.
void reachableFraction(const Grid& grid, const WallSet& walls, double reach, const double* epsS, double* out);

// WallFriction::Continuum (docs/model.md section 9): adds to the cell forces
// `force` (3 per cell, the section 7b viscous cell forces, which are shared
// to the particles by mass) the friction of every enabled wall face with
// mu_w > 0 on its wall cells: magnitude mu_w p_s,c A_face against the
// tangential part of the cell's solids velocity U_s,c, bounded by
// M_c |U_t| / (k dt) (M_c the mapped solids mass, k the cell's friction
// faces), so that no wall alone or together reverses the slip within a step.
// pressure: p_s per cell; bulkDensity: rho_p eps_s per cell; solidsVelocity:
// U_s (3 per cell). Returns the number of wall cells whose friction hit the bound.
std::size_t wallFrictionForces(const Grid& grid, const WallSet& walls, const double* pressure,
                               const double* bulkDensity, const double* solidsVelocity, double dt, double* force);

// The gradient that the face gradients of section 7a carry on the wall
// faces [choice] (docs/model.md section 7a): Zero (default): zero-gradient
// wall values. CentreOfMass: the sub-cell gradient that the wall cell's
// centre of mass shows. The fold of section 4 maps every particle between a
// wall and its cell's centre wholly to that cell, so a layer crowding
// against the wall changes no mapped field and meets no packing pressure.
enum class WallGradient { Zero, CentreOfMass };
WallGradient wallGradientFromName(const std::string& name);   // wallGradientNames(): "zero" | "moment"
const std::vector<std::string>& wallGradientNames();

// WallGradient::CentreOfMass: on the faces of every enabled wall (axes with
// at least 2 cells), the face gradients of eps_s and p_s from the wall
// cell's centre-of-mass offset. Particle centres spread linearly over the
// reachable span of length L = h - reach have their centre of mass
// delta = beta L / 12 from the span's middle, for the profile
// eps(x) = eps_c (1 + beta (x - mid) / L); so d eps / dx = 12 eps_c delta / L^2,
// with |beta| <= 2 (a density that stays non-negative over the span), and
// d p_s / dx is the secant of model's p_s over the span's two ends.
// Cells with fewer than minCount particle centres keep 0. eps_s (the
// fraction the stress sees), centreOfMass (3 per cell, absolute), count
// and theta per cell.
void wallLayerGradients(const Grid& grid, const WallSet& walls, double reach, const StressModel& model,
                        const double* epsS, const double* centreOfMass, const double* count, const double* theta,
                        int minCount, double* const epsGradient[3], double* const pressureGradient[3]);

}  // namespace cpm
