#include "locateModel.H"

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
    const word name(couplingDict.lookupOrDefault<word>("locateModel", "uniformGrid"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict, "locateModel", name, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter()(couplingDict, mesh, grid);
}
