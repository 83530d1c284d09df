// cpm-core: interphase drag laws (docs/model.md section 3).
//
// A law returns beta / eps_s [kg/(m^3 s)], the drag per unit particle volume
// and unit slip velocity, so that the particle coefficient is
//     K_i = V_i beta / eps_s          and   f_drag,i = K_i (u_f|_i - u_i).
// Working with beta / eps_s keeps the single-particle limit eps_s -> 0 finite.
// Every law uses the interstitial slip |u_f - u_s| and the same Reynolds number
//     Re = eps_f rho_f |u_f - u_s| d / mu_f   (section 3).
// In CFDEM terms this is modelType A; a Model B caller divides K by eps_f.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cpm/views.hpp"

namespace cpm {

// Gas properties; defaults: air at 20 C, 1 atm [choice] (Table 3 says "air").
struct FluidProperties {
  double density = 1.2;       // rho_f [kg/m^3]
  double viscosity = 1.8e-5;  // mu_f [Pa s]
};

struct DragInput {
  double epsF = 1.0;      // gas fraction at the particle
  double slip = 0.0;      // |u_f - u_s| [m/s]
  double diameter = 0.0;  // d [m]
  FluidProperties fluid;
};

struct DragParameters {
  double gidaspowSwitch = 0.8;     // Gidaspow: Ergun below this eps_f, Wen-Yu at and above (section 3)
  double wenYuReSwitch = 1000.0;   // Wen-Yu: Cd = 0.44 at and above this Re (section 3)
  double minVoidFraction = 0.3;    // [choice] eps_f is clamped into [this, 1] before any law
};

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  virtual const char* name() const = 0;
  // beta / eps_s [kg/(m^3 s)] for eps_f already clamped into [minVoidFraction, 1].
  virtual double perParticleVolume(const DragInput& in) const = 0;

  // beta / eps_s with eps_f clamped (section 3).
  double betaOverEpsS(DragInput in) const;
  // beta [kg/(m^3 s)], per unit mixture volume (section 3).
  double beta(const DragInput& in) const;
  // K_i = V_i beta / eps_s [kg/s] (section 3).
  double particleCoefficient(double particleVolume, const DragInput& in) const;

  const DragParameters& parameters() const { return p_; }
  explicit DragLaw(const DragParameters& p) : p_(p) {}

 protected:
  DragParameters p_;
};

// Names accepted by makeDragLaw: gidaspow (default), wenyu, ergun, difelice,
// kochhill, beetstra (case, '-' and '_' are ignored: "Wen-Yu" works).
const std::vector<std::string>& dragLawNames();
// Throws std::invalid_argument listing the valid names for an unknown name.
constexpr const char* kDefaultDragLaw = "gidaspow";
std::unique_ptr<DragLaw> makeDragLaw(const std::string& name = kDefaultDragLaw, const DragParameters& parameters = {});

// Wen-Yu single-particle drag coefficient Cd(Re) (section 3), Cd = 0.44 for
// Re >= reSwitch. Returns +inf at Re = 0.
double wenYuDragCoefficient(double re, double reSwitch = 1000.0);

// K_i for every particle from the gas fraction and gas velocity at the
// particle (section 3): dragCoefficient[i] = V_i beta / eps_s.
void computeDragCoefficients(const DragLaw& law, const FluidProperties& fluid, ConstScalarView epsFAtParticle,
                             ConstVec3View fluidVelocityAtParticle, ConstVec3View particleVelocity,
                             ConstScalarView radius, ScalarView dragCoefficient);

}  // namespace cpm
