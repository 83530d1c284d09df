#include "voidFractionModel.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}

Foam::autoPtr<Foam::voidFractionModel> Foam::voidFractionModel::New
(
    const dictionary& couplingDict,
    const cpm::Grid& grid
)
{
    const word name(couplingDict.lookupOrDefault<word>("voidFractionModel", "trilinear"));
    Info<< "Selecting voidFractionModel " << name << endl;
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict, "voidFractionModel", name, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter()(couplingDict, grid);
}
