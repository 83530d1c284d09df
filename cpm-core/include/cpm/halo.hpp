// cpm-core: which grid cells each MPI rank holds, and which it shares with
// which neighbour (docs/parallel.md). Pure bookkeeping over cell boxes; the
// messages themselves are cpm/mpi/halo_exchange.hpp's.
//
// Every rank owns the cells whose centre lies in its particle sub-domain
// (LIGGGHTS' brick of the box); the owned boxes of all ranks partition the
// grid. A rank works on a window: the cells its sub-domain overlaps, grown
// by `margin` layers (how far its particles may be outside its sub-domain
// between two LIGGGHTS exchanges) and by the stencil reach of what is
// computed there (kStepperReach for fix cpm's step). The window's cells
// that another rank owns are its halo.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpm/grid.hpp"

namespace cpm {

// A rank's particle sub-domain [lo, hi) and whether each of its faces is
// the low / high end of the decomposition (the rank at the end also owns
// the grid's cells beyond the box, when the grid reaches past it).
struct SubDomain {
  std::array<double, 3> lo{}, hi{};
  std::array<bool, 3> lowEnd{{true, true, true}}, highEnd{{true, true, true}};
};

inline bool operator==(const SubDomain& a, const SubDomain& b) {
  return a.lo == b.lo && a.hi == b.hi && a.lowEnd == b.lowEnd && a.highEnd == b.highEnd;
}

// Layers a window must reach past the cells a particle's home cell can be
// in, for fix cpm's step to be exact there: a particle reads the cell and
// face fields of its trilinear stencil (home +-1), and the viscous cell
// force of a cell reads the stress of its neighbours (+-1 more); the cell
// sums there must be whole.
constexpr int kStepperReach = 2;

// Cells whose centre lies in the sub-domain (to the grid's ends at the
// decomposition's ends). Adjacent sub-domains share their face coordinate
// exactly (LIGGGHTS computes both from the same split), so the owned boxes
// of a brick decomposition partition the grid.
CellBox ownedCells(const Grid& grid, const SubDomain& sub);

// The owned cells and every cell the sub-domain overlaps, grown by
// `layers` (clipped to the grid).
CellBox windowCells(const Grid& grid, const SubDomain& sub, int layers);

// How many cell layers the box [lo, hi] of points (per axis) reaches
// past `box`: 0 when all its points' cells are inside.
int layersOutside(const Grid& grid, const CellBox& box, const double* lo, const double* hi);

// How many cell layers the points x (n x 3) reach past the cells their
// sub-domain overlaps (windowCells(grid, sub, 0)): 0 when all are inside.
int layersPastSubDomain(const Grid& grid, const CellBox& subDomainCells, const double* x, std::size_t n);

// When a rank's window is re-planned (docs/parallel.md). `required` is the
// largest layersPastSubDomain over all ranks, `changed` whether any rank's
// sub-domain cells changed. next() returns the margin to re-plan with, or 0
// to keep `margin`: a larger one (at least 1) at once, the same one when a
// sub-domain changed, a smaller one after `patience` calls in a row that
// all needed less (so one stray atom does not widen every window for good,
// and windows do not flicker). Every rank calls it with the same reduced
// values and so keeps the same state.
struct MarginPolicy {
  int patience = 200;
  int quietCalls = 0;
  int largestQuiet = 0;
  int next(int margin, int required, bool changed);
};

// Indices, in the window `window` (CellBox::indexOf), of the cells of `part`
// (inside the window), in the order of the global cell index.
std::vector<std::uint32_t> windowIndices(const CellBox& window, const CellBox& part);

// The cells one rank shares with one other rank, as indices into its own
// window: `owned` are its owned cells inside the peer's window (it sends
// their sums' totals there), `halo` its window's cells that the peer owns
// (it sends its partial sums there and receives the totals). The peer's
// lists hold the same cells in the same order, with the roles swapped.
struct HaloLink {
  int rank = 0;
  std::vector<std::uint32_t> owned, halo;
};

// The links of rank `me` from every rank's owned box and window (a rank
// without shared cells is not listed), in rank order.
std::vector<HaloLink> haloLinks(int me, const std::vector<CellBox>& owned, const std::vector<CellBox>& windows);

// True when the boxes are disjoint and cover the grid's cells.
bool partitionsGrid(const Grid& grid, const std::vector<CellBox>& boxes);

}  // namespace cpm
