/*---------------------------------------------------------------------------*\
    CFD-CPM: voidFractionModel trilinear -- cpm-core's inverse-trilinear
    mapping with folding at walls (spec section 4), identical to fix cpm's.
\*---------------------------------------------------------------------------*/
#include "voidFractionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "cpm/mapping.hpp"

namespace Foam
{

class trilinear : public voidFractionModel
{
public:
    TypeName("trilinear");
    using voidFractionModel::voidFractionModel;

    void map
    (
        cpm::ConstVec3View x, cpm::ConstScalarView, const double* values,
        int ncomp, double* cellSums
    ) const override
    {
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const cpm::ParticleStencil s = cpm::computeStencil(grid_, x.at(i));
            cpm::mapComponents(grid_, s, values + ncomp*i, ncomp, cellSums, ncomp);
        }
    }
};

defineTypeNameAndDebug(trilinear, 0);
addToRunTimeSelectionTable(voidFractionModel, trilinear, dictionary);

} // End namespace Foam
