#include "dataExchangeModel.H"

namespace Foam
{
    defineTypeNameAndDebug(dataExchangeModel, 0);
    defineRunTimeSelectionTable(dataExchangeModel, dictionary);
}

Foam::autoPtr<Foam::dataExchangeModel> Foam::dataExchangeModel::New
(
    const dictionary& couplingDict,
    const fileName& casePath
)
{
    const word name
    (
        couplingDict.lookupOrDefault<word>("dataExchangeModel", "liggghtsInProcess")
    );
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict, "dataExchangeModel", name, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter()(couplingDict, casePath);
}
