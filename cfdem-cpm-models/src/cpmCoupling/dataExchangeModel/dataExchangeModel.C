#include "dataExchangeModel.H"
#include "cpmModelSelector.H"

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
    return selectModelConstructor<dataExchangeModel>(couplingDict, "dataExchangeModel", "liggghtsInProcess")(couplingDict, casePath);
}
