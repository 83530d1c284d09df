// cpm-core: drag laws (docs/model.md section 3).
#include "cpm/drag.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cpm/mapping.hpp"
#include "names.hpp"

namespace cpm {

namespace {

// Section 3: Re = eps_f rho_f |u_f - u_s| d / mu_f
double reynolds(const DragInput& in) { return in.epsF * in.fluid.density * in.slip * in.diameter / in.fluid.viscosity; }

// Section 3, Ergun branch divided by eps_s:
// beta/eps_s = 150 eps_s mu_f / (eps_f d^2) + 1.75 rho_f |u_f - u_s| / d
double ergun(const DragInput& in) {
  const double epsS = 1.0 - in.epsF;
  const double d = in.diameter;
  return 150.0 * epsS * in.fluid.viscosity / (in.epsF * d * d) + 1.75 * in.fluid.density * in.slip / d;
}

// Section 3, Wen-Yu branch divided by eps_s:
// beta/eps_s = 0.75 Cd eps_f rho_f |u_f - u_s| eps_f^-2.65 / d, with Cd |u| written so Re -> 0 stays finite:
// Cd |u| = 24 mu_f / (eps_f rho_f d) (1 + 0.15 Re^0.687) for Re < Re_switch, else 0.44 |u|.
double wenYu(const DragInput& in, double reSwitch) {
  const double re = reynolds(in);
  const double cdTimesSlip = re < reSwitch
                                 ? 24.0 * in.fluid.viscosity / (in.epsF * in.fluid.density * in.diameter) *
                                       (1.0 + 0.15 * std::pow(re, 0.687))
                                 : 0.44 * in.slip;
  return 0.75 * cdTimesSlip * in.fluid.density * std::pow(in.epsF, -1.65) / in.diameter;
}

class Gidaspow final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "gidaspow"; }
  double perParticleVolume(const DragInput& in) const override {   // section 3, Gidaspow (1994)
    return in.epsF < p_.gidaspowSwitch ? ergun(in) : wenYu(in, p_.wenYuReSwitch);
  }
};

class WenYu final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "wenyu"; }
  double perParticleVolume(const DragInput& in) const override { return wenYu(in, p_.wenYuReSwitch); }
};

class Ergun final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "ergun"; }
  double perParticleVolume(const DragInput& in) const override { return ergun(in); }
};

// Di Felice (1994): f = (pi/8) Cd rho_f d^2 eps_f^(2 - chi) |u| u,
// Cd = (0.63 + 4.8 / sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2);
// so beta/eps_s = f / (V |u|) = 0.75 Cd rho_f |u| eps_f^(2 - chi) / d.
class DiFelice final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "difelice"; }
  double perParticleVolume(const DragInput& in) const override {
    const double re = reynolds(in);
    const double logRe = std::log10(std::max(re, 1e-300));
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * (1.5 - logRe) * (1.5 - logRe));
    // Cd |u| = (0.63 sqrt|u| + 4.8 sqrt(|u| / Re))^2 with |u| / Re = mu_f / (eps_f rho_f d)
    const double root = 0.63 * std::sqrt(in.slip) +
                        4.8 * std::sqrt(in.fluid.viscosity / (in.epsF * in.fluid.density * in.diameter));
    return 0.75 * root * root * in.fluid.density * std::pow(in.epsF, 2.0 - chi) / in.diameter;
  }
};

// Koch & Hill (2001), as in CFDEM (Re on the diameter, hence 0.5 F3 Re), phi = eps_s:
// beta/eps_s = 18 mu_f eps_f^2 (F0 + 0.5 F3 Re) / d^2,
// F0 = (1 + 3 sqrt(phi/2) + 135/64 phi ln phi + 16.14 phi) / (1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3), phi < 0.4
//    = 10 phi / eps_f^3,                                                                                 phi >= 0.4
// F3 = 0.0673 + 0.212 phi + 0.0232 / eps_f^5.
class KochHill final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "kochhill"; }
  double perParticleVolume(const DragInput& in) const override {
    const double phi = 1.0 - in.epsF, epsF = in.epsF, d = in.diameter;
    const double phiLnPhi = phi > 0.0 ? phi * std::log(phi) : 0.0;
    const double f0 = phi < 0.4 ? (1.0 + 3.0 * std::sqrt(phi / 2.0) + 135.0 / 64.0 * phiLnPhi + 16.14 * phi) /
                                      (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi)
                                : 10.0 * phi / (epsF * epsF * epsF);
    const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(epsF, 5);
    return 18.0 * in.fluid.viscosity * epsF * epsF * (f0 + 0.5 * f3 * reynolds(in)) / (d * d);
  }
};

// Beetstra, van der Hoef & Kuipers (2007), eq. 16, phi = eps_s:
// beta/eps_s = 18 mu_f eps_f F / d^2,
// F = 10 phi / eps_f^2 + eps_f^2 (1 + 1.5 sqrt(phi))
//   + 0.413 Re / (24 eps_f^2) (1/eps_f + 3 eps_f phi + 8.4 Re^-0.343) / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)).
class Beetstra final : public DragLaw {
 public:
  using DragLaw::DragLaw;
  const char* name() const override { return "beetstra"; }
  double perParticleVolume(const DragInput& in) const override {
    const double phi = 1.0 - in.epsF, epsF = in.epsF, d = in.diameter;
    const double re = reynolds(in);
    double f = 10.0 * phi / (epsF * epsF) + epsF * epsF * (1.0 + 1.5 * std::sqrt(phi));
    if (re > 0.0)
      f += 0.413 * re / (24.0 * epsF * epsF) * (1.0 / epsF + 3.0 * epsF * phi + 8.4 * std::pow(re, -0.343)) /
           (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi)));
    return 18.0 * in.fluid.viscosity * epsF * f / (d * d);
  }
};

}  // namespace

double DragLaw::betaOverEpsS(DragInput in) const {
  in.epsF = std::clamp(in.epsF, p_.minVoidFraction, 1.0);   // [choice] clamp, see DragParameters
  in.slip = std::abs(in.slip);
  return perParticleVolume(in);
}

double DragLaw::beta(const DragInput& in) const {
  const double epsF = std::clamp(in.epsF, p_.minVoidFraction, 1.0);
  return (1.0 - epsF) * betaOverEpsS(in);
}

double DragLaw::particleCoefficient(double particleVolume, const DragInput& in) const {
  return particleVolume * betaOverEpsS(in);   // section 3: K_i = V_i beta / eps_s
}

double wenYuDragCoefficient(double re, double reSwitch) {
  if (!(re > 0.0)) return std::numeric_limits<double>::infinity();
  return re < reSwitch ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44;   // section 3
}

const std::vector<std::string>& dragLawNames() {
  static const std::vector<std::string> names = {"gidaspow", "wenyu", "ergun", "difelice", "kochhill", "beetstra"};
  return names;
}

std::unique_ptr<DragLaw> makeDragLaw(const std::string& name, const DragParameters& p) {
  std::string key = detail::lowercase(name);
  key.erase(std::remove_if(key.begin(), key.end(), [](char ch) { return ch == '-' || ch == '_'; }), key.end());
  if (key == "gidaspow") return std::make_unique<Gidaspow>(p);
  if (key == "wenyu") return std::make_unique<WenYu>(p);
  if (key == "ergun") return std::make_unique<Ergun>(p);
  if (key == "difelice") return std::make_unique<DiFelice>(p);
  if (key == "kochhill") return std::make_unique<KochHill>(p);
  if (key == "beetstra") return std::make_unique<Beetstra>(p);
  throw detail::unknownName("drag law", name, dragLawNames());
}

void computeDragCoefficients(const DragLaw& law, const FluidProperties& fluid, ConstScalarView epsF,
                             ConstVec3View fluidVelocity, ConstVec3View particleVelocity, ConstScalarView radius,
                             ScalarView dragCoefficient) {
  for (std::size_t i = 0; i < radius.n; ++i) {
    const DragInput in{epsF[i], (fluidVelocity.get(i) - particleVelocity.get(i)).norm(), 2.0 * radius[i], fluid};
    dragCoefficient[i] = law.particleCoefficient(sphereVolume(radius[i]), in);   // section 3
  }
}

}  // namespace cpm
