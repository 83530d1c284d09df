/*---------------------------------------------------------------------------*\
    CFD-CPM: the coupling's part of the CPM grid on one rank (see cpmGridHalo.H).
\*---------------------------------------------------------------------------*/
#include "cpmGridHalo.H"

#include <mpi.h>
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

Foam::cpmGridHalo::cpmGridHalo(const cpmMeshGrid& mesh)
:
    mesh_(mesh),
    comm_(MPI_COMM_NULL),
    subDomainCells_(mesh.grid().allCells()),
    window_(mesh.grid().allCells()),
    windowGrid_(mesh.grid())
{
    if (Pstream::parRun()) MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
}


Foam::cpmGridHalo::~cpmGridHalo()
{
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (comm_ != MPI_COMM_NULL && !finalized) MPI_Comm_free(&comm_);
}


void Foam::cpmGridHalo::plan(const cpm::SubDomain& sub, int margin)
{
    const cpm::Grid& g = mesh_.grid();
    const labelList& global = mesh_.globalIndex();
    margin_ = std::max(margin, 1);
    if (!Pstream::parRun())   // the whole grid, in mesh order
    {
        subDomainCells_ = window_ = g.allCells();
        windowGrid_ = g;
        selfCells_.resize(global.size());
        selfWindow_.resize(global.size());
        forAll(global, celli)
        {
            selfCells_[celli] = std::uint32_t(celli);
            selfWindow_[celli] = std::uint32_t(global[celli]);
        }
        return;
    }
    subDomainCells_ = cpm::windowCells(g, sub, 0);
    window_ = cpm::windowCells(g, sub, margin_ + kCouplingReach);
    windowGrid_ = g.window(window_);

    const int nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    std::vector<int> boxes(6*std::size_t(nProcs));
    const int mine[6] =
        {window_.lo[0], window_.lo[1], window_.lo[2], window_.hi[0], window_.hi[1], window_.hi[2]};
    MPI_Allgather(mine, 6, MPI_INT, boxes.data(), 6, MPI_INT, comm_);

    // this rank's OpenFOAM cells in each rank's window, in global order
    std::vector<std::vector<std::pair<std::int64_t, std::uint32_t>>> inWindowOf(nProcs);
    forAll(global, celli)
    {
        const auto ijk = g.ijk(std::size_t(global[celli]));
        for (int r = 0; r < nProcs; ++r)
        {
            const int* b = &boxes[6*std::size_t(r)];
            if (ijk[0] >= b[0] && ijk[0] < b[3] && ijk[1] >= b[1] && ijk[1] < b[4] && ijk[2] >= b[2] && ijk[2] < b[5])
            {
                inWindowOf[r].emplace_back(std::int64_t(global[celli]), std::uint32_t(celli));
            }
        }
    }
    for (auto& cells : inWindowOf) std::sort(cells.begin(), cells.end());

    // who owns what of whose window: counts, then the global indices
    std::vector<int> sendCounts(nProcs), receiveCounts(nProcs), sendOffsets(nProcs), receiveOffsets(nProcs);
    for (int r = 0; r < nProcs; ++r) sendCounts[r] = r == me ? 0 : int(inWindowOf[r].size());
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, receiveCounts.data(), 1, MPI_INT, comm_);
    int sendTotal = 0, receiveTotal = 0;
    for (int r = 0; r < nProcs; ++r)
    {
        sendOffsets[r] = sendTotal;
        receiveOffsets[r] = receiveTotal;
        sendTotal += sendCounts[r];
        receiveTotal += receiveCounts[r];
    }
    std::vector<std::int64_t> sent(std::size_t(sendTotal) + 1), received(std::size_t(receiveTotal) + 1);
    for (int r = 0; r < nProcs; ++r)
    {
        for (int k = 0; k < sendCounts[r]; ++k) sent[std::size_t(sendOffsets[r] + k)] = inWindowOf[r][k].first;
    }
    MPI_Alltoallv
    (
        sent.data(), sendCounts.data(), sendOffsets.data(), MPI_INT64_T,
        received.data(), receiveCounts.data(), receiveOffsets.data(), MPI_INT64_T, comm_
    );

    const auto windowIndex = [&](std::int64_t c)
    {
        const auto ijk = g.ijk(std::size_t(c));
        return std::uint32_t(window_.indexOf(ijk[0], ijk[1], ijk[2]));
    };
    // every window cell must get its value from exactly one owner
    std::vector<char> filledBy(window_.numCells(), 0);
    label twice = -1;
    const auto fill = [&](std::uint32_t w)
    {
        if (filledBy[w]++ && twice < 0) twice = globalIndex(w);
        return w;
    };
    selfCells_.clear();
    selfWindow_.clear();
    for (const auto& cell : inWindowOf[me])
    {
        selfCells_.push_back(cell.second);
        selfWindow_.push_back(fill(windowIndex(cell.first)));
    }
    std::vector<cpm::HaloLink> links;
    std::size_t filled = selfCells_.size();
    for (int r = 0; r < nProcs; ++r)
    {
        if (r == me || (sendCounts[r] == 0 && receiveCounts[r] == 0)) continue;
        cpm::HaloLink link;
        link.rank = r;
        for (const auto& cell : inWindowOf[r]) link.owned.push_back(cell.second);
        for (int k = 0; k < receiveCounts[r]; ++k)
        {
            link.halo.push_back(fill(windowIndex(received[std::size_t(receiveOffsets[r] + k)])));
        }
        filled += link.halo.size();
        links.push_back(std::move(link));
    }
    if (filled != window_.numCells() || twice >= 0)
    {
        FatalErrorInFunction
            << "rank " << me << ": " << filled << " of the " << window_.numCells() << " cells of its window of the"
            << " CPM grid are cells of the decomposed mesh"
            << (twice >= 0 ? ", and grid cell " + std::to_string(twice) + " is on two ranks" : std::string())
            << ": the mesh is not the grid" << exit(FatalError);
    }
    exchange_ = cpm::mpi::HaloExchange(comm_, std::move(links));
}


int Foam::cpmGridHalo::marginNeeded(const cpm::SubDomain& sub, const double* x, std::size_t n)
{
    if (!Pstream::parRun()) return 0;
    const bool changed = !(cpm::windowCells(mesh_.grid(), sub, 0) == subDomainCells_);
    int mine[2] = {cpm::layersPastSubDomain(mesh_.grid(), subDomainCells_, x, n), changed ? 1 : 0}, all[2];
    MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, comm_);
    return policy_.next(margin_, all[0], all[1] != 0);
}


Foam::label Foam::cpmGridHalo::globalIndex(std::size_t w) const
{
    const auto ijk = windowGrid_.ijk(w);
    return label(mesh_.grid().index(ijk[0] + window_.lo[0], ijk[1] + window_.lo[1], ijk[2] + window_.lo[2]));
}


void Foam::cpmGridHalo::toWindow(const double* cellValues, int ncomp, std::vector<double>& windowValues)
{
    windowValues.resize(std::size_t(ncomp)*window_.numCells());
    for (std::size_t k = 0; k < selfCells_.size(); ++k)
    {
        const double* from = cellValues + std::size_t(ncomp)*selfCells_[k];
        std::copy(from, from + ncomp, windowValues.data() + std::size_t(ncomp)*selfWindow_[k]);
    }
    exchange_.copyToHalos(cellValues, windowValues.data(), ncomp);
}


void Foam::cpmGridHalo::toOwners(const double* windowSums, int ncomp, std::vector<double>& cellSums)
{
    cellSums.assign(std::size_t(ncomp)*mesh_.globalIndex().size(), 0.0);
    for (std::size_t k = 0; k < selfCells_.size(); ++k)
    {
        const double* from = windowSums + std::size_t(ncomp)*selfWindow_[k];
        double* to = cellSums.data() + std::size_t(ncomp)*selfCells_[k];
        for (int c = 0; c < ncomp; ++c) to[c] += from[c];
    }
    exchange_.sumIntoOwners(windowSums, cellSums.data(), ncomp);
}
