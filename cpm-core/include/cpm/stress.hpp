// cpm-core: continuum particle stress models (docs/model.md section 6, paper Table 1).
//
// Convention (docs/model.md): sigma_s = p_s I - 2 eps_s mu_s S is compression
// positive. A model gives the pressure p_s and the viscous coefficient
// 2 eps_s mu_s, so the tension-positive deviatoric stress is
// tau = 2 eps_s mu_s S and the stress force density on the solids is
// -grad p_s + div tau.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cpm/cell_statistics.hpp"

namespace cpm {

// Harris & Crighton (1994); Table 3.
struct HarrisCrightonParameters {
  double pStar = 10.0;   // P* [Pa]
  double beta = 2.0;     // exponent of eps_s
};

// Srivastava & Sundaresan (2003); Table 3.
struct SrivastavaSundaresanParameters {
  double fr = 0.05;      // Fr [N/m^2]
  double r = 2.0;
  double s = 3.0;
  double epsMin = 0.5;   // eps_min: p_c = 0 at and below
  double phiDeg = 28.0;  // internal friction angle [deg]
  double particleDiameter = 2.5e-3;   // d in Theta/d^2 [m] (Table 3)
};

// Lun et al. (1984) kinetic pressure (optional dilute-regime extension).
struct LunParameters {
  double restitution = 0.97;       // e_pp (Table 3)
  double particleDensity = 2526.0; // rho_s [kg/m^3] (Table 3)
};

struct StressParameters {
  double epsMax = 0.64;   // close packing (Table 3)
  double delta = 1e-7;    // regularisation of eps_max - eps_s (section 6)
  HarrisCrightonParameters hc;
  SrivastavaSundaresanParameters ss;
  LunParameters lun;
};

class StressModel {
 public:
  virtual ~StressModel() = default;
  virtual const char* name() const = 0;
  // p_s [Pa] at solids fraction epsS and granular temperature theta [m^2/s^2].
  virtual double pressure(double epsS, double theta) const = 0;
  // 2 eps_s mu_s [Pa s], given p_s, S:S [1/s^2] and theta; 0 for pressure-only models.
  virtual double viscousCoefficient(double pressure, double strainRateSquared, double theta) const;
};

// Names accepted by makeStressModel: "ss" (default), "hc", "lun".
const std::vector<std::string>& stressModelNames();
// Throws std::invalid_argument listing the valid names for an unknown name.
std::unique_ptr<StressModel> makeStressModel(const std::string& name, const StressParameters& parameters = {});

// Regularised distance to close packing used by HC and SS (section 6):
// max(eps_max - eps_s, delta (1 - eps_s)), floored at delta^2 [choice] so it
// stays positive (finite pressure) at and beyond eps_s = 1.
double closePackingDistance(double epsS, double epsMax, double delta);

// S = 1/2 (grad u + grad u^T) - 1/3 div(u) I (section 6).
Mat3 strainRateDeviator(const Mat3& gradU);

// Section 6 for every cell: p_s, |S| = sqrt(S:S) and tau = 2 eps_s mu_s S
// from eps_s, grad u_s and Theta already in cells.
void evaluateCellStress(const StressModel& model, CellFields& cells);
// The same with the stress taken at packing[c] in place of cells.epsS[c]
// (WallPacking::Reachable, stepper.hpp).
void evaluateCellStress(const StressModel& model, CellFields& cells, const double* packing);

}  // namespace cpm
