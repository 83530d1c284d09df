// cpm-core: intra-cell collisional dissipation and the collisional pressure
// (docs/model.md section 7d; beyond the paper: its future work, "the random
// and dissipative forces originating due to intra-cell particle collisions").
//
// CPM particles never touch: below the packing where the stress of section 6
// acts, nothing takes fluctuation energy out of the bulk, where every DEM
// collision does (issue 27: a homogeneous cooling box keeps all of it).
//
// (d1) Dissipation. Kinetic theory's collisional loss (Lun et al. 1984),
//        gamma = 12 (1 - e^2) g0 eps_s^2 rho_p Theta^{3/2} / (d sqrt(pi)),
//      on the cell's granular energy 3/2 rho_p eps_s Theta gives Haff's law
//        dTheta/dt = -a Theta^{3/2},   a = 8 (1 - e^2) g0 eps_s / (d sqrt(pi)),
//      whose exact solution over one step scales the velocity fluctuations by
//        f = 1 / (1 + a sqrt(Theta) dt / 2)   (0 < f <= 1 for any dt).
//      Each particle's fluctuation about the local mean velocity
//      (FluctuationReference below) is scaled by f, so its energy falls by
//      f^2 and the momentum is conserved.
//      Friction enters through an effective restitution e_eff < e, the one
//      our DEM measures (FrictionLaw below).
// (d2) Collisional pressure p_c = 2 (1 + e_eff) rho_p eps_s^2 g0 Theta: the
//      collisional transfer only, since the particles' own streaming already
//      carries the kinetic part rho_p eps_s Theta. CollisionalPressure::Kinetic
//      adds it to the packing pressure p_s of section 6, so it acts through
//      the limited correction of eqs. 26-27 as every solids pressure of the
//      paper does (stable however stiff g0 gets). ::KineticForce applies it
//      as the explicit finite-volume force -sum_faces p_f S_f instead, with
//      the face value sqrt(p_lo p_hi) (the collisions across a face need
//      partners on both sides: kinetic theory's pair density there is
//      eps_lo eps_hi, so a nearly empty cell beside a dense one gets an
//      acceleration bounded by the dense side's Theta, not 1 / eps), a wall
//      face the cell's own p_c (a uniform p_c pushes nothing); it is added to
//      the cell force of section 7b and shared to the particles as eq. 29
//      shares it, so momentum is conserved between cells. It is explicit:
//      with g0 near its divergence it can exceed the step's stability.
// (d3) Collisional viscosity mu_c = 4/5 (1 + e_eff) rho_p eps_s^2 g0 d
//      sqrt(Theta / pi) (Lun et al. 1984, the collisional part; again the
//      streaming carries the kinetic part). A cell's particles fluctuate about
//      its linear fit, which (d1) keeps; differences between the means of
//      neighbouring cells are, at the cell scale, what DEM's collisions across
//      the cell faces relax. Its force is the compact finite-volume flux
//      A mu_f (U_nb - U_c) / h on each interior face (mu_f the mean of the two
//      cells, U the mapped solids velocities), which conserves momentum and
//      takes energy out of every difference, bounded as the stick limit of
//      section 7b bounds a face (never more than a sixth of what gives the
//      two cells one velocity), so it is stable at any dt.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cpm/cell_statistics.hpp"

namespace cpm {

enum class Dissipation { None, Collisional };
Dissipation dissipationFromName(const std::string& name);   // "none" | "collisional"
const std::vector<std::string>& dissipationNames();

enum class CollisionalPressure { None, Kinetic, KineticForce };
enum class CollisionalViscosity { None, Kinetic };
CollisionalViscosity collisionalViscosityFromName(const std::string& name);   // "none" | "kinetic"
const std::vector<std::string>& collisionalViscosityNames();
CollisionalPressure collisionalPressureFromName(const std::string& name);   // "none" | "kinetic" | "kinetic_force"
const std::vector<std::string>& collisionalPressureNames();

// The radial distribution function at contact [choice]:
// CarnahanStarling (1969): (1 - eps/2) / (1 - eps)^3, finite up to eps = 1;
// Lun (Lun & Savage 1986): (1 - eps/eps_max)^(-2.5 eps_max), infinite at
// eps_max (and taken as infinite beyond it: the fluctuation is then removed
// in one step).
enum class RadialDistribution { CarnahanStarling, Lun };
RadialDistribution radialDistributionFromName(const std::string& name);   // "carnahan_starling" | "lun"
const std::vector<std::string>& radialDistributionNames();

// What a particle's fluctuation is taken about in (d1) [choice]:
// Interpolated (default): the mapped solids velocity U_s interpolated to the
// particle with the trilinear weights of section 4, the mean of the
// material around it whatever cell its centre is in (the reference of
// O'Rourke & Snider's damping and of section 7a). Interpolation and mapping
// share their weights, so sum_i m_i U_s(r_i) = sum_i m_i v_i: the damping
// conserves the total momentum exactly and moves momentum only within a
// particle's 8-cell stencil; a linear velocity field is reproduced away
// from the walls and so not damped there. The means of neighbouring cells
// relax towards each other as their particles' collisions across the cell
// faces make them do.
// LinearFit: the home cell's V_cm + grad u_s^T (r - R_cm): each cell's
// momentum and resolved gradient are kept exactly, but so is every
// difference between the means and gradients of neighbouring cells, which
// then only the stress and the particles' migration can relax (in
// homogeneous cooling with friction, 46% of the energy left after 0.5 s sits
// there, where DEM has none).
enum class FluctuationReference { Interpolated, LinearFit };
FluctuationReference fluctuationReferenceFromName(const std::string& name);   // "interpolated" | "fit"
const std::vector<std::string>& fluctuationReferenceNames();

struct DissipationOptions {
  FluctuationReference reference = FluctuationReference::Interpolated;
  Dissipation model = Dissipation::None;
  CollisionalPressure pressure = CollisionalPressure::None;
  CollisionalViscosity viscosity = CollisionalViscosity::None;
  double restitution = 0.97;         // e_eff (friction included)
  RadialDistribution g0 = RadialDistribution::CarnahanStarling;        // of the dissipation rate (d1)
  RadialDistribution g0Stress = RadialDistribution::CarnahanStarling;  // of p_c and mu_c (d2, d3)
  // The largest g0 of p_c and mu_c (docs/model.md 7d, d2): Lun's diverges at
  // eps_max; 1e6 is the numerical cap every earlier run used, a value from
  // DEM's measured contact pressure bounds it physically (g0_stress_max)
  double g0StressMax = 1e6;
  double epsMax = 0.64;              // for RadialDistribution::Lun
  double particleDiameter = 2.5e-3;  // d [m]
};

// g0(eps_s); +inf where it diverges.
double radialDistribution(RadialDistribution model, double epsS, double epsMax);

// How friction turns into an effective restitution [choice]:
// MeasuredDem (default): the law our DEM measures in homogeneous cooling
// (LIGGGHTS' hertz, tangential history; validation/cooling.py, docs/model.md
// section 7d): 1 - e_eff^2 = r_n(e) (1 - e^2) + Delta(e, mu), interpolated
// linearly in e and mu between the measured points (e 0.84, 0.9, 0.97; mu 0
// to 1) and held at the nearest one beyond them. Friction's share Delta
// saturates where the collisions stick, at rough-sphere theory's limit.
// JenkinsZhang (2002), nearly elastic, slightly frictional spheres:
// e_eff = e - 3/2 mu exp(-3 mu), floored at 0 (it falls short of the DEM
// from mu 0.1 on, and returns to e at large mu).
enum class FrictionLaw { MeasuredDem, JenkinsZhang };
FrictionLaw frictionLawFromName(const std::string& name);   // "dem" | "jenkins_zhang"
const std::vector<std::string>& frictionLawNames();
double effectiveRestitution(double restitution, double friction, FrictionLaw law = FrictionLaw::MeasuredDem);

// The cell's Theta about its linear fit, corrected for the degrees of
// freedom the fit takes: N / (N - p) Theta, p = 4 parameters per component
// (mean and gradient) with at least minParticlesForGradient particles, else 1
// (the mean). The sample variance about a least-squares fit underestimates
// the variance of the particles' velocities by (N - p) / N.
double unbiasedFluctuationTheta(double theta, double count, int minParticlesForGradient);

// Haff's a of (d1) [1/(s sqrt(m^2/s^2))]: dTheta/dt = -a Theta^{3/2}; +inf where g0 is.
double haffCoefficient(const DissipationOptions& options, double epsS);

// f of (d1) for one step dt at (eps_s, Theta); 1 where there is nothing to damp.
double fluctuationDecayFactor(const DissipationOptions& options, double epsS, double theta, double dt);

// f for every cell from its mapped eps_s and its fluctuation Theta (about
// the linear fit, CellFields::fluctuationTheta); factor has numCells entries.
// (unbiasedFluctuationTheta) factor has numCells entries.
void fluctuationDecayFactors(const DissipationOptions& options, const CellFields& cells, double dt,
                             int minParticlesForGradient, double* factor);

// (d1) for every particle: u_i -= (1 - f_c) (v_i - reference_i), c = homeCell[i],
// reference_i as options.reference says, with v_i the velocity the cell
// statistics were taken from (statisticsVelocity, 3 per particle; nullptr:
// the particles' own velocities) and r_i the positions they were taken at.
// Returns the kinetic energy removed [J] (for the log and the tests).
double applyDissipation(const Grid& grid, const DissipationOptions& options, const CellFields& cells,
                        const double* factor, const ParticleArrays& particles, const std::uint32_t* homeCell,
                        const double* statisticsVelocity = nullptr);

// (d2): p_c per cell from the cell's eps_s, bulk density and fluctuation Theta
// (unbiasedFluctuationTheta).
void collisionalPressure(const DissipationOptions& options, const CellFields& cells, int minParticlesForGradient,
                         double* pressure);

// (d3): mu_c per cell, as collisionalPressure.
void collisionalViscosity(const DissipationOptions& options, const CellFields& cells, int minParticlesForGradient,
                          double* viscosity);

// (d3): adds the bounded face fluxes A mu_f (U_nb - U_c) / h to force (3 per
// cell) of the cells with particles, from the mapped solids velocities and
// bulk densities of cells; returns the face components the bound cut.
std::size_t addViscousExchange(const Grid& grid, const double* viscosity, const CellFields& cells, double dt,
                               double* force);

// (d2): adds -sum_faces p_f S_f to force (3 per cell) of every cell with
// particles (mapped eps_s > 0).
void addPressureForces(const Grid& grid, const double* pressure, const double* epsS, double* force);

}  // namespace cpm
