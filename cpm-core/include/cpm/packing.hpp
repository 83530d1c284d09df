// cpm-core: the implicit packing correction (docs/model.md section 7c),
// a beyond-paper alternative to the pressure part of section 7a (issue 22,
// lead 7). It follows OpenFOAM's MPPIC PackingModels/Implicit on the CPM
// grid: the solids fraction after the step's packing relaxation solves
//
//   alpha* - eps_s = dt div( D grad alpha* ),   D = dt p_s'(eps_s) / rho_p,
//
// with zero flux through the walls (p_s' = d p_s / d eps_s at the cell's
// Theta). Its solids flux -D grad alpha* carries solids down the packing
// gradient and conserves their volume exactly; the face velocity
// u_f = -D grad alpha* / alpha*_f is the correction every particle near
// that face gets (no per-particle MinMod, no direction test). With the
// mean-flux limit (OpenFOAM's applyLimiting) a face whose mean solids
// velocity U_s already moves the same way gets only the part of u_f beyond
// it. OpenFOAM's optional gravity flux is left out: gravity is in the
// particles' own forces here.
#pragma once

#include <cstddef>
#include <vector>

#include "cpm/collision.hpp"
#include "cpm/grid.hpp"
#include "cpm/stress.hpp"

namespace cpm {

struct ImplicitPackingOptions {
  double alphaMin = 1e-4;        // floor of alpha* where it divides (OpenFOAM's alphaMin)
  bool limitByMeanFlux = true;   // OpenFOAM's applyLimiting
  // [choice] numerical safeguard: the face coefficient dt D / h^2 is capped
  // here. Beyond it the relaxation of a two-cell mode is complete to
  // 1/(1+4*cap) within the step anyway, while the regularised p_s' near
  // close packing reaches 1e20 and would leave the flux to the rounding
  // of alpha* differences.
  double maxDiffusionNumber = 100.0;
  double tolerance = 1e-10;      // CG: |residual| / |eps_s| at the end
  int maxIterations = 2000;
};

struct ImplicitPackingReport {
  int iterations = 0;
  double relativeResidual = 0.0;
  std::size_t activeFaces = 0;    // faces with a non-zero coefficient
  std::size_t limitedFaces = 0;   // faces whose correction the mean-flux limit reduced
};

// Owns the solver's work arrays: after the first solve on a grid it does no
// heap allocation.
class ImplicitPacking {
 public:
  explicit ImplicitPacking(const Grid& grid, const ImplicitPackingOptions& options = {});

  // epsS: mapped solids fraction; stressDerivative: p_s'(eps_s) [Pa];
  // particleDensity: rho_p per cell (used where eps_s > 0); solidsVelocity:
  // U_s (3 per cell). Writes the face correction velocity (component a on
  // the a-faces, 0 on the walls) into `correction`.
  ImplicitPackingReport solve(const double* epsS, const double* stressDerivative, const double* particleDensity,
                              const double* solidsVelocity, double dt, FaceVectorField& correction);

  // alpha* of the last solve (numCells values).
  const std::vector<double>& relaxedFraction() const { return alpha_; }
  const ImplicitPackingOptions& options() const { return options_; }
  // Heap memory of the work arrays [bytes] (fix cpm's memory_usage()).
  std::size_t bytes() const;

 private:
  void applyOperator(const double* x, double* out) const;   // (I + L) x

  Grid grid_;
  ImplicitPackingOptions options_;
  std::vector<double> coefficient_[3];   // dt D_f / h_a^2 on the a-faces (0 on the walls)
  std::vector<double> cellCoefficient_;  // dt^2 p_s' / rho_p per cell
  std::vector<double> diagonal_, alpha_, residual_, preconditioned_, direction_, product_;
};

// p_s'(eps_s) of `model` at each cell's Theta, by a central difference of
// half-width 1e-6 (one-sided at eps_s < 1e-6).
void stressDerivative(const StressModel& model, const double* epsS, const double* theta, std::size_t cells,
                      double* out);

}  // namespace cpm
