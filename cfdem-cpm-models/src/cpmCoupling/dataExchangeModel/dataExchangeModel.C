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
    const fileName& casePath,
    const fileName& restartFile
)
{
    return selectModelConstructor<dataExchangeModel>(couplingDict, "dataExchangeModel", "liggghtsInProcess")(couplingDict, casePath, restartFile);
}
