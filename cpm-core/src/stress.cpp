// cpm-core: particle stress models (docs/model.md section 6, paper Table 1).
#include "cpm/stress.hpp"

#include <algorithm>
#include <cmath>

#include "names.hpp"

namespace cpm {

double StressModel::viscousCoefficient(double, double, double) const { return 0.0; }

double closePackingDistance(double epsS, double epsMax, double delta) {
  // Section 6 denominators: max(eps_max - eps_s, delta (1 - eps_s)); the
  // delta^2 floor [choice] keeps it > 0 for eps_s >= 1 - delta.
  return std::max({epsMax - epsS, delta * (1.0 - epsS), delta * delta});
}

namespace {

// Harris & Crighton: p_s = P* eps_s^beta / max(eps_max - eps_s, delta (1 - eps_s)).
class HarrisCrighton final : public StressModel {
 public:
  explicit HarrisCrighton(const StressParameters& p) : p_(p) {}
  const char* name() const override { return "hc"; }
  double pressure(double epsS, double) const override {
    const double eps = std::max(epsS, 0.0);
    return p_.hc.pStar * std::pow(eps, p_.hc.beta) / closePackingDistance(eps, p_.epsMax, p_.delta);   // section 6, HC
  }

 private:
  StressParameters p_;
};

// Srivastava & Sundaresan: p_c = Fr (eps_s - eps_min)^r / max(...)^s for eps_s > eps_min, else 0;
// sigma_s = p_c I - p_c sqrt(2) sin(phi) S / sqrt(S:S + Theta/d^2).
class SrivastavaSundaresan final : public StressModel {
 public:
  explicit SrivastavaSundaresan(const StressParameters& p)
      : p_(p), sqrt2SinPhi_(std::sqrt(2.0) * std::sin(p.ss.phiDeg * M_PI / 180.0)),
        invDiameterSquared_(1.0 / (p.ss.particleDiameter * p.ss.particleDiameter)) {}
  const char* name() const override { return "ss"; }
  double pressure(double epsS, double) const override {
    if (!(epsS > p_.ss.epsMin)) return 0.0;   // section 6, SS: p_c = 0 for eps_s <= eps_min
    const double distance = closePackingDistance(epsS, p_.epsMax, p_.delta);
    return p_.ss.fr * std::pow(epsS - p_.ss.epsMin, p_.ss.r) / std::pow(distance, p_.ss.s);   // section 6, SS p_c
  }
  double viscousCoefficient(double pressure, double strainRateSquared, double theta) const override {
    // section 6, SS: 2 eps_s mu_s = p_c sqrt(2) sin(phi) / sqrt(S:S + Theta/d^2)
    const double rate = std::sqrt(strainRateSquared + theta * invDiameterSquared_);
    return rate > 0.0 ? pressure * sqrt2SinPhi_ / rate : 0.0;   // S = 0 there, so tau = 0 either way
  }

 private:
  StressParameters p_;
  double sqrt2SinPhi_, invDiameterSquared_;
};

// Lun et al.: p_s = [1 + 2 (1 + e) eps_s g0] eps_s rho_s Theta, with
// g0 = 1 / (1 - (eps_s/eps_max)^(1/3)) [choice], denominator floored at delta.
class Lun final : public StressModel {
 public:
  explicit Lun(const StressParameters& p) : p_(p) {}
  const char* name() const override { return "lun"; }
  double pressure(double epsS, double theta) const override {
    const double eps = std::max(epsS, 0.0);
    const double g0 = 1.0 / std::max(1.0 - std::cbrt(eps / p_.epsMax), p_.delta);   // radial distribution
    return (1.0 + 2.0 * (1.0 + p_.lun.restitution) * eps * g0) * eps * p_.lun.particleDensity * theta;   // section 6, Lun
  }

 private:
  StressParameters p_;
};

}  // namespace

const std::vector<std::string>& stressModelNames() {
  static const std::vector<std::string> names = {"ss", "hc", "lun"};
  return names;
}

std::unique_ptr<StressModel> makeStressModel(const std::string& name, const StressParameters& parameters) {
  const std::string key = detail::lowercase(name);
  if (key == "ss") return std::make_unique<SrivastavaSundaresan>(parameters);
  if (key == "hc") return std::make_unique<HarrisCrighton>(parameters);
  if (key == "lun") return std::make_unique<Lun>(parameters);
  throw detail::unknownName("stress model", name, stressModelNames());
}

Mat3 strainRateDeviator(const Mat3& gradU) {
  const Mat3 symmetric = 0.5 * (gradU + gradU.transpose());   // section 6: S
  return symmetric - gradU.trace() / 3.0 * Mat3::Identity();
}

void evaluateCellStress(const StressModel& model, CellFields& cells) {
  evaluateCellStress(model, cells, cells.epsS.data());
}

void evaluateCellStress(const StressModel& model, CellFields& cells, const double* packing) {
  using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  for (std::size_t c = 0; c < cells.numCells(); ++c) {
    const Mat3 gradU = Eigen::Map<const RowMat3>(&cells.velocityGradient[9 * c]);
    const Mat3 s = strainRateDeviator(gradU);
    const double sDotS = s.squaredNorm();   // S:S
    const double p = model.pressure(packing[c], cells.theta[c]);
    cells.pressure[c] = p;
    cells.strainRate[c] = std::sqrt(sDotS);
    const double coefficient = model.viscousCoefficient(p, sDotS, cells.theta[c]);   // 2 eps_s mu_s
    cells.viscousCoefficient[c] = coefficient;
    Eigen::Map<RowMat3>(&cells.viscousStress[9 * c]) = coefficient * s;
  }
}

}  // namespace cpm
