/*---------------------------------------------------------------------------*\
    CFD-CPM: voidFractionModel -- how particles are mapped to grid cells.

    The same weights map the particle volume (eps_s), the drag coefficient
    (K_c) and the momentum (U_s), so eps_s, K_c and U_s are consistent.
    Selected in couplingProperties:

        voidFractionModel  trilinear;   // default: cpm-core's mapping, as fix cpm
        // centre:  all of a particle in the cell holding its centre
        // divided: the particle split over 27 satellite points (CFDEM's idea)
        dividedProps { } ;  trilinearProps { } ; centreProps { }   // none needed
\*---------------------------------------------------------------------------*/
#ifndef cpmVoidFractionModel_H
#define cpmVoidFractionModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "cpm/grid.hpp"

namespace Foam
{

class voidFractionModel
{
protected:
    const cpm::Grid& grid_;

public:
    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr, voidFractionModel, dictionary,
        (const dictionary& couplingDict, const cpm::Grid& grid),
        (couplingDict, grid)
    );

    voidFractionModel(const dictionary&, const cpm::Grid& grid) : grid_(grid) {}

    static autoPtr<voidFractionModel> New(const dictionary& couplingDict, const cpm::Grid& grid);

    virtual ~voidFractionModel() = default;

    //- Adds, for each particle i, w_ic * values[ncomp*i + k] to
    //  cellSums[ncomp*c + k]; the weights of a particle sum to 1
    virtual void map
    (
        cpm::ConstVec3View positions,
        cpm::ConstScalarView radii,
        const double* values,
        int ncomp,
        double* cellSums
    ) const = 0;
};

} // End namespace Foam

#endif
