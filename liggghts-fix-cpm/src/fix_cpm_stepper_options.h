/* ----------------------------------------------------------------------
   CFD-CPM: from `fix cpm` options to a cpm-core stepper.

   No LIGGGHTS headers: the translation of every keyword to the cpm-core
   parameter it sets is unit-tested on its own.
------------------------------------------------------------------------- */
#ifndef CFDCPM_FIX_CPM_STEPPER_OPTIONS_H
#define CFDCPM_FIX_CPM_STEPPER_OPTIONS_H

#include <array>
#include <cstddef>
#include <memory>

#include "cpm/stepper.hpp"
#include "fix_cpm_options.h"

namespace cfdcpm {

struct GridBox {
  std::array<double, 3> lo, hi;
};

// Particle properties the stress models take as parameters: d in the SS
// Theta/d^2 term and rho_s of the Lun pressure. Table 3 values by default;
// fix cpm passes the number means of its atoms.
struct ParticleProperties {
  double meanDiameter = 2.5e-3;   // [m]
  double meanDensity = 2526.0;    // [kg/m^3]
};

// Every option of fix cpm mapped onto cpm-core's parameters.
cpm::StepperOptions toStepperOptions(const FixCpmOptions& options, double dt, const ParticleProperties& particles);

// Throws std::invalid_argument (from cpm-core) for a bad grid or dt.
std::unique_ptr<cpm::Stepper> makeStepper(const FixCpmOptions& options, const GridBox& box, double dt,
                                          const ParticleProperties& particles, std::size_t particleCapacity);

}  // namespace cfdcpm

#endif
