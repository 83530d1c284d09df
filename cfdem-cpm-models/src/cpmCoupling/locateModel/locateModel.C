#include "locateModel.H"
#include "cpmModelSelector.H"

namespace Foam
{
    defineTypeNameAndDebug(locateModel, 0);
    defineRunTimeSelectionTable(locateModel, dictionary);
}

Foam::autoPtr<Foam::locateModel> Foam::locateModel::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh,
    const cpmMeshGrid& grid
)
{
    return selectModelConstructor<locateModel>(couplingDict, "locateModel", "uniformGrid")(couplingDict, mesh, grid);
}
