/*---------------------------------------------------------------------------*\
    CFD-CPM: voidFractionModel trilinear -- cpm-core's inverse-trilinear
    mapping with folding at walls (docs/model.md section 4), identical to fix cpm's.
\*---------------------------------------------------------------------------*/
#include "voidFractionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "cpm/mapping.hpp"

namespace Foam
{

class trilinearVoidFraction : public voidFractionModel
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
        // The cloud maps 8 values per particle: a fixed-width loop for it.
        constexpr int cloudWidth = 8;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const cpm::ParticleStencil s = cpm::computeStencil(grid_, x.at(i));
            if (ncomp == cloudWidth)
            {
                cpm::mapFixed<cloudWidth, cloudWidth>(grid_, s, values + ncomp*i, cellSums);
            }
            else
            {
                cpm::mapComponents(grid_, s, values + ncomp*i, ncomp, cellSums, ncomp);
            }
        }
    }
};

defineTypeNameAndDebug(trilinearVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, trilinearVoidFraction, dictionary);

} // End namespace Foam
