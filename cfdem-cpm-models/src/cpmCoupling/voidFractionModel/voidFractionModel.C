#include "voidFractionModel.H"
#include "cpmModelSelector.H"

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
    return selectModelConstructor<voidFractionModel>(couplingDict, "voidFractionModel", "trilinear")(couplingDict, grid);
}
