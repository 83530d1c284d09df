/*---------------------------------------------------------------------------*\
    CFD-CPM: the CPM grid of an OpenFOAM mesh.

    The coupling works on one global uniform Cartesian grid (cpm::Grid), the
    same one fix cpm uses, so both sides map eps_s identically. The mesh must
    be that grid (a single-block blockMesh box, possibly decomposed): this
    class checks it and maps each local cell to its global grid index.
    Any other mesh takes the general path (cpmPolyCoupling, DEM mode).
\*---------------------------------------------------------------------------*/
#ifndef cpmMeshGrid_H
#define cpmMeshGrid_H

#include "fvMesh.H"
#include "cpm/grid.hpp"

#include <optional>
#include <string>
#include <vector>

namespace Foam
{

class cpmMeshGrid
{
    cpm::Grid grid_;
    labelList globalIndex_;   // local cell -> global grid cell

    static cpm::Grid required(const fvMesh& mesh);

public:
    //- The uniform Cartesian grid the mesh is, or none, with what does not
    //  match in `why` (collective)
    static std::optional<cpm::Grid> uniformGrid(const fvMesh& mesh, std::string* why = nullptr);

    //- Fatal error (naming what does not match) unless the mesh is a
    //  uniform Cartesian grid aligned with the axes
    explicit cpmMeshGrid(const fvMesh& mesh);

    const cpm::Grid& grid() const { return grid_; }
    std::size_t numCells() const { return grid_.numCells(); }
    const labelList& globalIndex() const { return globalIndex_; }

    //- Whether the point is in the grid's box (its faces included): the
    //  mesh's cells are the grid's, so the cell that holds it is
    //  grid().cellOf(x), found by index arithmetic (cpmCouplingCheck
    //  -checkLocate compares it with OpenFOAM's findCell)
    bool holds(const double* x) const
    {
        bool inside = true;
        for (int d = 0; d < 3; ++d) inside = inside && x[d] >= grid_.lo(d) && x[d] <= grid_.hi(d);
        return inside;
    }
};

} // End namespace Foam

#endif
