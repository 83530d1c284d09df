/*---------------------------------------------------------------------------*\
    CFD-CPM: locateModel uniformGrid -- cell index from the coordinates of a
    point on the uniform grid: O(1), no search, no communication.
\*---------------------------------------------------------------------------*/
#include "locateModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class uniformGrid : public locateModel
{
public:
    TypeName("uniformGrid");
    using locateModel::locateModel;

    void locate(const List<point>& points, labelList& cells) const override
    {
        const cpm::Grid& g = grid_.grid();
        cells.setSize(points.size());
        forAll(points, i)
        {
            const point& p = points[i];
            bool inside = true;
            for (direction d = 0; d < 3; ++d)
            {
                inside = inside && p[d] >= g.lo(d) && p[d] <= g.hi(d);
            }
            const double x[3] = {p.x(), p.y(), p.z()};
            cells[i] = inside ? label(g.cellOf(x)) : -1;
        }
    }
};

defineTypeNameAndDebug(uniformGrid, 0);
addToRunTimeSelectionTable(locateModel, uniformGrid, dictionary);

} // End namespace Foam
