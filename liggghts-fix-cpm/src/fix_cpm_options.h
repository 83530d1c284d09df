/* ----------------------------------------------------------------------
   CFD-CPM: options of `fix cpm`, parsed from LIGGGHTS' keyword/value list.

   Kept free of LIGGGHTS headers so the parser is unit-tested on its own;
   FixCPM turns a std::invalid_argument from here into error->all().
   Every keyword, its default and an example: doc/fix_cpm.txt.
------------------------------------------------------------------------- */
#ifndef CFDCPM_FIX_CPM_OPTIONS_H
#define CFDCPM_FIX_CPM_OPTIONS_H

#include <array>
#include <string>
#include <vector>

namespace cfdcpm {

// Hard-sphere wall parameters, docs/model.md section 9, Table 3 defaults. The same
// fields as cpm::WallParameters, but this header is seen (through fix_cpm.h
// and style_fix.h) by LIGGGHTS' own sources, compiled as C++11, so it cannot
// include cpm-core's C++17 headers; fix_cpm_stepper_options.cpp copies them.
struct WallOptions {
  double restitution = 0.97;            // e_w
  double friction = 0.35;               // mu_w
  double tangentialRestitution = 0.0;   // beta0
};

// Walls in the order xlo, xhi, ylo, yhi, zlo, zhi.
enum WallFace { XLO = 0, XHI, YLO, YHI, ZLO, ZHI, NUM_WALL_FACES };

// A wall of any shape on a general mesh (keyword `surface`): one of
// LIGGGHTS' primitive walls, with its values as fix wall/gran takes them.
struct SurfaceOption {
  std::string type;             // xplane .. zplane, xcylinder .. zcylinder, or stl
  std::vector<double> values;   // plane: its coordinate; cylinder: radius and the centre's two coordinates
  std::string file;             // stl: the STL file (as fix mesh/surface reads it)
};

struct FixCpmOptions {
  // Grid (docs/model.md section 4): nx ny nz cells over explicit bounds or the box.
  std::array<int, 3> cells{{0, 0, 0}};
  // ... or any OpenFOAM mesh (issue 29; docs/fix_cpm.md "Any mesh"): the
  // polyMesh folder, and the walls as surfaces.
  std::string meshPath;
  std::vector<SurfaceOption> surfaces;
  bool boundsFromBox = true;
  std::array<double, 6> bounds{{0, 0, 0, 0, 0, 0}};   // xlo xhi ylo yhi zlo zhi

  // Stress model (docs/model.md section 6, Table 1; Table 3 defaults).
  std::string stressModel = "ss";       // ss | hc | lun
  double epsMax = 0.64;                 // close packing
  double delta = 1e-7;                  // regularisation of (eps_max - eps_s)
  double hcPressure = 10.0;             // HC: P* [Pa]
  double hcExponent = 2.0;              // HC: beta
  double ssFr = 0.05;                   // SS: Fr [N/m^2]
  double ssR = 2.0;                     // SS: r
  double ssS = 3.0;                     // SS: s
  double ssEpsMin = 0.5;                // SS: eps_min
  double ssPhiDeg = 28.0;               // SS: internal friction angle [deg]

  // Collision update (docs/model.md section 7).
  double restitution = 0.97;            // e (particle-particle)
  std::string limiter = "absolute";     // absolute | relative | projected | approach
  std::string minMod = "tvd";           // tvd | openfoam
  double viscousCap = 0.0025;           // max diffusion number of the explicit viscous update (<= 0: none)
  bool viscousStickLimit = false;       // viscous_limit stick | none
  bool viscousWallAdjacent = true;      // viscous_wall adjacent (true) | zero (false)
  bool correctedPositionUpdate = true;  // position_update corrected | verlet
  bool statisticsFromFullStep = false;  // statistics_velocity full (u' = v(t+dt)) | half (v(t+dt/2))
  std::string correction = "both";      // parts of section 7 applied: both | pressure | viscous | none
  std::string relativeVelocity = "geometric";   // du_rel against: geometric | mass (section 7a)
  std::string wallFriction = "impulse";  // impulse (eq. 32) | approach (eq. 32 once per step) | continuum (mu_w p_s A traction), section 9
  std::string wallFraction = "fold";     // fold | reachable: the eps_s the stress sees in wall cells, section 4
  std::string wallGradient = "zero";    // zero | moment: the packing gradient on wall faces, section 7a
  std::string packing = "explicit";     // explicit (eqs. 26-27) | implicit (grid solve, 1 rank), section 7c

  // Intra-cell collisions (docs/model.md section 7d, beyond the paper).
  std::string dissipation = "none";     // none | collisional: Haff's decay of each cell's fluctuations
  std::string fluctuationReference = "interpolated";   // what (d1) damps about: interpolated | fit
  std::string collisionalPressure = "none";   // none | kinetic: p_c = 2 (1 + e_eff) rho_p eps_s^2 g0 Theta
  std::string collisionalViscosity = "none";  // none | kinetic: mu_c = 4/5 (1 + e_eff) rho_p eps_s^2 g0 d sqrt(Theta/pi)
  std::string radialDistribution = "carnahan_starling";   // g0 of the dissipation rate
  std::string radialDistributionStress = "carnahan_starling";   // g0_stress: of p_c and mu_c   // g0: carnahan_starling | lun
  double friction = 0.0;                // particle-particle mu (DEM's coefficientFriction), for e_eff
  std::string frictionLaw = "dem";      // e_eff from e and mu: dem (measured) | jenkins_zhang
  double g0StressMax = 1e6;             // g0_stress_max: the largest g0 of p_c and mu_c
  double restitutionEff = -1.0;         // e_eff of section 7d; < 0: from restitution and friction

  std::array<WallOptions, NUM_WALL_FACES> walls{};

  // Gas: none (dry granular flow) or coupled (per-atom Ksl, uf, dragforce).
  bool coupled = false;

  // Per-cell VTK output every vtkEvery steps (0: off) to vtkPrefix*.vtk.
  int vtkEvery = 0;
  std::string vtkPrefix = "cpm_cells";
};

// Parses the arguments after `fix ID group cpm`. Throws std::invalid_argument
// with a message that names the offending keyword or value.
FixCpmOptions parseFixCpmOptions(const std::vector<std::string>& args);

// The keywords parseFixCpmOptions accepts, for error messages and docs.
const std::vector<std::string>& fixCpmKeywords();

// Names of the per-atom properties (fix property/atom) that `gas coupled` reads,
// as CFDEM's couple/cfd/force/implicit registers them.
constexpr const char* kCoupledDragCoefficient = "Ksl";     // K_i [kg/s], scalar
constexpr const char* kCoupledFluidVelocity = "uf";        // u_f at particle, vector
constexpr const char* kCoupledExplicitForce = "dragforce"; // explicit non-drag force, vector

}  // namespace cfdcpm

#endif
