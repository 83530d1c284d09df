// Unit tests of the `fix cpm` argument parser (no LIGGGHTS needed).
#include "fix_cpm_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using cfdcpm::FixCpmOptions;
using cfdcpm::parseFixCpmOptions;

namespace {

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::string w;
  for (char c : line) {
    if (c == ' ') {
      if (!w.empty()) out.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) out.push_back(w);
  return out;
}

// The message of the invalid_argument thrown for `line`, or "" if none.
std::string errorOf(const std::string& line) {
  try {
    parseFixCpmOptions(words(line));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FixCpmOptions, DefaultsAreTable3) {
  const FixCpmOptions o = parseFixCpmOptions(words("cells 3 15 45"));
  EXPECT_EQ(o.cells[0], 3);
  EXPECT_EQ(o.cells[1], 15);
  EXPECT_EQ(o.cells[2], 45);
  EXPECT_TRUE(o.boundsFromBox);
  EXPECT_EQ(o.stressModel, "ss");
  EXPECT_DOUBLE_EQ(o.epsMax, 0.64);
  EXPECT_DOUBLE_EQ(o.hcPressure, 10.0);
  EXPECT_DOUBLE_EQ(o.hcExponent, 2.0);
  EXPECT_DOUBLE_EQ(o.ssFr, 0.05);
  EXPECT_DOUBLE_EQ(o.ssR, 2.0);
  EXPECT_DOUBLE_EQ(o.ssS, 3.0);
  EXPECT_DOUBLE_EQ(o.ssEpsMin, 0.5);
  EXPECT_DOUBLE_EQ(o.ssPhiDeg, 28.0);
  EXPECT_DOUBLE_EQ(o.restitution, 0.97);
  EXPECT_EQ(o.limiter, "absolute");
  EXPECT_TRUE(o.correctedPositionUpdate);
  // the defaults from before the model issue (docs/cpm-core.md choice 12)
  EXPECT_FALSE(o.statisticsFromFullStep);
  EXPECT_FALSE(o.viscousStickLimit);
  EXPECT_TRUE(o.viscousWallAdjacent);
  EXPECT_DOUBLE_EQ(o.viscousCap, 0.0025);
  EXPECT_FALSE(o.coupled);
  for (const auto& w : o.walls) {
    EXPECT_DOUBLE_EQ(w.restitution, 0.97);
    EXPECT_DOUBLE_EQ(w.friction, 0.35);
    EXPECT_DOUBLE_EQ(w.tangentialRestitution, 0.0);
  }
}

TEST(FixCpmOptions, ParsesEveryKeyword) {
  const FixCpmOptions o = parseFixCpmOptions(words(
      "cells 2 3 4 bounds 0 1 0 2 -1 3 stress hc eps_max 0.62 delta 1e-6 hc_pstar 20 hc_beta 3 "
      "restitution 0.9 limiter relative "
      "position_update verlet wall all 0.8 0.2 0.1 wall zlo 0.5 0.6 0.0 gas coupled vtk 100 out/cells "
      "statistics_velocity full viscous_limit stick viscous_wall zero viscous_cap 0"));
  EXPECT_TRUE(o.statisticsFromFullStep);
  EXPECT_TRUE(o.viscousStickLimit);
  EXPECT_FALSE(o.viscousWallAdjacent);
  EXPECT_DOUBLE_EQ(o.viscousCap, 0.0);
  EXPECT_FALSE(o.boundsFromBox);
  EXPECT_DOUBLE_EQ(o.bounds[4], -1.0);
  EXPECT_DOUBLE_EQ(o.bounds[5], 3.0);
  EXPECT_EQ(o.stressModel, "hc");
  EXPECT_DOUBLE_EQ(o.epsMax, 0.62);
  EXPECT_DOUBLE_EQ(o.delta, 1e-6);
  EXPECT_DOUBLE_EQ(o.hcPressure, 20.0);
  EXPECT_DOUBLE_EQ(o.hcExponent, 3.0);
  EXPECT_DOUBLE_EQ(o.restitution, 0.9);
  EXPECT_EQ(o.limiter, "relative");
  EXPECT_FALSE(o.correctedPositionUpdate);
  EXPECT_TRUE(o.coupled);
  EXPECT_EQ(o.vtkEvery, 100);
  EXPECT_EQ(o.vtkPrefix, "out/cells");
  EXPECT_DOUBLE_EQ(o.walls[cfdcpm::XLO].restitution, 0.8);
  EXPECT_DOUBLE_EQ(o.walls[cfdcpm::ZLO].restitution, 0.5);   // per-wall overrides "all"
  EXPECT_DOUBLE_EQ(o.walls[cfdcpm::ZLO].friction, 0.6);
  EXPECT_DOUBLE_EQ(o.walls[cfdcpm::ZHI].friction, 0.2);
}

// a model's own keywords are read with that model selected (alone they are refused)
TEST(FixCpmOptions, ParsesTheKeywordsOfTheSelectedModels) {
  const FixCpmOptions o = parseFixCpmOptions(
      words("cells 2 3 4 stress ss ss_fr 0.1 ss_r 2.5 ss_s 4 ss_eps_min 0.45 ss_phi 30 dissipation collisional "
            "friction 0.2 friction_law jenkins_zhang g0 lun dissipation_reference fit collisional_pressure kinetic "
            "g0_stress lun restitution_eff 0.8 wall all 0.9 0.3 0 wall zlo 0.5 0.6 0"));
  EXPECT_DOUBLE_EQ(o.ssFr, 0.1);
  EXPECT_DOUBLE_EQ(o.ssR, 2.5);
  EXPECT_DOUBLE_EQ(o.ssS, 4.0);
  EXPECT_DOUBLE_EQ(o.ssEpsMin, 0.45);
  EXPECT_DOUBLE_EQ(o.ssPhiDeg, 30.0);
  EXPECT_DOUBLE_EQ(o.friction, 0.2);
  EXPECT_EQ(o.frictionLaw, "jenkins_zhang");
  EXPECT_EQ(o.radialDistributionStress, "lun");
  EXPECT_DOUBLE_EQ(o.restitutionEff, 0.8);
  EXPECT_DOUBLE_EQ(o.walls[cfdcpm::ZLO].restitution, 0.5);
  // the collisional stress alone reads the intra-cell keywords too
  EXPECT_NO_THROW(parseFixCpmOptions(words("cells 2 3 4 collisional_viscosity kinetic friction 0.35 g0_stress lun")));
}

TEST(FixCpmOptions, ErrorsNameTheProblem) {
  struct Case { const char* line; const char* expected; };
  const Case cases[] = {
      {"", "missing required keyword 'cells"},
      {"cells 3 15", "keyword 'cells' is missing its value (nz)"},
      {"cells 3 0 45", "must be a positive cell count"},
      {"cells 3 -2 45", "must be a positive cell count"},
      {"cells 3 x 45", "expects an integer for ny, got 'x'"},
      {"cells 3 15 45 foo 1", "unknown keyword 'foo'"},
      {"cells 3 15 45 stress dem", "unknown stress model 'dem' (valid: ss, hc, lun)"},
      {"cells 3 15 45 eps_max 1.5", "eps_max = 1.5"},
      {"cells 3 15 45 eps_max nan", "expects a number for eps_max"},
      {"cells 3 15 45 restitution abc", "keyword 'restitution' expects a number"},
      {"cells 3 15 45 bounds 0 1 2 1 0 1", "yhi must be larger than ylo"},
      {"cells 3 15 45 limiter minmod", "unknown limiter 'minmod' (valid: absolute, relative, projected, approach)"},
      {"cells 3 15 45 wall top 0.9 0.3 0", "unknown wall 'top'"},
      {"cells 3 15 45 gas fluid", "unknown gas mode 'fluid' (valid: none, coupled)"},
      {"cells 3 15 45 ss_eps_min 0.7", "ss_eps_min (0.7) must be below eps_max (0.64)"},
      {"cells 3 15 45 vtk -1 out", "keyword 'vtk' expects a step count N from 0 to 2147483647, got '-1'"},
      {"cells 3 15 45 vtk 4294967297 out", "keyword 'vtk' expects a step count N from 0 to 2147483647"},
      {"cells 3 15 45 eps_max 1.0000001", "keyword 'eps_max': eps_max = 1.0000001 is outside (0, 1)"},
      {"cells 3 15 45 cells 3 15 40", "keyword 'cells' is given twice: keep one"},
      {"cells 3 15 45 stress hc stress ss", "keyword 'stress' is given twice"},
      {"cells 100000 100000 100000", "1e+15 cells is more than a grid can index"},
      {"cells 3 15 45 stress ss hc_pstar 1", "keyword 'hc_pstar' sets a part of the model that is not selected (it needs stress hc"},
      {"cells 3 15 45 stress hc ss_fr 0.1", "keyword 'ss_fr' sets a part of the model that is not selected (it needs stress ss"},
      {"cells 3 15 45 friction 0.35", "keyword 'friction' sets a part of the model that is not selected"},
      {"cells 3 15 45 dissipation none g0 lun", "keyword 'g0' sets a part of the model that is not selected"},
      {"cells 3 15 45 dissipation collisional g0_stress lun", "keyword 'g0_stress' sets a part of the model that is not selected"},
      {"cells 3 15 45 viscous_limit cap", "unknown viscous limit 'cap' (valid: stick, none)"},
      {"cells 3 15 45 viscous_wall slip", "unknown viscous wall stress 'slip' (valid: zero, adjacent)"},
      {"cells 3 15 45 statistics_velocity mid", "unknown statistics velocity 'mid' (valid: full, half)"},
      {"cells 3 15 45 wall_friction coulomb", "unknown wall friction 'coulomb' (valid: impulse, approach, continuum)"},
      {"cells 3 15 45 relative_velocity cell", "unknown reference 'cell' (valid: geometric, mass)"},
      {"cells 3 15 45 wall_fraction cut", "unknown wall-cell solids fraction 'cut' (valid: fold, reachable)"},
      {"cells 3 15 45 wall_gradient image", "unknown wall gradient 'image' (valid: zero, moment)"},
      {"cells 3 15 45 packing mppic", "unknown packing correction 'mppic' (valid: explicit, implicit)"},
      {"cells 3 15 45 dissipation haff", "unknown dissipation 'haff' (valid: none, collisional)"},
      {"cells 3 15 45 collisional_pressure lun", "unknown collisional pressure 'lun' (valid: none, kinetic, kinetic_force)"},
      {"cells 3 15 45 g0 ma_ahmadi", "unknown radial distribution 'ma_ahmadi' (valid: carnahan_starling, lun)"},
      {"cells 3 15 45 friction -0.1", "keyword 'friction': mu = -0.1 is outside [0, inf)"},
      {"cells 3 15 45 restitution_eff 1.2", "keyword 'restitution_eff': e_eff = 1.2 is outside [0, 1]"},
  };
  for (const Case& c : cases) {
    const std::string msg = errorOf(c.line);
    EXPECT_NE(msg.find(c.expected), std::string::npos)
        << "input: '" << c.line << "'\n got: '" << msg << "'\n want substring: '" << c.expected << "'";
    EXPECT_EQ(msg.rfind("fix cpm: ", 0), 0u) << msg;
  }
}

TEST(FixCpmOptions, UnknownKeywordListsValidOnes) {
  const std::string msg = errorOf("cells 1 1 1 bogus");
  for (const auto& k : cfdcpm::fixCpmKeywords()) EXPECT_NE(msg.find(k), std::string::npos) << k;
}

// doc/fix_cpm.txt's keyword table is the parser's: the same keywords, and
// each documented default, given explicitly, parses to the options that
// leaving the keyword out gives (issue 28, point 5).
namespace {

struct DocRow { std::string keyword, defaultText; };

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" ");
  const auto last = s.find_last_not_of(" ");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

std::string withoutBackticks(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), '`'), s.end());
  return s;
}

std::vector<DocRow> keywordTable() {
  std::ifstream doc(FIX_CPM_DOC);
  std::vector<DocRow> rows;
  std::string line;
  while (std::getline(doc, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream fields(line.substr(1));
    std::string cell;
    while (std::getline(fields, cell, '|')) cells.push_back(trimmed(cell));
    if (cells.size() < 4) continue;
    const std::string keyword = withoutBackticks(cells[0]);
    if (keyword.find(' ') != std::string::npos) continue;   // another table (the coupling's arrays)
    rows.push_back({keyword, withoutBackticks(cells[2])});
  }
  return rows;
}

// every field, so that a default that differs anywhere shows
std::string describe(const FixCpmOptions& o) {
  std::ostringstream s;
  s.precision(17);
  s << o.boundsFromBox << ' ' << o.stressModel << ' ' << o.epsMax << ' ' << o.delta << ' ' << o.hcPressure << ' '
    << o.hcExponent << ' ' << o.ssFr << ' ' << o.ssR << ' ' << o.ssS << ' ' << o.ssEpsMin << ' ' << o.ssPhiDeg << ' '
    << o.restitution << ' ' << o.limiter << ' ' << o.minMod << ' ' << o.viscousCap << ' ' << o.viscousStickLimit
    << ' ' << o.viscousWallAdjacent << ' ' << o.correctedPositionUpdate << ' ' << o.statisticsFromFullStep << ' '
    << o.correction << ' ' << o.relativeVelocity << ' ' << o.wallFriction << ' ' << o.wallFraction << ' '
    << o.wallGradient << ' ' << o.packing << ' ' << o.dissipation << ' ' << o.fluctuationReference << ' '
    << o.collisionalPressure << ' ' << o.collisionalViscosity << ' ' << o.radialDistribution << ' '
    << o.radialDistributionStress << ' ' << o.g0StressMax << ' ' << o.friction << ' ' << o.frictionLaw << ' ' << o.restitutionEff << ' '
    << o.coupled << ' ' << o.vtkEvery;
  for (const auto& w : o.walls) s << ' ' << w.restitution << ' ' << w.friction << ' ' << w.tangentialRestitution;
  return s.str();
}

}  // namespace

TEST(FixCpmDocPage, KeywordsAndDefaultsAreTheParsers) {
  const std::vector<DocRow> rows = keywordTable();
  ASSERT_GT(rows.size(), 30u) << "no keyword table read from " << FIX_CPM_DOC;
  std::vector<std::string> documented = {"cells"};   // in the Syntax line
  for (const DocRow& r : rows) documented.push_back(r.keyword);
  std::vector<std::string> parsed = cfdcpm::fixCpmKeywords();
  std::sort(documented.begin(), documented.end());
  std::sort(parsed.begin(), parsed.end());
  EXPECT_EQ(documented, parsed) << "doc/fix_cpm.txt's keyword table and parseFixCpmOptions differ";
  // the keywords of a part of the model need that part selected, in both lines
  const auto context = [](const std::string& keyword) -> std::string {
    if (keyword.rfind("hc_", 0) == 0) return " stress hc";
    if (keyword == "g0_stress" || keyword == "g0_stress_max") return " collisional_pressure kinetic";
    for (const char* k : {"dissipation_reference", "friction", "friction_law", "g0"})
      if (keyword == k) return " dissipation collisional";
    return "";
  };
  for (const DocRow& r : rows) {
    if (r.keyword == "restitution_eff" || r.keyword == "vtk") continue;   // "from friction_law", "off (0)"
    if (r.keyword == "mesh" || r.keyword == "surface") continue;           // no default: in place of 'cells' 
    const std::string base = "cells 2 2 2" + context(r.keyword);
    const std::string given = base + " " + r.keyword + " " + r.defaultText;
    FixCpmOptions withDefault, without;
    ASSERT_NO_THROW(withDefault = parseFixCpmOptions(words(given))) << "the documented default: '" << given << "'";
    without = parseFixCpmOptions(words(base));
    EXPECT_EQ(describe(withDefault), describe(without))
        << "keyword '" << r.keyword << "': the documented default '" << r.defaultText << "' is not the parser's";
  }
}

// Section 7d's keywords (docs/model.md): each one missing its value, of the
// wrong type or out of range, and given twice, gets a message that names it.
TEST(FixCpmOptions, TheIntraCellKeywordsRefuseBadValues) {
  struct Keyword { const char* name; const char* context; const char* good; const char* bad; const char* badText; };
  const Keyword keywords[] = {
      {"dissipation", "", "collisional", "haff", "unknown dissipation 'haff' (valid: none, collisional)"},
      {"dissipation_reference", " dissipation collisional", "fit", "mean",
       "unknown fluctuation reference 'mean' (valid: interpolated, fit)"},
      {"friction", " dissipation collisional", "0.35", "-1", "keyword 'friction': mu = -1 is outside [0, inf)"},
      {"friction_law", " dissipation collisional", "dem", "walton", "unknown friction law 'walton'"},
      {"restitution_eff", " dissipation collisional", "0.8", "1.5", "keyword 'restitution_eff': e_eff = 1.5 is outside [0, 1]"},
      {"g0", " dissipation collisional", "lun", "ma_ahmadi", "unknown radial distribution 'ma_ahmadi'"},
      {"g0_stress", " collisional_pressure kinetic", "lun", "torquato", "unknown radial distribution 'torquato'"},
      {"collisional_pressure", "", "kinetic", "lun", "unknown collisional pressure 'lun'"},
      {"collisional_viscosity", "", "kinetic", "lun", "unknown collisional viscosity 'lun' (valid: none, kinetic)"},
  };
  for (const Keyword& k : keywords) {
    const std::string base = std::string("cells 3 15 45") + k.context + " " + k.name;
    const std::string cases[4][2] = {
        {base, std::string("keyword '") + k.name + "' is missing its value"},
        {base + " " + k.bad, k.badText},
        {base + " 1e999", std::string(k.name) == "friction" || std::string(k.name) == "restitution_eff"
                              ? std::string("keyword '") + k.name + "' expects a number"
                              : std::string("keyword '") + k.name + "': unknown"},
        {base + " " + k.good + " " + k.name + " " + k.good, std::string("keyword '") + k.name + "' is given twice"},
    };
    EXPECT_NO_THROW(parseFixCpmOptions(words(base + " " + k.good))) << base << " " << k.good;
    for (const auto& c : cases) {
      const std::string msg = errorOf(c[0]);
      EXPECT_NE(msg.find(c[1]), std::string::npos) << "input: '" << c[0] << "'\n got: '" << msg << "'\n want: '" << c[1] << "'";
    }
  }
}

// Keyword 'mesh' (issue 29): the polyMesh folder in place of 'cells', the
// walls by 'surface' in LIGGGHTS' primitive terms, and what does not go with it.
TEST(FixCpmOptions, MeshAndSurfacesInPlaceOfCells) {
  const FixCpmOptions o = parseFixCpmOptions(
      words("mesh CFD/constant/polyMesh surface primitive zcylinder 0.01 0 0 surface primitive zplane 0 stress hc"));
  EXPECT_EQ(o.meshPath, "CFD/constant/polyMesh");
  ASSERT_EQ(o.surfaces.size(), 2u);
  EXPECT_EQ(o.surfaces[0].type, "zcylinder");
  EXPECT_EQ(o.surfaces[0].values, (std::vector<double>{0.01, 0.0, 0.0}));
  EXPECT_EQ(o.surfaces[1].type, "zplane");
  EXPECT_EQ(o.surfaces[1].values, (std::vector<double>{0.0}));
  EXPECT_EQ(o.stressModel, "hc");
  EXPECT_NE(errorOf("mesh M cells 2 2 2").find("'cells' and 'mesh' both give the cells"), std::string::npos);
  EXPECT_NE(errorOf("stress hc").find("missing required keyword 'cells nx ny nz' (or 'mesh DIR'"), std::string::npos);
  EXPECT_NE(errorOf("cells 2 2 2 surface primitive zplane 0").find("keyword 'surface' gives the walls of a general mesh"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M bounds 0 1 0 1 0 1").find("keyword 'bounds' sets the uniform grid's box"), std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive zcylinder -1 0 0").find("keyword 'surface': the cylinder's radius = -1"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive zplane").find("keyword 'surface' is missing its value (the plane's coordinate)"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M surface cad x.stl").find("unknown kind of surface 'cad' (valid: primitive, stl)"), std::string::npos);
  const FixCpmOptions stl = parseFixCpmOptions(words("mesh M surface stl ../DEM/walls.stl surface primitive zplane 0"));
  ASSERT_EQ(stl.surfaces.size(), 2u);
  EXPECT_EQ(stl.surfaces[0].type, "stl");
  EXPECT_EQ(stl.surfaces[0].file, "../DEM/walls.stl");
  EXPECT_NE(errorOf("mesh M surface stl").find("keyword 'surface' is missing its value (the STL file)"), std::string::npos);
  EXPECT_NE(errorOf("mesh").find("keyword 'mesh' is missing its value"), std::string::npos);
  EXPECT_NE(errorOf("mesh M wall zlo 0.9 0.3 0").find("with 'mesh' the walls are the surfaces"), std::string::npos);
  // given twice, wrong type, missing values
  EXPECT_NE(errorOf("mesh A mesh B").find("keyword 'mesh' is given twice"), std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive zcylinder abc 0 0").find("keyword 'surface' expects a number for the cylinder's radius, got 'abc'"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive zplane nan").find("keyword 'surface' expects a number for the plane's coordinate, got 'nan'"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive zcylinder 0.01 0").find("keyword 'surface' is missing its value (the axis' second coordinate)"),
            std::string::npos);
  EXPECT_NE(errorOf("mesh M surface").find("keyword 'surface' is missing its value (kind of surface)"), std::string::npos);
  EXPECT_NE(errorOf("mesh M surface primitive").find("keyword 'surface' is missing its value (primitive)"), std::string::npos);
  // each 'surface' adds one wall: twice is two walls
  EXPECT_EQ(parseFixCpmOptions(words("mesh M surface primitive zplane 0 surface primitive zplane 0")).surfaces.size(), 2u);
  EXPECT_EQ(errorOf("mesh M wall all 0.9 0.3 0"), "");
}
