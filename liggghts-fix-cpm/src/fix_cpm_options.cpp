/* ----------------------------------------------------------------------
   CFD-CPM: keyword/value parsing for `fix cpm` (see fix_cpm_options.h).
------------------------------------------------------------------------- */
#include "fix_cpm_options.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>

#include "cpm/collision.hpp"
#include "cpm/dissipation.hpp"
#include "cpm/number_text.hpp"
#include "cpm/stress.hpp"
#include "cpm/surface_walls.hpp"
#include "cpm/walls.hpp"

namespace cfdcpm {

namespace {

using Args = std::vector<std::string>;

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument("fix cpm: " + msg); }

using cpm::numberText;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Cursor over the argument list that knows which keyword it is reading.
class ArgReader {
 public:
  ArgReader(const Args& args, std::size_t& pos, std::string keyword)
      : args_(args), pos_(pos), keyword_(std::move(keyword)) {}

  const std::string& next(const char* what) {
    if (pos_ >= args_.size())
      fail("keyword '" + keyword_ + "' is missing its value (" + what + ")");
    return args_[pos_++];
  }

  double number(const char* what) {
    const std::string& s = next(what);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail("keyword '" + keyword_ + "' expects a number for " + what + ", got '" + s + "'");
    return v;
  }

  double numberIn(const char* what, double lo, double hi, bool loOpen, bool hiOpen) {
    const double v = number(what);
    const bool ok = (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    if (!ok)
      fail("keyword '" + keyword_ + "': " + what + " = " + numberText(v) + " is outside " + (loOpen ? "(" : "[") +
           numberText(lo) + ", " + (hi == HUGE_VAL ? std::string("inf") : numberText(hi)) + (hiOpen ? ")" : "]"));
    return v;
  }

  double positive(const char* what) { return numberIn(what, 0.0, HUGE_VAL, true, true); }

  int positiveInt(const char* what) {
    const std::string& s = next(what);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
      fail("keyword '" + keyword_ + "' expects an integer for " + what + ", got '" + s + "'");
    if (v <= 0 || v > 1000000)
      fail("keyword '" + keyword_ + "': " + what + " must be a positive cell count, got " + s);
    return static_cast<int>(v);
  }

  const std::string& choice(const char* what, const std::vector<std::string>& valid) {
    const std::string& s = next(what);
    for (const auto& v : valid)
      if (s == v) return s;
    fail("keyword '" + keyword_ + "': unknown " + what + " '" + s + "' (valid: " + joined(valid) + ")");
  }

  bool peekIs(const std::string& word) const { return pos_ < args_.size() && args_[pos_] == word; }
  void skip() { ++pos_; }

 private:
  const Args& args_;
  std::size_t& pos_;
  std::string keyword_;
};

using Handler = std::function<void(ArgReader&, FixCpmOptions&)>;

const std::map<std::string, Handler>& handlers() {
  static const std::map<std::string, Handler> table = {
      {"cells",
       [](ArgReader& r, FixCpmOptions& o) {
         o.cells[0] = r.positiveInt("nx");
         o.cells[1] = r.positiveInt("ny");
         o.cells[2] = r.positiveInt("nz");
       }},
      {"mesh", [](ArgReader& r, FixCpmOptions& o) { o.meshPath = r.next("the OpenFOAM polyMesh folder"); }},
      {"surface",
       [](ArgReader& r, FixCpmOptions& o) {
         SurfaceOption s;
         if (r.choice("kind of surface", {"primitive", "stl"}) == "stl") {
           s.type = "stl";
           s.file = r.next("the STL file");
           o.surfaces.push_back(s);
           return;
         }
         s.type = r.choice("primitive", cpm::primitiveWallNames());
         const bool cylinder = s.type.find("cylinder") != std::string::npos;
         if (cylinder) {
           s.values.push_back(r.positive("the cylinder's radius"));
           s.values.push_back(r.number("the axis' first coordinate"));
           s.values.push_back(r.number("the axis' second coordinate"));
         } else {
           s.values.push_back(r.number("the plane's coordinate"));
         }
         o.surfaces.push_back(s);
       }},
      {"bounds",
       [](ArgReader& r, FixCpmOptions& o) {
         if (r.peekIs("box")) {
           r.skip();
           o.boundsFromBox = true;
           return;
         }
         static const char* names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
         for (int i = 0; i < 6; ++i) o.bounds[i] = r.number(names[i]);
         for (int d = 0; d < 3; ++d)
           if (!(o.bounds[2 * d + 1] > o.bounds[2 * d]))
             fail(std::string("keyword 'bounds': ") + names[2 * d + 1] + " must be larger than " + names[2 * d]);
         o.boundsFromBox = false;
       }},
      {"stress", [](ArgReader& r, FixCpmOptions& o) { o.stressModel = r.choice("stress model", cpm::stressModelNames()); }},
      {"eps_max", [](ArgReader& r, FixCpmOptions& o) { o.epsMax = r.numberIn("eps_max", 0.0, 1.0, true, true); }},
      {"delta", [](ArgReader& r, FixCpmOptions& o) { o.delta = r.numberIn("delta", 0.0, 1.0, true, true); }},
      {"hc_pstar", [](ArgReader& r, FixCpmOptions& o) { o.hcPressure = r.positive("P* [Pa]"); }},
      {"hc_beta", [](ArgReader& r, FixCpmOptions& o) { o.hcExponent = r.positive("beta"); }},
      {"ss_fr", [](ArgReader& r, FixCpmOptions& o) { o.ssFr = r.positive("Fr [N/m^2]"); }},
      {"ss_r", [](ArgReader& r, FixCpmOptions& o) { o.ssR = r.positive("r"); }},
      {"ss_s", [](ArgReader& r, FixCpmOptions& o) { o.ssS = r.positive("s"); }},
      {"ss_eps_min", [](ArgReader& r, FixCpmOptions& o) { o.ssEpsMin = r.numberIn("eps_min", 0.0, 1.0, false, true); }},
      {"ss_phi", [](ArgReader& r, FixCpmOptions& o) { o.ssPhiDeg = r.numberIn("phi [deg]", 0.0, 90.0, false, true); }},
      {"restitution", [](ArgReader& r, FixCpmOptions& o) { o.restitution = r.numberIn("e", 0.0, 1.0, false, false); }},
      {"limiter", [](ArgReader& r, FixCpmOptions& o) { o.limiter = r.choice("limiter", cpm::limiterNames()); }},
      {"minmod", [](ArgReader& r, FixCpmOptions& o) { o.minMod = r.choice("minmod", cpm::minModNames()); }},
      {"viscous_cap", [](ArgReader& r, FixCpmOptions& o) { o.viscousCap = r.number("D (0: no cap)"); }},
      {"viscous_limit",
       [](ArgReader& r, FixCpmOptions& o) { o.viscousStickLimit = r.choice("viscous limit", {"stick", "none"}) == "stick"; }},
      {"viscous_wall",
       [](ArgReader& r, FixCpmOptions& o) {
         o.viscousWallAdjacent = r.choice("viscous wall stress", {"zero", "adjacent"}) == "adjacent";
       }},
      {"position_update",
       [](ArgReader& r, FixCpmOptions& o) {
         o.correctedPositionUpdate = r.choice("position update", {"corrected", "verlet"}) == "corrected";
       }},
      {"statistics_velocity",
       [](ArgReader& r, FixCpmOptions& o) {
         o.statisticsFromFullStep = r.choice("statistics velocity", {"full", "half"}) == "full";
       }},
      {"correction",
       [](ArgReader& r, FixCpmOptions& o) {
         o.correction = r.choice("correction", {"both", "pressure", "viscous", "none"});
       }},
      {"wall",
       [](ArgReader& r, FixCpmOptions& o) {
         static const std::vector<std::string> faces = {"all", "xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
         const std::string& face = r.choice("wall", faces);
         WallOptions w;
         w.restitution = r.numberIn("e_w", 0.0, 1.0, false, false);
         w.friction = r.numberIn("mu_w", 0.0, HUGE_VAL, false, true);
         w.tangentialRestitution = r.numberIn("beta0", 0.0, 1.0, false, false);
         if (face == "all") {
           o.walls.fill(w);
         } else {
           for (int f = 0; f < NUM_WALL_FACES; ++f)
             if (faces[f + 1] == face) o.walls[f] = w;
         }
       }},
      {"relative_velocity",
       [](ArgReader& r, FixCpmOptions& o) { o.relativeVelocity = r.choice("reference", cpm::relativeReferenceNames()); }},
      {"wall_friction",
       [](ArgReader& r, FixCpmOptions& o) { o.wallFriction = r.choice("wall friction", cpm::wallFrictionNames()); }},
      {"wall_fraction",
       [](ArgReader& r, FixCpmOptions& o) { o.wallFraction = r.choice("wall-cell solids fraction", {"fold", "reachable"}); }},
      {"wall_gradient",
       [](ArgReader& r, FixCpmOptions& o) { o.wallGradient = r.choice("wall gradient", cpm::wallGradientNames()); }},
      {"packing",
       [](ArgReader& r, FixCpmOptions& o) { o.packing = r.choice("packing correction", cpm::packingCorrectionNames()); }},
      {"dissipation",
       [](ArgReader& r, FixCpmOptions& o) { o.dissipation = r.choice("dissipation", cpm::dissipationNames()); }},
      {"dissipation_reference",
       [](ArgReader& r, FixCpmOptions& o) {
         o.fluctuationReference = r.choice("fluctuation reference", cpm::fluctuationReferenceNames());
       }},
      {"collisional_pressure",
       [](ArgReader& r, FixCpmOptions& o) {
         o.collisionalPressure = r.choice("collisional pressure", cpm::collisionalPressureNames());
       }},
      {"collisional_viscosity",
       [](ArgReader& r, FixCpmOptions& o) {
         o.collisionalViscosity = r.choice("collisional viscosity", cpm::collisionalViscosityNames());
       }},
      {"g0",
       [](ArgReader& r, FixCpmOptions& o) {
         o.radialDistribution = r.choice("radial distribution", cpm::radialDistributionNames());
       }},
      {"g0_stress",
       [](ArgReader& r, FixCpmOptions& o) {
         o.radialDistributionStress = r.choice("radial distribution", cpm::radialDistributionNames());
       }},
      {"g0_stress_max",
       [](ArgReader& r, FixCpmOptions& o) { o.g0StressMax = r.numberIn("g0 (largest)", 1.0, HUGE_VAL, false, true); }},
      {"friction", [](ArgReader& r, FixCpmOptions& o) { o.friction = r.numberIn("mu", 0.0, HUGE_VAL, false, true); }},
      {"friction_law",
       [](ArgReader& r, FixCpmOptions& o) { o.frictionLaw = r.choice("friction law", cpm::frictionLawNames()); }},
      {"restitution_eff",
       [](ArgReader& r, FixCpmOptions& o) { o.restitutionEff = r.numberIn("e_eff", 0.0, 1.0, false, false); }},
      {"gas", [](ArgReader& r, FixCpmOptions& o) { o.coupled = r.choice("gas mode", {"none", "coupled"}) == "coupled"; }},
      {"vtk",
       [](ArgReader& r, FixCpmOptions& o) {
         const std::string& every = r.next("N (steps between files, 0 = off)");
         char* end = nullptr;
         errno = 0;
         const long n = std::strtol(every.c_str(), &end, 10);
         errno = 0;
         if (every.empty() || *end != '\0' || n < 0 || errno == ERANGE || n > INT_MAX)
           fail("keyword 'vtk' expects a step count N from 0 to " + std::to_string(INT_MAX) + ", got '" + every + "'");
         o.vtkEvery = static_cast<int>(n);
         o.vtkPrefix = r.next("file prefix");
       }},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& fixCpmKeywords() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& kv : handlers()) n.push_back(kv.first);
    return n;
  }();
  return names;
}

namespace {

// Keywords that set a part of the model only some choices have: given
// without it, they would do nothing, so they are a mistake to name
// (a typo, or a model switched without its parameters).
struct OwnedKeyword {
  const char* keyword;
  const char* needs;   // the selection, as the message says it
  std::function<bool(const FixCpmOptions&)> selected;
};

bool collisionalStress(const FixCpmOptions& o) {
  return o.collisionalPressure != "none" || o.collisionalViscosity != "none";
}

void checkKeywordsOfSelectedModels(const std::vector<std::string>& given, const FixCpmOptions& o) {
  const auto stress = [](const char* model) {
    return [model](const FixCpmOptions& opts) { return opts.stressModel == model; };
  };
  const auto intraCell = [](const FixCpmOptions& opts) { return opts.dissipation != "none" || collisionalStress(opts); };
  static const std::vector<OwnedKeyword> owned = {
      {"hc_pstar", "stress hc", stress("hc")},
      {"hc_beta", "stress hc", stress("hc")},
      {"ss_fr", "stress ss", stress("ss")},
      {"ss_r", "stress ss", stress("ss")},
      {"ss_s", "stress ss", stress("ss")},
      {"ss_eps_min", "stress ss", stress("ss")},
      {"ss_phi", "stress ss", stress("ss")},
      {"dissipation_reference", "dissipation collisional, or a collisional_pressure or collisional_viscosity",
       intraCell},
      {"friction", "dissipation collisional, or a collisional_pressure or collisional_viscosity", intraCell},
      {"friction_law", "dissipation collisional, or a collisional_pressure or collisional_viscosity", intraCell},
      {"restitution_eff", "dissipation collisional, or a collisional_pressure or collisional_viscosity", intraCell},
      {"g0", "dissipation collisional, or a collisional_pressure or collisional_viscosity", intraCell},
      {"g0_stress", "a collisional_pressure or collisional_viscosity other than none", collisionalStress},
      {"g0_stress_max", "a collisional_pressure or collisional_viscosity other than none", collisionalStress},
  };
  for (const OwnedKeyword& k : owned) {
    if (std::find(given.begin(), given.end(), k.keyword) == given.end() || k.selected(o)) continue;
    fail("keyword '" + std::string(k.keyword) + "' sets a part of the model that is not selected (it needs " +
         k.needs + "; here stress is '" + o.stressModel + "', dissipation '" + o.dissipation +
         "'): remove it, or select that part");
  }
}

}  // namespace

namespace {

// The checks of the model's keywords, whatever gives the cells.
FixCpmOptions checkedRest(const std::vector<std::string>& given, const FixCpmOptions& o) {
  checkKeywordsOfSelectedModels(given, o);
  if (o.stressModel == "ss" && !(o.ssEpsMin < o.epsMax))
    fail("ss_eps_min (" + numberText(o.ssEpsMin) + ") must be below eps_max (" + numberText(o.epsMax) + ")");
  return o;
}

}  // namespace

FixCpmOptions parseFixCpmOptions(const Args& args) {
  FixCpmOptions o;
  std::vector<std::string> given;
  std::size_t pos = 0;
  while (pos < args.size()) {
    const std::string keyword = args[pos++];
    const auto it = handlers().find(keyword);
    if (it == handlers().end())
      fail("unknown keyword '" + keyword + "' (valid: " + joined(fixCpmKeywords()) + ")");
    // 'wall' sets one face, or all: later ones refine earlier ones; each 'surface' adds one
    if (keyword != "wall" && keyword != "surface" && std::find(given.begin(), given.end(), keyword) != given.end())
      fail("keyword '" + keyword + "' is given twice: keep one");
    given.push_back(keyword);
    ArgReader reader(args, pos, keyword);
    it->second(reader, o);
  }
  const auto has = [&](const char* k) { return std::find(given.begin(), given.end(), k) != given.end(); };
  if (has("cells") && has("mesh"))
    fail("keywords 'cells' and 'mesh' both give the cells: keep one (cells nx ny nz for a uniform grid, mesh DIR for an "
         "OpenFOAM mesh)");
  if (!has("cells") && !has("mesh"))
    fail("missing required keyword 'cells nx ny nz' (or 'mesh DIR', an OpenFOAM polyMesh folder)");
  if (has("surface") && !has("mesh"))
    fail("keyword 'surface' gives the walls of a general mesh ('mesh DIR'); on the uniform grid the walls are its "
         "bounds (keyword 'wall')");
  if (has("mesh") && has("bounds"))
    fail("keyword 'bounds' sets the uniform grid's box; with 'mesh' the cells are the mesh's: remove it");
  if (has("mesh")) {
    for (int f = 1; f < NUM_WALL_FACES; ++f)
      if (o.walls[f].restitution != o.walls[XLO].restitution || o.walls[f].friction != o.walls[XLO].friction ||
          o.walls[f].tangentialRestitution != o.walls[XLO].tangentialRestitution)
        fail("keyword 'wall': with 'mesh' the walls are the surfaces, all with the same e_w mu_w beta0: give them "
             "as 'wall all E MU BETA0' (a box face such as xlo names no surface)");
    return checkedRest(given, o);
  }
  const double cells = double(o.cells[0]) * double(o.cells[1]) * double(o.cells[2]);
  if (cells > double(INT_MAX))
    fail("keyword 'cells': " + numberText(cells) + " cells is more than a grid can index (" + std::to_string(INT_MAX) +
         ")");
  return checkedRest(given, o);
}

}  // namespace cfdcpm
