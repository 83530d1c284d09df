/*---------------------------------------------------------------------------*\
    CFD-CPM: dragModel (see dragModel.H) and its six cpm-core laws.

    Each selectable name is a one-line class over a cpm-core law; the laws
    themselves (and their tests) are in cpm-core/src/drag.cpp.
\*---------------------------------------------------------------------------*/
#include "dragModel.H"
#include "cpmModelSelector.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}

namespace
{
// CFDEM's drag laws clamp an interpolated voidfraction (interpolation true in
// their Props) at a floor of their own, whatever the voidfraction model's
// alphaMin: KochHillDrag 0.4, DiFeliceDrag 0.3, GidaspowDrag 0.1 (release
// 2025-07-03); docs/cfdem-keywords.md, "Props of a selected model"
double cfdemInterpolatedFloor(const Foam::word& typeName)
{
    if (typeName == "KochHillDrag") return 0.4;
    if (typeName == "DiFeliceDrag") return 0.3;
    if (typeName == "GidaspowDrag") return 0.1;
    return 0;
}
}


Foam::dragModel::dragModel
(
    const dictionary& couplingDict,
    const word& typeName,
    const std::string& lawName
)
{
    const dictionary props(couplingDict.subOrEmptyDict(typeName + "Props"));
    cpm::DragParameters p;
    // one floor for the mapped eps_f and the drag's (cpmCouplingSettings)
    p.minVoidFraction = couplingDict.lookupOrDefault<scalar>("minVoidfraction", p.minVoidFraction);
    const double cfdemFloor = cfdemInterpolatedFloor(typeName);
    if (props.lookupOrDefault<bool>("interpolation", false) && cfdemFloor > p.minVoidFraction)
    {
        Info<< "dragModel: " << typeName << "Props interpolation true: the drag clamps eps_f at " << cfdemFloor
            << ", as CFDEM's " << typeName << " clamps an interpolated voidfraction (the mapped voidfraction's"
            << " floor stays minVoidfraction " << p.minVoidFraction << ")" << endl;
        p.minVoidFraction = cfdemFloor;
    }
    p.gidaspowSwitch = props.lookupOrDefault<scalar>("gidaspowSwitch", p.gidaspowSwitch);
    p.wenYuReSwitch = props.lookupOrDefault<scalar>("wenYuReSwitch", p.wenYuReSwitch);
    law_ = cpm::makeDragLaw(lawName, p);
}


Foam::autoPtr<Foam::dragModel> Foam::dragModel::New(const dictionary& couplingDict)
{
    return selectModelConstructor<dragModel>(couplingDict, "dragModel", "GidaspowDrag")(couplingDict);
}


// One class per selectable name, each a cpm-core law.
#define makeCpmCoreDragModel(ClassName, lawName)                               \
namespace Foam                                                                 \
{                                                                              \
    class ClassName : public dragModel                                         \
    {                                                                          \
    public:                                                                    \
        TypeName(#ClassName);                                                  \
        explicit ClassName(const dictionary& d)                                \
        : dragModel(d, #ClassName, lawName) {}                                 \
    };                                                                         \
    defineTypeNameAndDebug(ClassName, 0);                                      \
    addToRunTimeSelectionTable(dragModel, ClassName, dictionary);              \
}

makeCpmCoreDragModel(GidaspowDrag, "gidaspow")
makeCpmCoreDragModel(WenYuDrag, "wenyu")
makeCpmCoreDragModel(ErgunDrag, "ergun")
makeCpmCoreDragModel(DiFeliceDrag, "difelice")
makeCpmCoreDragModel(KochHillDrag, "kochhill")
makeCpmCoreDragModel(BeetstraDrag, "beetstra")
