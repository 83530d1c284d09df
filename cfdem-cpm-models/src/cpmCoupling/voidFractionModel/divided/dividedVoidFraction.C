/*---------------------------------------------------------------------------*\
    CFD-CPM: voidFractionModel divided -- the particle is split into 27 equal
    parts at the points {-r/2, 0, r/2}^3 around its centre, each mapped to the
    cell holding it (the idea of CFDEM's "divided", which uses 29 points).
    Points outside the grid are clamped into it, so nothing is lost at walls.
\*---------------------------------------------------------------------------*/
#include "voidFractionModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class dividedVoidFraction : public voidFractionModel
{
public:
    TypeName("divided");
    using voidFractionModel::voidFractionModel;

    void map
    (
        cpm::ConstVec3View x, cpm::ConstScalarView radii, const double* values,
        int ncomp, double* cellSums
    ) const override
    {
        constexpr double share = 1.0/27.0;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const double* centre = x.at(i);
            const double a = 0.5*radii[i];
            for (int m = 0; m < 27; ++m)
            {
                const double p[3] =
                {
                    centre[0] + a*(m % 3 - 1),
                    centre[1] + a*((m/3) % 3 - 1),
                    centre[2] + a*(m/9 - 1)
                };
                const std::size_t c = grid_.cellOf(p);
                for (int k = 0; k < ncomp; ++k) cellSums[ncomp*c + k] += share*values[ncomp*i + k];
            }
        }
    }
};

defineTypeNameAndDebug(dividedVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, dividedVoidFraction, dictionary);

} // End namespace Foam
