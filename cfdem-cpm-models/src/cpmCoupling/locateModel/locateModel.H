/*---------------------------------------------------------------------------*\
    CFD-CPM: locateModel -- which grid cell holds a point.

        locateModel  uniformGrid;    // default: O(1) index arithmetic
        // engineSearch: OpenFOAM's fvMesh::findCell (reference, any mesh)

    Both answer the global grid index (cpm::Grid order) or -1 outside the
    mesh; cpmCouplingCheck -checkLocate compares them.
\*---------------------------------------------------------------------------*/
#ifndef cpmLocateModel_H
#define cpmLocateModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "cpmMeshGrid.H"

namespace Foam
{

class locateModel
{
protected:
    const fvMesh& mesh_;
    const cpmMeshGrid& grid_;

public:
    TypeName("locateModel");

    declareRunTimeSelectionTable
    (
        autoPtr, locateModel, dictionary,
        (const dictionary& couplingDict, const fvMesh& mesh, const cpmMeshGrid& grid),
        (couplingDict, mesh, grid)
    );

    locateModel(const dictionary&, const fvMesh& mesh, const cpmMeshGrid& grid)
    : mesh_(mesh), grid_(grid) {}

    static autoPtr<locateModel> New
    (
        const dictionary& couplingDict, const fvMesh& mesh, const cpmMeshGrid& grid
    );

    virtual ~locateModel() = default;

    //- Global grid cell of every point (-1: outside the mesh). Collective:
    //  every rank passes its own points.
    virtual void locate(const List<point>& points, labelList& cells) const = 0;
};

} // End namespace Foam

#endif
