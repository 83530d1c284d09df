// cpm-core: the implicit packing correction (packing.hpp, docs/model.md section 7c).
#include "cpm/packing.hpp"

#include <algorithm>
#include <cmath>


namespace cpm {

namespace {

// Calls f(face, lo, hi) for every interior a-face, between cells lo and hi = lo + stride(a).
template <class F>
void forEachInteriorFace(const Grid& grid, int a, F&& f) {
  const int n[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
  const std::size_t stride = a == 0 ? 1 : a == 1 ? std::size_t(n[0]) : std::size_t(n[0]) * n[1];
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int along = a == 0 ? i : a == 1 ? j : k;
        if (along == 0) continue;   // the low face of the first layer is a wall
        const std::size_t hi = grid.index(i, j, k);
        f(grid.faceIndex(a, i, j, k), hi - stride, hi);   // the low face of hi has hi's own ijk
      }
}

double dot(const std::vector<double>& x, const std::vector<double>& y) {
  double s = 0.0;
  for (std::size_t c = 0; c < x.size(); ++c) s += x[c] * y[c];
  return s;
}

}  // namespace

ImplicitPacking::ImplicitPacking(const Grid& grid, const ImplicitPackingOptions& options)
    : grid_(grid), options_(options) {
  for (int a = 0; a < 3; ++a) coefficient_[a].assign(grid_.numFaces(a), 0.0);
  const std::size_t n = grid_.numCells();
  for (auto* v : {&cellCoefficient_, &diagonal_, &alpha_, &residual_, &preconditioned_, &direction_, &product_}) v->assign(n, 0.0);
}

std::size_t ImplicitPacking::bytes() const {
  std::size_t total = 0;
  for (const auto* v : {&cellCoefficient_, &diagonal_, &alpha_, &residual_, &preconditioned_, &direction_, &product_})
    total += v->capacity() * sizeof(double);
  for (const auto& face : coefficient_) total += face.capacity() * sizeof(double);
  return total;
}

void ImplicitPacking::applyOperator(const double* x, double* out) const {
  for (std::size_t c = 0; c < grid_.numCells(); ++c) out[c] = x[c];
  for (int a = 0; a < 3; ++a) {
    const double* g = coefficient_[a].data();
    forEachInteriorFace(grid_, a, [&](std::size_t f, std::size_t lo, std::size_t hi) {
      const double flux = g[f] * (x[hi] - x[lo]);   // the a-face's share of -dt div(D grad x)
      out[lo] -= flux;
      out[hi] += flux;
    });
  }
}

ImplicitPackingReport ImplicitPacking::solve(const double* epsS, const double* stressDerivative,
                                             const double* particleDensity, const double* solidsVelocity, double dt,
                                             FaceVectorField& correction) {
  ImplicitPackingReport report;
  const std::size_t n = grid_.numCells();
  // dt D = dt^2 p_s' / rho_p per cell (OpenFOAM's deltaT tauPrime / rho,
  // times the dt of the ddt term), 0 without solids
  for (std::size_t c = 0; c < n; ++c) {
    const bool solids = epsS[c] > 0.0 && particleDensity[c] > 0.0;
    cellCoefficient_[c] = solids ? dt * dt * std::max(stressDerivative[c], 0.0) / particleDensity[c] : 0.0;
  }
  std::fill(diagonal_.begin(), diagonal_.end(), 1.0);
  for (int a = 0; a < 3; ++a) {
    const double invH2 = grid_.inverseSpacing(a) * grid_.inverseSpacing(a);
    std::fill(coefficient_[a].begin(), coefficient_[a].end(), 0.0);
    double* g = coefficient_[a].data();
    forEachInteriorFace(grid_, a, [&](std::size_t f, std::size_t lo, std::size_t hi) {
      // linear interpolation of the cell coefficients to the face, as fvc::interpolate
      g[f] = std::min(0.5 * (cellCoefficient_[lo] + cellCoefficient_[hi]) * invH2, options_.maxDiffusionNumber);
      diagonal_[lo] += g[f];
      diagonal_[hi] += g[f];
      report.activeFaces += g[f] > 0.0;
    });
  }
  // (I + L) alpha* = eps_s by Jacobi-preconditioned conjugate gradients from alpha* = eps_s
  for (std::size_t c = 0; c < n; ++c) alpha_[c] = epsS[c];
  applyOperator(alpha_.data(), product_.data());
  for (std::size_t c = 0; c < n; ++c) residual_[c] = epsS[c] - product_[c];
  const double target = options_.tolerance * std::sqrt(std::max(dot(alpha_, alpha_), 1e-300));
  double rz = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    preconditioned_[c] = residual_[c] / diagonal_[c];
    direction_[c] = preconditioned_[c];
    rz += residual_[c] * preconditioned_[c];
  }
  double residualNorm = std::sqrt(dot(residual_, residual_));
  while (residualNorm > target && report.iterations < options_.maxIterations) {
    applyOperator(direction_.data(), product_.data());
    const double step = rz / dot(direction_, product_);
    for (std::size_t c = 0; c < n; ++c) {
      alpha_[c] += step * direction_[c];
      residual_[c] -= step * product_[c];
      preconditioned_[c] = residual_[c] / diagonal_[c];
    }
    const double rzNew = dot(residual_, preconditioned_);
    for (std::size_t c = 0; c < n; ++c) direction_[c] = preconditioned_[c] + rzNew / rz * direction_[c];
    rz = rzNew;
    residualNorm = std::sqrt(dot(residual_, residual_));
    ++report.iterations;
  }
  report.relativeResidual = residualNorm / std::max(target / options_.tolerance, 1e-300);
  // face velocities: u_f = -D grad alpha* / alpha*_f = -(h^2 g / dt) (alpha*_hi - alpha*_lo) / h / alpha*_f
  correction.resize(grid_);
  for (int a = 0; a < 3; ++a) {
    std::fill(correction.component[a].begin(), correction.component[a].end(), 0.0);
    double* u = correction.component[a].data();
    const double* g = coefficient_[a].data();
    const double scale = grid_.spacing(a) / dt;
    forEachInteriorFace(grid_, a, [&](std::size_t f, std::size_t lo, std::size_t hi) {
      if (!(g[f] > 0.0)) return;
      const double alphaFace = std::max(0.5 * (alpha_[lo] + alpha_[hi]), options_.alphaMin);
      double value = -scale * g[f] * (alpha_[hi] - alpha_[lo]) / alphaFace;
      if (options_.limitByMeanFlux) {
        // OpenFOAM's applyLimiting: against the face's mean solids velocity,
        // the part of the correction that the mean motion already makes is not added again
        const double mean = 0.5 * (solidsVelocity[3 * lo + a] + solidsVelocity[3 * hi + a]);
        const double limited = mean * value < 0.0 ? value
                               : value > 0.0      ? std::max(value - mean, 0.0)
                                                  : std::min(value - mean, 0.0);
        report.limitedFaces += limited != value;
        value = limited;
      }
      u[f] = value;
    });
  }
  return report;
}

void stressDerivative(const StressModel& model, const double* epsS, const double* theta, std::size_t cells,
                      double* out) {
  constexpr double half = 1e-6;
  for (std::size_t c = 0; c < cells; ++c) {
    const double lo = std::max(epsS[c] - half, 0.0), hi = epsS[c] + half;
    out[c] = (model.pressure(hi, theta[c]) - model.pressure(lo, theta[c])) / (hi - lo);
  }
}

}  // namespace cpm
