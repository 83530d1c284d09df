/*---------------------------------------------------------------------------*\
    CFD-CPM: dragModel -- run-time selectable interphase drag (docs/model.md section 3).

    Every model is a cpm-core drag law, so the gas solver and fix cpm can
    never disagree on a drag coefficient. Selected in couplingProperties:

        dragModel   GidaspowDrag;     // default (or CFDEM's forceModels (... GidaspowDrag))
        GidaspowDragProps { gidaspowSwitch 0.8; }   // optional

    Valid names: GidaspowDrag, WenYuDrag, ErgunDrag, DiFeliceDrag,
    KochHillDrag, BeetstraDrag. Props (all optional): gidaspowSwitch,
    wenYuReSwitch (cpm::DragParameters). The eps_f clamp of the laws is
    couplingProperties' minVoidfraction, the floor of the mapped eps_f;
    a CFDEM Props with interpolation true raises it to the floor CFDEM's
    law puts on an interpolated voidfraction (cpmCouplingSettings'
    internal dragVoidfractionFloor).
\*---------------------------------------------------------------------------*/
#ifndef cpmDragModel_H
#define cpmDragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "cpm/drag.hpp"

#include <memory>
#include <string>

namespace Foam
{

class dragModel
{
    std::unique_ptr<cpm::DragLaw> law_;

protected:
    //- The cpm-core law lawName with the parameters of <typeName>Props
    dragModel(const dictionary& couplingDict, const word& typeName, const std::string& lawName);

public:
    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dragModel, dictionary,
        (const dictionary& couplingDict),
        (couplingDict)
    );

    //- Selects couplingDict's dragModel (default GidaspowDrag); an unknown
    //  name is a fatal error that lists the valid ones
    static autoPtr<dragModel> New(const dictionary& couplingDict);

    virtual ~dragModel() = default;

    const cpm::DragLaw& law() const { return *law_; }

    //- K_i = V_i beta / eps_s [kg/s] (docs/model.md section 3)
    double coefficient(double particleVolume, const cpm::DragInput& in) const
    {
        return law_->particleCoefficient(particleVolume, in);
    }
};

} // End namespace Foam

#endif
