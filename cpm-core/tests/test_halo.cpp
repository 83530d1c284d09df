// Ranks' windows and halos (cpm/halo.hpp, docs/parallel.md): the bookkeeping,
// and a step on four windows, with their halo sums exchanged by hand, that
// gives the whole grid's step.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "cpm/halo.hpp"
#include "test_helpers.hpp"

namespace cpm {
namespace {

Grid boxGrid() { return Grid({0.0, 0.0, 0.0}, {0.03, 0.025, 0.04}, {6, 5, 8}); }

SubDomain sub(const Vec3& lo, const Vec3& hi, const Grid& g) {
  SubDomain s;
  for (int a = 0; a < 3; ++a) {
    s.lo[a] = lo[a];
    s.hi[a] = hi[a];
    s.lowEnd[a] = lo[a] == g.lo(a);
    s.highEnd[a] = hi[a] == g.hi(a);
  }
  return s;
}

// Four sub-domains: x cut at 0.013 (between cell faces), z at 0.02 (a face).
std::vector<SubDomain> fourSubDomains(const Grid& g) {
  std::vector<SubDomain> subs;
  for (double zlo : {0.0, 0.02})
    for (double xlo : {0.0, 0.013}) {
      const Vec3 lo(xlo, 0.0, zlo), hi(xlo == 0.0 ? 0.013 : 0.03, 0.025, zlo == 0.0 ? 0.02 : 0.04);
      subs.push_back(sub(lo, hi, g));
    }
  return subs;
}

TEST(Halo, OwnedCellsPartitionTheGridByCellCentre) {
  const Grid g = boxGrid();
  std::vector<CellBox> owned;
  for (const SubDomain& s : fourSubDomains(g)) owned.push_back(ownedCells(g, s));
  EXPECT_TRUE(partitionsGrid(g, owned));
  // x cut at 0.013: centres 0.0025, 0.0075, 0.0125 below it, 0.0175 above
  EXPECT_EQ(owned[0].hi[0], 3);
  EXPECT_EQ(owned[1].lo[0], 3);
  EXPECT_EQ(owned[2].lo[2], 4);   // z cut on the face between layers 3 and 4
  owned[3].lo[0] = 2;             // an overlap
  EXPECT_FALSE(partitionsGrid(g, owned));
}

TEST(Halo, WindowHoldsTheOverlappedCellsAndTheLayersClipped) {
  const Grid g = boxGrid();
  const SubDomain s = fourSubDomains(g)[1];    // x in [0.013, 0.03], z in [0, 0.02]
  const CellBox w = windowCells(g, s, 2);
  EXPECT_EQ(w.lo[0], 0);   // cell 2 holds x = 0.013: 2 - 2
  EXPECT_EQ(w.hi[0], 6);
  EXPECT_EQ(w.lo[2], 0);
  EXPECT_EQ(w.hi[2], 7);   // cell 4 holds z = 0.02 (its low face): 4 + 1 + 2
  const double lo[3] = {0.014, 0.001, 0.001}, hi[3] = {0.029, 0.024, 0.019};
  EXPECT_EQ(layersOutside(g, windowCells(g, s, 0), lo, hi), 0);
  const double far[3] = {0.003, 0.001, 0.001};   // cell 0: two layers below cell 2
  EXPECT_EQ(layersOutside(g, windowCells(g, s, 0), far, hi), 2);
  EXPECT_EQ(layersPastSubDomain(g, windowCells(g, s, 0), far, 1), 2);
  EXPECT_EQ(layersPastSubDomain(g, windowCells(g, s, 0), lo, 1), 0);
  EXPECT_EQ(layersPastSubDomain(g, windowCells(g, s, 0), nullptr, 0), 0);   // no atoms
}

TEST(Halo, MarginGrowsAtOnceAndShrinksAfterPatience) {
  MarginPolicy policy;
  policy.patience = 3;
  EXPECT_EQ(policy.next(1, 0, false), 0);   // holds (the margin is at least 1)
  EXPECT_EQ(policy.next(1, 1, true), 1);    // a sub-domain changed: re-plan, same margin
  EXPECT_EQ(policy.next(1, 3, false), 3);   // an atom 3 layers out: grow at once
  EXPECT_EQ(policy.next(3, 3, false), 0);
  EXPECT_EQ(policy.next(3, 2, false), 0);   // less needed: wait ...
  EXPECT_EQ(policy.next(3, 1, false), 0);
  EXPECT_EQ(policy.next(3, 0, false), 2);   // ... then the widest of the quiet calls
  EXPECT_EQ(policy.next(2, 1, false), 0);
  EXPECT_EQ(policy.next(2, 2, false), 0);   // needed again: the count starts over
  EXPECT_EQ(policy.next(2, 1, false), 0);
  EXPECT_EQ(policy.next(2, 1, false), 0);
  EXPECT_EQ(policy.next(2, 1, false), 1);
}

TEST(Halo, LinksPairTheSameCellsInTheSameOrderOnBothSides) {
  const Grid g = boxGrid();
  std::vector<CellBox> owned, windows;
  for (const SubDomain& s : fourSubDomains(g)) {
    owned.push_back(ownedCells(g, s));
    windows.push_back(windowCells(g, s, 1));
  }
  const auto globalOf = [&](int r, std::uint32_t w) {
    const Grid win = g.window(windows[r]);
    const auto ijk = win.ijk(w);
    return g.index(ijk[0] + windows[r].lo[0], ijk[1] + windows[r].lo[1], ijk[2] + windows[r].lo[2]);
  };
  std::size_t haloCells = 0;
  for (int me = 0; me < 4; ++me) {
    for (const HaloLink& link : haloLinks(me, owned, windows)) {
      // the peer's link to me
      const auto theirs = haloLinks(link.rank, owned, windows);
      const HaloLink* back = nullptr;
      for (const HaloLink& l : theirs)
        if (l.rank == me) back = &l;
      ASSERT_NE(back, nullptr);
      ASSERT_EQ(link.owned.size(), back->halo.size());
      ASSERT_EQ(link.halo.size(), back->owned.size());
      for (std::size_t k = 0; k < link.owned.size(); ++k)
        EXPECT_EQ(globalOf(me, link.owned[k]), globalOf(link.rank, back->halo[k]));
      haloCells += link.halo.size();
    }
  }
  std::size_t windowTotal = 0, ownedTotal = 0;
  for (int r = 0; r < 4; ++r) {
    windowTotal += windows[r].numCells();
    ownedTotal += owned[r].numCells();
  }
  EXPECT_EQ(windowTotal, ownedTotal + haloCells);   // every window cell is owned or a halo copy
}

TEST(Halo, WindowGridComputesTheWholeGridsStencilsBitForBit) {
  const Grid g = boxGrid();
  CellBox box;
  box.lo = {2, 1, 3};
  box.hi = {5, 4, 7};
  const Grid w = g.window(box);
  std::mt19937_64 rng(5);
  for (int n = 0; n < 1000; ++n) {
    const Vec3 p = test::uniformPoint(rng, Vec3(0.0101, 0.0051, 0.0151), Vec3(0.0249, 0.0199, 0.0349));
    const ParticleStencil a = computeStencil(g, p.data()), b = computeStencil(w, p.data());
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(a.axis[d].wHi, b.axis[d].wHi);
      EXPECT_EQ(a.axis[d].frac, b.axis[d].frac);
      EXPECT_EQ(a.axis[d].cell, b.axis[d].cell + box.lo[d]);
      EXPECT_EQ(g.cellCentreCoordinate(d, a.axis[d].cell), w.cellCentreCoordinate(d, b.axis[d].cell));
    }
  }
}

// One step of a sheared dense bed on the whole grid, and on four ranks'
// windows whose particles' home cells reach the windows' inner layers:
// the same particle velocities and positions and owned cell fields.
TEST(Halo, FourWindowsWithExchangedSumsGiveTheWholeGridsStep) {
  const Grid g = boxGrid();
  std::mt19937_64 rng(11);
  test::Particles all;
  for (int n = 0; n < 1500; ++n) {
    const Vec3 r = test::uniformPoint(rng, test::gridLo(g) + Vec3::Constant(1.3e-3), test::gridHi(g) - Vec3::Constant(1.3e-3));
    std::normal_distribution<double> noise(0.0, 0.05);
    all.add(r, Vec3(20.0 * (r[2] - 0.02) + noise(rng), noise(rng), noise(rng)));
  }
  StepperOptions options;
  options.collision.viscousLimit = ViscousLimit::Stick;   // reads the neighbours' U_s too
  const test::Particles initial = all;
  Stepper whole(g, options);
  const ParticleForcing none;
  whole.accumulate(all.view());
  whole.finalise();
  whole.finishVerlet(all.view(), none);
  whole.applyCollisions(all.view(), true);

  const std::vector<SubDomain> subs = fourSubDomains(g);
  std::vector<CellBox> owned(4), windows(4);
  std::vector<test::Particles> mine(4);
  std::vector<std::vector<std::size_t>> ids(4);
  for (int r = 0; r < 4; ++r) {
    owned[r] = ownedCells(g, subs[r]);
    for (int a = 0; a < 3; ++a) {   // the owned cells and the reach, no margin: the tightest window
      windows[r].lo[a] = std::max(owned[r].lo[a] - kStepperReach, 0);
      windows[r].hi[a] = std::min(owned[r].hi[a] + kStepperReach, g.cells(a));
    }
  }
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const auto ijk = g.ijk(g.cellOf(initial.x.data() + 3 * i));
    for (int r = 0; r < 4; ++r)
      if (owned[r].contains(ijk[0], ijk[1], ijk[2])) {
        mine[r].add(initial.position(i), initial.velocity(i));
        ids[r].push_back(i);
      }
  }
  std::vector<std::unique_ptr<Stepper>> steppers;
  for (int r = 0; r < 4; ++r) {
    StepperOptions o = options;
    for (int a = 0; a < 3; ++a) {
      o.walls[2 * a].enabled = windows[r].lo[a] == 0;
      o.walls[2 * a + 1].enabled = windows[r].hi[a] == g.cells(a);
    }
    steppers.push_back(std::make_unique<Stepper>(g.window(windows[r]), o));
    CellBox counted;
    for (int a = 0; a < 3; ++a) {
      counted.lo[a] = owned[r].lo[a] - windows[r].lo[a];
      counted.hi[a] = owned[r].hi[a] - windows[r].lo[a];
    }
    steppers[r]->setCountedCells(counted);
    steppers[r]->accumulate(mine[r].view());
  }
  // the exchange, by hand: every window's sums into the whole grid, rank by rank, and back
  std::vector<double> total(kCellSumStride * g.numCells(), 0.0);
  const auto forEachWindowCell = [&](int r, auto&& f) {
    const Grid w = g.window(windows[r]);
    for (std::size_t c = 0; c < w.numCells(); ++c) {
      const auto ijk = w.ijk(c);
      f(c, g.index(ijk[0] + windows[r].lo[0], ijk[1] + windows[r].lo[1], ijk[2] + windows[r].lo[2]));
    }
  };
  for (int r = 0; r < 4; ++r)
    forEachWindowCell(r, [&](std::size_t c, std::size_t global) {
      for (int k = 0; k < kCellSumStride; ++k) total[kCellSumStride * global + k] += steppers[r]->cellSums()[kCellSumStride * c + k];
    });
  std::size_t capped = 0;
  for (int r = 0; r < 4; ++r) {
    forEachWindowCell(r, [&](std::size_t c, std::size_t global) {
      for (int k = 0; k < kCellSumStride; ++k) steppers[r]->cellSums()[kCellSumStride * c + k] = total[kCellSumStride * global + k];
    });
    steppers[r]->finalise();
    steppers[r]->finishVerlet(mine[r].view(), none);
    steppers[r]->applyCollisions(mine[r].view(), true);
    capped += steppers[r]->viscousCappedCells();
    forEachWindowCell(r, [&](std::size_t c, std::size_t global) {
      const auto ijk = g.ijk(global);
      if (!owned[r].contains(ijk[0], ijk[1], ijk[2])) return;
      EXPECT_NEAR(steppers[r]->cells().epsS[c], whole.cells().epsS[global], 1e-12);
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(steppers[r]->cells().viscousForce[3 * c + a], whole.cells().viscousForce[3 * global + a],
                    1e-12 * (1.0 + std::abs(whole.cells().viscousForce[3 * global + a])));
    });
  }
  EXPECT_EQ(capped, whole.viscousCappedCells());
  double moved = 0.0;
  std::set<std::size_t> seen;
  for (int r = 0; r < 4; ++r)
    for (std::size_t k = 0; k < ids[r].size(); ++k) {
      const std::size_t i = ids[r][k];
      seen.insert(i);
      moved = std::max(moved, (all.velocity(i) - initial.velocity(i)).norm());
      EXPECT_NEAR((mine[r].velocity(k) - all.velocity(i)).norm(), 0.0, 1e-12) << "particle " << i;
      EXPECT_NEAR((mine[r].position(k) - all.position(i)).norm(), 0.0, 1e-15) << "particle " << i;
    }
  EXPECT_EQ(seen.size(), initial.size());
  EXPECT_GT(moved, 1e-3);   // the collision update did act
}

}  // namespace
}  // namespace cpm
