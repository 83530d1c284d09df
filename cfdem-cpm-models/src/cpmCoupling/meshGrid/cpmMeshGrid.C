/*---------------------------------------------------------------------------*\
    CFD-CPM: the CPM grid of an OpenFOAM mesh (see cpmMeshGrid.H).
\*---------------------------------------------------------------------------*/
#include "cpmMeshGrid.H"
#include "volFields.H"

#include <algorithm>
#include <cmath>

Foam::cpmMeshGrid::cpmMeshGrid(const fvMesh& mesh)
:
    grid_(required(mesh)),
    globalIndex_(mesh.nCells())
{
    const vectorField& C = mesh.C().primitiveField();
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        const double p[3] = {C[celli].x(), C[celli].y(), C[celli].z()};
        globalIndex_[celli] = label(grid_.cellOf(p));
    }
}


cpm::Grid Foam::cpmMeshGrid::required(const fvMesh& mesh)
{
    std::string why;
    const std::optional<cpm::Grid> grid = uniformGrid(mesh, &why);
    if (!grid)
    {
        FatalErrorInFunction << why.c_str() << exit(FatalError);
    }
    return *grid;
}


std::optional<cpm::Grid> Foam::cpmMeshGrid::uniformGrid(const fvMesh& mesh, std::string* why)
{
    // Global bounds and the smallest cell extent per axis give nx, ny, nz.
    const boundBox& bb = mesh.bounds();   // global (reduced) bounds
    vector minExtent(GREAT, GREAT, GREAT);
    const pointField& pts = mesh.points();
    forAll(mesh.cells(), celli)
    {
        const boundBox cellBox(pts, mesh.cellPoints(celli), false);
        minExtent = min(minExtent, cellBox.span());
    }
    reduce(minExtent, minOp<vector>());

    std::array<int, 3> n;
    std::array<double, 3> lo, hi;
    for (direction d = 0; d < 3; ++d)
    {
        lo[d] = bb.min()[d];
        hi[d] = bb.max()[d];
        n[d] = int(std::lround((hi[d] - lo[d])/minExtent[d]));
    }
    const label nCells = returnReduce(mesh.nCells(), sumOp<label>());
    if (label(n[0])*n[1]*n[2] != nCells)
    {
        if (why)
        {
            OStringStream s;
            s << "the mesh has " << nCells << " cells, but its bounding box " << bb << " and smallest cell size "
              << minExtent << " give a grid of " << n[0] << " x " << n[1] << " x " << n[2] << " cells: it is not"
              << " a uniform Cartesian mesh (one blockMesh block, simpleGrading 1)";
            *why = s.str();
        }
        return std::nullopt;
    }
    const cpm::Grid grid(lo, hi, n);
    // every cell centre at a grid cell's centre
    const vectorField& C = mesh.C().primitiveField();
    label misplaced = 0;
    const double tol = 1e-6*grid.minSpacing();
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        const double p[3] = {C[celli].x(), C[celli].y(), C[celli].z()};
        const cpm::Vec3 centre = grid.cellCentre(grid.cellOf(p));
        if (std::abs(centre[0] - p[0]) > tol || std::abs(centre[1] - p[1]) > tol || std::abs(centre[2] - p[2]) > tol)
        {
            ++misplaced;
        }
    }
    reduce(misplaced, sumOp<label>());
    if (misplaced)
    {
        if (why)
        {
            OStringStream s;
            s << misplaced << " cell centres are not at the centres of the " << n[0] << " x " << n[1] << " x "
              << n[2] << " uniform grid of the mesh's bounding box: it is not a uniform Cartesian mesh (one"
              << " blockMesh block, simpleGrading 1)";
            *why = s.str();
        }
        return std::nullopt;
    }
    return grid;
}
