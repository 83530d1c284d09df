/*---------------------------------------------------------------------------*\
    CFD-CPM: the coupling's part of the CPM grid on one rank (docs/parallel.md).

    The gas lives on OpenFOAM's cells of this rank, the particles in
    LIGGGHTS' sub-domain of this rank; the two decompositions need not
    agree (simple with other cuts, scotch). Each rank works on a window of
    the grid: the cells its sub-domain overlaps, grown by a margin for
    particles outside it and by kCouplingReach for the stencils. The gas
    fields come to the window from the ranks that own its cells
    (toWindow), and the particles' cell sums go back to the owners
    (toOwners): messages to the ranks that share cells only, no field of
    the whole grid on any rank.
\*---------------------------------------------------------------------------*/
#ifndef cpmGridHalo_H
#define cpmGridHalo_H

#include "cpmMeshGrid.H"
#include "cpm/halo.hpp"
#include "cpm/mpi/halo_exchange.hpp"

#include <mpi.h>
#include <vector>

namespace Foam
{

class cpmGridHalo
{
public:
    //- Layers past the home cells that the coupling's stencils read or
    //  write: the trilinear corners, the home cell's faces for the face
    //  differences of p (home +-1), and one more for the points of the
    //  divided model of particles up to two cells across
    static constexpr int kCouplingReach = 2;

private:
    const cpmMeshGrid& mesh_;
    MPI_Comm comm_;                     // a duplicate: no other message can match the halo's
    int margin_ = 0;
    cpm::MarginPolicy policy_;
    cpm::CellBox subDomainCells_, window_;
    cpm::Grid windowGrid_;
    // own OpenFOAM cells inside the window, and their window cells
    std::vector<std::uint32_t> selfCells_, selfWindow_;
    cpm::mpi::HaloExchange exchange_;

public:
    explicit cpmGridHalo(const cpmMeshGrid& mesh);   // collective
    ~cpmGridHalo();
    cpmGridHalo(const cpmGridHalo&) = delete;
    cpmGridHalo& operator=(const cpmGridHalo&) = delete;

    //- (Re)plans for the particle sub-domain with `margin` layers for
    //  particles outside it (collective)
    void plan(const cpm::SubDomain& sub, int margin);

    //- The margin to re-plan with for the points (n x 3), or 0 when the
    //  plan holds (cpm::MarginPolicy over all ranks; collective: one
    //  reduction of two integers)
    int marginNeeded(const cpm::SubDomain& sub, const double* x, std::size_t n);

    int margin() const { return margin_; }
    const cpm::CellBox& window() const { return window_; }
    const cpm::Grid& windowGrid() const { return windowGrid_; }
    std::size_t windowCells() const { return window_.numCells(); }

    //- Global grid index of window cell w
    label globalIndex(std::size_t w) const;

    //- ncomp values per OpenFOAM cell -> ncomp per window cell
    void toWindow(const double* cellValues, int ncomp, std::vector<double>& windowValues);

    //- ncomp sums per window cell -> the owners' totals, ncomp per
    //  OpenFOAM cell (overwritten)
    void toOwners(const double* windowSums, int ncomp, std::vector<double>& cellSums);

    const cpm::mpi::HaloExchange& exchange() const { return exchange_; }
};

} // End namespace Foam

#endif
