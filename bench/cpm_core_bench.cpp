// cpm_core_bench: cost of one CPM particle step per particle, by phase.
//
// Spec section 10, Table 3: box 0.015 x 0.15 x 0.45 m on 3 x 15 x 45 cells,
// 24,750 particles, d = 2.5 mm, rho_p = 2526 kg/m^3. The particles fill the
// bottom third of the box, a packed bed (eps_s ~ 0.6), and settle under
// gravity for the warm-up steps before timing. Each repeat times `steps`
// steps phase by phase; the table gives the median over repeats.
//
// usage: cpm_core_bench [--particles N] [--steps S] [--repeats R] [--warmup W] [--stress ss|hc|lun]
//                       [--sorted yes|no] [--correction both|pressure|viscous|none] [--mesh uniform|general]
//                       (sorted:    particles in memory in cell order after the warm-up, default yes; correction: the
//                       parts of the collision update, as fix cpm's keyword; mesh: the Grid's Stepper, the fast
//                       path, or the general path's PolyStepper on the same cells as a PolyMesh, issue 29)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "cpm/cpm.hpp"

namespace {

struct Args {
  std::size_t particles = 24750;
  int steps = 20, repeats = 7, warmup = 100;
  std::string stress = "ss";
  bool sorted = true;
  std::string correction = "both";
  bool general = false;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--particles") a.particles = std::strtoul(value.c_str(), nullptr, 10);
    else if (key == "--steps") a.steps = std::atoi(value.c_str());
    else if (key == "--repeats") a.repeats = std::atoi(value.c_str());
    else if (key == "--warmup") a.warmup = std::atoi(value.c_str());
    else if (key == "--stress") a.stress = value;
    else if (key == "--sorted") a.sorted = value != "no";
    else if (key == "--correction") a.correction = value;
    else if (key == "--mesh" && (value == "uniform" || value == "general")) a.general = value == "general";
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return a;
}

struct Bed {
  std::vector<double> x, v, radius, mass;
  cpm::ParticleArrays view() {
    const std::size_t n = radius.size();
    return {{x.data(), n}, {v.data(), n}, {radius.data(), n}, {mass.data(), n}};
  }
};

Bed packedBed(const cpm::Grid& g, std::size_t n) {
  const double r = 1.25e-3, rho = 2526.0, height = g.hi(2) / 3.0;
  std::mt19937_64 rng(2020);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bed b;
  for (std::size_t i = 0; i < n; ++i) {
    b.x.push_back(r + u(rng) * (g.hi(0) - 2 * r));
    b.x.push_back(r + u(rng) * (g.hi(1) - 2 * r));
    b.x.push_back(r + u(rng) * (height - r));
    for (int a = 0; a < 3; ++a) b.v.push_back(0.0);
    b.radius.push_back(r);
    b.mass.push_back(rho * cpm::sphereVolume(r));
  }
  return b;
}

// Reorders the particles in memory by the cell that holds them, as
// LIGGGHTS' atom sort (keyed to the CPM cell size by fix cpm) keeps them.
void sortInMemory(const cpm::Grid& g, Bed& b) {
  const std::size_t n = b.radius.size();
  std::vector<std::size_t> order(n), cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
    cell[i] = g.cellOf(&b.x[3 * i]);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return cell[a] < cell[c]; });
  Bed s;
  for (std::size_t i : order) {
    for (int a = 0; a < 3; ++a) {
      s.x.push_back(b.x[3 * i + a]);
      s.v.push_back(b.v[3 * i + a]);
    }
    s.radius.push_back(b.radius[i]);
    s.mass.push_back(b.mass[i]);
  }
  b = s;
}

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

// The phases of one step, timed; the Grid's Stepper checks its walls in a
// phase of their own, the PolyStepper after the drift and in endStep (as
// fix cpm steps), so its walls are in the first and fourth phases.
constexpr int kPhases = 5;
template <class S>
cpm::StepReport timedStep(S& stepper, const cpm::ParticleArrays& p, const cpm::ParticleForcing& forcing,
                          double t[kPhases]) {
  cpm::StepReport last;
  const auto t0 = Clock::now();
  if constexpr (std::is_same_v<S, cpm::PolyStepper>)
    stepper.beginStep(p, forcing, true);
  else
    stepper.beginStep(p, forcing);
  stepper.kickBeforeStatistics(p, forcing);   // in the order the options set (stepper.hpp)
  const auto t1 = Clock::now();
  stepper.accumulate(p);
  const auto t2 = Clock::now();
  stepper.finalise();
  const auto t3 = Clock::now();
  stepper.kickAfterStatistics(p, forcing);
  if constexpr (std::is_same_v<S, cpm::PolyStepper>)
    last = stepper.endStep(p);
  else
    last = stepper.applyCollisions(p);
  const auto t4 = Clock::now();
  if constexpr (!std::is_same_v<S, cpm::PolyStepper>) last.wallCollisions = stepper.applyWalls(p);
  const auto t5 = Clock::now();
  t[0] += seconds(t0, t1);
  t[1] += seconds(t1, t2);
  t[2] += seconds(t2, t3);
  t[3] += seconds(t3, t4);
  t[4] += seconds(t4, t5);
  return last;
}

template <class S>
int run(const Args& args, const cpm::Grid& grid, const cpm::StepperOptions& options, S& stepper) {
  Bed bed = packedBed(grid, args.particles);
  cpm::ParticleForcing forcing;
  forcing.gravity = cpm::Vec3(0.0, 0.0, -9.81);
  for (int s = 0; s < args.warmup; ++s) stepper.step(bed.view(), forcing);
  if (args.sorted) sortInMemory(grid, bed);
  const cpm::ParticleArrays p = bed.view();

  // the second half kick is in the first phase with statistics_velocity full, in the fourth with half
  const char* names[] = {"verlet half kick + drift", "map + cell sums", "finalise: statistics, stress, faces",
                         "second kick + collision update", "walls"};
  std::vector<double> perPhase[kPhases], total;
  cpm::StepReport last;
  for (int r = 0; r < args.repeats; ++r) {
    double t[kPhases] = {0, 0, 0, 0, 0};
    for (int s = 0; s < args.steps; ++s) last = timedStep(stepper, p, forcing, t);
    const double scale = 1e9 / (static_cast<double>(args.steps) * args.particles);
    double sum = 0.0;
    for (int k = 0; k < kPhases; ++k) {
      perPhase[k].push_back(t[k] * scale);
      sum += t[k] * scale;
    }
    total.push_back(sum);
  }

  const auto& eps = stepper.cells().epsS;
  std::printf("cpm_core_bench: %zu particles, grid 3 x 15 x 45 (Table 3 box), stress %s, dt %g s, %s\n", args.particles,
              args.stress.c_str(), options.dt,
              args.general ? "general path (PolyStepper on the grid as a PolyMesh; walls in phases 1 and 4)"
                           : "uniform grid (Stepper)");
  std::printf("  %d warm-up steps, %d repeats x %d steps; median of repeats; %s in memory; max eps_s %.3f\n",
              args.warmup, args.repeats, args.steps, args.sorted ? "sorted by cell" : "random order", *std::max_element(eps.begin(), eps.end()));
  std::printf("  last step: %zu limited corrections, %zu wall collisions\n\n", last.limitedCorrections,
              last.wallCollisions);
  std::printf("  %-40s %18s\n", "phase", "ns/particle-step");
  for (int k = 0; k < kPhases; ++k) std::printf("  %-40s %18.1f\n", names[k], median(perPhase[k]));
  std::printf("  %-40s %18.1f\n", "full CPM step", median(total));
  const double simSecondPerWall = median(total) * 1e-9 * args.particles / options.dt;
  std::printf("\n  = %.2f s wall per simulated second (particle side only, 1 core)\n", simSecondPerWall);
  return 0;
}

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  const cpm::Grid grid({0.0, 0.0, 0.0}, {0.015, 0.15, 0.45}, {3, 15, 45});
  cpm::StepperOptions options;
  options.stressModel = args.stress;
  options.collision.pressurePart = args.correction == "both" || args.correction == "pressure";
  options.collision.viscousPart = args.correction == "both" || args.correction == "viscous";
  if (args.general) {
    const cpm::PolyMesh mesh(cpm::gridAsPolyMesh(grid));
    std::vector<cpm::SurfaceWall> planes;
    for (int a = 0; a < 3; ++a) {
      const std::string name = std::string(1, "xyz"[a]) + "plane";
      planes.push_back(cpm::primitiveWall(name, {grid.lo(a)}, true));
      planes.push_back(cpm::primitiveWall(name, {grid.hi(a)}, false));
    }
    cpm::PolyStepper stepper(mesh, planes, options);
    return run(args, grid, options, stepper);
  }
  cpm::Stepper stepper(grid, options, args.particles);
  return run(args, grid, options, stepper);
}
