// cpm-core: collision velocity update (docs/model.md section 7, paper eqs. 26-30).
//
// (a) solids-pressure part: face gradient of p_s interpolated to the
//     particle, du_I = -dt [grad p_s]_i / (rho_p eps_s|_i), limited by
//     MinMod against -(1+e) times the velocity relative to the local mean and
//     applied only when that relative velocity points up the eps_s gradient.
// (b) viscous part: Gauss-theorem cell force F_c = sum_faces tau_f . S_f
//     (tau = 2 eps_s mu_s S, tension positive, i.e. F_c = -sum sigma_dev,f . S_f),
//     shared to the particles by volume, du_II = dt F_i / m_i.
#pragma once

#include <string>
#include <vector>

#include "cpm/cell_statistics.hpp"
#include "cpm/walls.hpp"

namespace cpm {

// Section 7a limiter [choice]: absolute (paper eq. 27, default) uses
// -(1+e)|u_i| du_rel/|du_rel|, relative uses -(1+e) du_rel.
// Projected [choice, docs/cpm-core.md]: -(1+e) max(u_i . n, 0) n with
// n = du_rel/|du_rel|, the particle's own speed along n instead of |u_i|;
// applied as one vector scaled into the limit (never raises |u_i|).
// Approach [choice]: du_I' = s du_I/|du_I| with 0 <= s <= min(|du_I|,
// (1+e) a), a = max(-u_i . du_I/|du_I|, 0) the particle's speed against the
// push: a hard-sphere reflection of that component off material at rest.
enum class LimiterVariant { Absolute, Relative, Projected, Approach };
// "absolute" | "relative" | "projected" | "approach" (limiterNames(), in the
// order of the enumerators); throws std::invalid_argument listing them.
LimiterVariant limiterFromName(const std::string& name);
const std::vector<std::string>& limiterNames();

// MinMod of eq. 27 [choice]: Tvd (0 where the signs differ, else the smaller
// magnitude, componentwise; default) or OpenFoam (OpenFOAM's minMod, the
// smaller magnitude with its own sign, componentwise, never 0).
enum class MinModVariant { Tvd, OpenFoam };
MinModVariant minModFromName(const std::string& name);   // "tvd" | "openfoam" (minModNames(), enumerator order)
const std::vector<std::string>& minModNames();

// Stress on wall faces in the Gauss sum of section 7b [choice]: Zero
// (traction-free: the walls act on the particles through section 9 only)
// or AdjacentCell (default) (zero gradient: the wall cell's own stress, which
// pushes a wall layer along its motion where the layer moves against the
// shear of the bulk, e.g. down at the walls of a bubbling bed, and so
// injects energy; docs/model.md section 7).
enum class WallFaceStress { AdjacentCell, Zero };

// Limit of the viscous momentum exchange across a face, section 7b [choice]:
// Stick: each face's exchange of each velocity component is
// MinMod-limited against a sixth of the exchange that would give the two
// cells one common velocity (J <= m_red |U_hi - U_lo| / 6, m_red the
// reduced mass of the two cells' mapped solids): the exchange never
// reverses their relative velocity, whatever dt and mu_s, and the viscous
// part conserves momentum and never adds kinetic energy to the cell means.
// None (default, with the cap): the plain eq. 28 sum.
enum class ViscousLimit { Stick, None };

// The local mean velocity that du_rel of section 7a is taken against
// [choice]: Geometric (default): sum_c w_ic U_s,c, every corner with its
// full trilinear weight, so a nearly empty bubble cell counts as much as
// the dense roof beside it. MassWeighted: sum_c w_ic M_c U_s,c / sum_c w_ic M_c
// (the mapped momentum over the mapped mass at the particle, as OpenFOAM's
// averaging interpolates a mean velocity): the velocity of the material
// around the particle (docs/model.md section 7).
enum class RelativeReference { Geometric, MassWeighted };
RelativeReference relativeReferenceFromName(const std::string& name);   // "geometric" | "mass"
const std::vector<std::string>& relativeReferenceNames();

// Section 7a [choice]: Explicit (default): eqs. 26-27 per particle, the
// MinMod against its relative velocity. Implicit (beyond the paper, issue
// 22 lead 7, packing.hpp): every particle gets the face-staggered velocity
// of the implicit packing solve, which the stepper then packs in place of
// grad p_s (docs/model.md section 7c).
enum class PackingCorrection { Explicit, Implicit };
PackingCorrection packingCorrectionFromName(const std::string& name);   // "explicit" | "implicit"
const std::vector<std::string>& packingCorrectionNames();

struct CollisionOptions {
  double restitution = 0.97;                 // e, particle-particle (Table 3)
  LimiterVariant limiter = LimiterVariant::Absolute;
  MinModVariant minMod = MinModVariant::Tvd;
  // The model issue's choices (Zero, Stick, no cap) are options until the
  // dry pour-and-settle test passes with them (docs/cpm-core.md choice 12).
  WallFaceStress wallStress = WallFaceStress::AdjacentCell;
  ViscousLimit viscousLimit = ViscousLimit::None;
  RelativeReference relativeReference = RelativeReference::Geometric;
  PackingCorrection packing = PackingCorrection::Explicit;
  bool pressurePart = true;                  // apply du_I' (section 7a)
  bool viscousPart = true;                   // apply du_II (section 7b)
  // [choice] stability cap of the explicit viscous update (section 7b), the
  // safeguard before ViscousLimit::Stick: the cell coefficient 2 eps_s mu_s
  // is limited so that the diffusion number (2 eps_s mu_s / (rho_p eps_s))
  // dt sum_a 1/h_a^2 stays <= this. It scales with 1/dt. <= 0: no cap.
  double maxViscousDiffusionNumber = 0.0025;
};

// A field on the faces of one grid: component a on the a-faces (grid.hpp).
struct FaceVectorField {
  void resize(const Grid& grid);
  std::vector<double> component[3];
  // Pointers in the form interpolateFaceVector() takes.
  void pointers(const double* out[3]) const;
};

// Section 7a: gradient of a cell-centred scalar on the cell faces,
// (f_{c} - f_{c-1}) / h between neighbours, 0 on the wall faces
// (zero-gradient wall values, as in the interpolation of section 4).
void faceGradient(const Grid& grid, const double* cellField, FaceVectorField& out);

// Each boundary face of `field` takes the value of the nearest interior face
// of its axis (a field linear through the boundary cell; with one cell along
// an axis the faces stay as they are). cpmFoam's grad p at the particles
// (pressureGradientAtParticles face, docs/model.md section 2): the gas, unlike
// p_s, has a non-zero normal gradient at the inlet and outlet.
void extrapolateToBoundaryFaces(const Grid& grid, FaceVectorField& field);

// Componentwise MinMod: 0 where the signs differ, else the smaller magnitude.
Vec3 minMod(const Vec3& a, const Vec3& b);
// OpenFOAM's minMod (VectorSpaceI.H / Scalar.H, v1912): componentwise
// |a_k| < |b_k| ? a_k : b_k, whatever the signs.
Vec3 minModOpenFoam(const Vec3& a, const Vec3& b);

// Section 7a for one particle, given du_I, the particle velocity u' and its
// velocity relative to the local mean du_rel, and grad eps_s at the particle.
struct LimitedCorrection {
  Vec3 velocityChange = Vec3::Zero();   // du_I'
  bool limited = false;                 // MinMod changed du_I (some component)
  bool wrongDirection = false;          // du_rel . grad eps_s <= 0: not applied
};
LimitedCorrection limitPressureCorrection(const Vec3& duI, const Vec3& velocity, const Vec3& relativeVelocity,
                                          const Vec3& gradEpsS, double restitution, LimiterVariant limiter,
                                          MinModVariant minModVariant = MinModVariant::Tvd);

// Section 7b [choice]: caps viscousCoefficient (and scales viscousStress)
// at maxDiffusionNumber * bulkDensity / (dt sum_a 1/h_a^2). Returns the
// number of cells capped (of those in `counted`, when given: a rank's
// owned cells).
std::size_t capViscousStress(const Grid& grid, double dt, double maxDiffusionNumber, CellFields& cells,
                             const CellBox* counted = nullptr);
// The cap of one cell: its coefficient limited to `cap` (the viscous
// stress scaled with it); true when it was capped.
bool capCellViscousStress(CellFields& cells, std::size_t c, double cap);

// What ViscousLimit::Stick needs: the cells' mapped solids velocity U_s
// (3 per cell) and mapped solids mass per volume rho_p eps_s, and dt.
struct StickLimit {
  const double* solidsVelocity;
  const double* bulkDensity;
  double dt;
};

// Section 7b, eq. 28: F_c = sum_faces tau_f . S_f with face stress the mean of
// the two neighbouring cells' tau (9 per cell, row-major); cells without
// mapped particle volume get F_c = 0 (nothing there to push). force: 3/cell.
// With a StickLimit each face's exchange is limited (ViscousLimit::Stick);
// returns the number of face components it cut (0 without; a face counts
// with its low cell, when that is in `counted`, if given).
std::size_t viscousCellForces(const Grid& grid, const double* viscousStress, const double* epsS,
                              WallFaceStress wallStress, double* force, const StickLimit* stick = nullptr,
                              const CellBox* counted = nullptr);

// Everything the per-particle update reads, packed so that one pass over the
// 8 corners (and one per face axis) fetches it all:
//  cell[8c .. 8c+6]   = eps_s, U_s (3), F_c / (eps_s,c V_cell) (3)   (eq. 29 per unit particle volume:
//                       F_i = V_i sum_c w_ic F_c / (eps_s,c V_cell), so that sum_i F_i = sum_c F_c);
//                       8c+7 = rho_p eps_s,c (mapped mass per volume). With
//                       RelativeReference::MassWeighted 8c+1..3 hold rho_p eps_s,c U_s,c
//                       instead (the mapped momentum per volume), so that the
//                       interpolated ratio is the mass-weighted mean. 8 doubles per
//                       cell interpolate as 4 SSE2 pairs
//  face[a][2f, 2f+1]  = d p_s / d x_a, d eps_s / d x_a on face f of axis a
//                       (PackingCorrection::Implicit: the correction velocity, then 0)
constexpr int kCollisionCellStride = 8;
constexpr int kCollisionFaceStride = 2;
struct CollisionFields {
  const double* cell = nullptr;
  const double* face[3] = {nullptr, nullptr, nullptr};
};

// Owning storage of CollisionFields, filled from the finalised fields.
struct CollisionFieldStorage {
  std::vector<double> cell, face[3];
  void pack(const Grid& grid, const CellFields& cells, const FaceVectorField& pressureGradient,
            const FaceVectorField& epsGradient, RelativeReference reference = RelativeReference::Geometric);
  CollisionFields view() const { return {cell.data(), {face[0].data(), face[1].data(), face[2].data()}}; }
};

struct ParticleCollision {
  Vec3 pressureChange = Vec3::Zero();   // du_I' (eq. 27)
  Vec3 viscousChange = Vec3::Zero();    // du_II (eq. 30)
  bool limited = false;
  bool wrongDirection = false;
};

// One cell's kCollisionCellStride entries of CollisionFieldStorage::cell
// (the layout above), V_cell = 1 / invCellVolume (a PolyMesh's own per cell).
void packCollisionCell(const CellFields& cells, std::size_t c, double invCellVolume, RelativeReference reference,
                       double* out);

// Sections 7a + 7b for one particle from what the mesh interpolated to it:
// the packed cell entries at the particle (kCollisionCellStride values,
// sum_c w_ic of the layout above) and [grad p_s]_i, [grad eps_s]_i. The
// Grid's collisionUpdate below and the PolyMesh's (poly_stepper.hpp) share it.
ParticleCollision collisionFromInterpolated(const double* atParticle, const Vec3& gradP, const Vec3& gradEps,
                                           const Vec3& velocity, double mass, double volume, double dt,
                                           const CollisionOptions& options);

// Sections 7a + 7b for one particle of mass m and volume V with velocity u'.
ParticleCollision collisionUpdate(const Grid& grid, const ParticleStencil& s, const CollisionFields& fields,
                                  const Vec3& velocity, double mass, double volume, double dt,
                                  const CollisionOptions& options);

// collisionUpdate for every particle, in the order order[0 .. n) (the
// stepper's home-cell order; nullptr: 0 .. n-1), each with the stencil of
// its position: u^{n+1} = u' + du_I' + du_II (eq. 21) and, with
// correctedPosition, r^{n+1} = r + dt (u^{n+1} - v(t+dt/2)) (eq. 20), where
// halfStepVelocity holds v(t+dt/2) (3 per particle). One loop in this file,
// so that the per-particle functions inline into it.
// With walls (not nullptr) each particle's wall collisions (section 9)
// follow its update in the same pass.
struct CollisionCounts {
  std::size_t limited = 0, wrongDirection = 0, wallCollisions = 0;
};
CollisionCounts applyCollisionUpdates(const Grid& grid, const CollisionFields& fields, const ParticleArrays& particles,
                                      const std::uint32_t* order, const double* halfStepVelocity, double dt,
                                      const CollisionOptions& options, bool correctedPosition,
                                      const WallSet* walls = nullptr);

}  // namespace cpm
