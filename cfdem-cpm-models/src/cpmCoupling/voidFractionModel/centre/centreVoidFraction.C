/*---------------------------------------------------------------------------*\
    CFD-CPM: voidFractionModel centre -- all of a particle goes to the cell
    that holds its centre (CFDEM's "centre").
\*---------------------------------------------------------------------------*/
#include "voidFractionModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class centreVoidFraction : public voidFractionModel
{
public:
    TypeName("centre");
    using voidFractionModel::voidFractionModel;

    void map
    (
        cpm::ConstVec3View x, cpm::ConstScalarView, const double* values,
        int ncomp, double* cellSums
    ) const override
    {
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const std::size_t c = grid_.cellOf(x.at(i));
            for (int k = 0; k < ncomp; ++k) cellSums[ncomp*c + k] += values[ncomp*i + k];
        }
    }
};

defineTypeNameAndDebug(centreVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, centreVoidFraction, dictionary);

} // End namespace Foam
