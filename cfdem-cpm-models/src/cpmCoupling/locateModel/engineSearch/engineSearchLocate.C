/*---------------------------------------------------------------------------*\
    CFD-CPM: locateModel engineSearch -- OpenFOAM's fvMesh::findCell on each
    rank's part of the mesh, combined over the ranks (the reference against
    which uniformGrid is checked; slow: a search per point and a reduction).
\*---------------------------------------------------------------------------*/
#include "locateModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class engineSearch : public locateModel
{
public:
    TypeName("engineSearch");
    using locateModel::locateModel;

    void locate(const List<point>& points, labelList& cells) const override
    {
        // Every rank searches every rank's points: gather them first.
        List<List<point>> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = points;
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        List<labelList> found(Pstream::nProcs());
        forAll(all, proci)
        {
            found[proci].setSize(all[proci].size(), -1);
            forAll(all[proci], i)
            {
                const label celli = mesh_.findCell(all[proci][i]);
                if (celli >= 0) found[proci][i] = grid_.globalIndex()[celli];
            }
            Pstream::listCombineGather(found[proci], maxEqOp<label>());
            Pstream::listCombineScatter(found[proci]);
        }
        cells = found[Pstream::myProcNo()];
    }
};

defineTypeNameAndDebug(engineSearch, 0);
addToRunTimeSelectionTable(locateModel, engineSearch, dictionary);

} // End namespace Foam
