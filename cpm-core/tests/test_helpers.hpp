// Shared fixtures for the cpm-core unit tests.
#pragma once

#include <random>
#include <vector>

#include "cpm/cpm.hpp"

namespace cpm::test {

// Table 3 box: depth 0.015 (x), width 0.15 (y), height 0.45 (z); 3 x 15 x 45 cells.
inline Grid table3Grid() { return Grid({0.0, 0.0, 0.0}, {0.015, 0.15, 0.45}, {3, 15, 45}); }

constexpr double kDiameter = 2.5e-3;    // Table 3
constexpr double kDensity = 2526.0;     // Table 3

// Owning SoA particle storage that hands out cpm::ParticleArrays views.
struct Particles {
  std::vector<double> x, v, radius, mass;
  explicit Particles(std::size_t n = 0) : x(3 * n, 0.0), v(3 * n, 0.0), radius(n, 0.5 * kDiameter), mass(n, 0.0) {
    for (auto& m : mass) m = kDensity * sphereVolume(0.5 * kDiameter);
  }
  std::size_t size() const { return radius.size(); }
  void add(const Vec3& r, const Vec3& u, double rad = 0.5 * kDiameter, double density = kDensity) {
    x.insert(x.end(), r.data(), r.data() + 3);
    v.insert(v.end(), u.data(), u.data() + 3);
    radius.push_back(rad);
    mass.push_back(density * sphereVolume(rad));
  }
  ParticleArrays view() {
    return {{x.data(), size()}, {v.data(), size()}, {radius.data(), size()}, {mass.data(), size()}};
  }
  Vec3 position(std::size_t i) const { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }
  Vec3 velocity(std::size_t i) const { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); }
};

// Uniform random point in [lo, hi] per axis.
inline Vec3 uniformPoint(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vec3(lo[0] + u(rng) * (hi[0] - lo[0]), lo[1] + u(rng) * (hi[1] - lo[1]), lo[2] + u(rng) * (hi[2] - lo[2]));
}

// Every phase of a step up to the collision update, without forces: the
// cell fields of the particles as they are (a test then calls
// applyCollisions and reads the velocity changes).
inline void stepUpToCollisions(Stepper& stepper, Particles& p) {
  const ParticleForcing none{};
  stepper.beginStep(p.view(), none);
  stepper.kickBeforeStatistics(p.view(), none);
  stepper.accumulate(p.view());
  stepper.finalise();
  stepper.kickAfterStatistics(p.view(), none);
}

inline Vec3 gridLo(const Grid& g) { return Vec3(g.lo(0), g.lo(1), g.lo(2)); }
inline Vec3 gridHi(const Grid& g) { return Vec3(g.hi(0), g.hi(1), g.hi(2)); }

}  // namespace cpm::test
