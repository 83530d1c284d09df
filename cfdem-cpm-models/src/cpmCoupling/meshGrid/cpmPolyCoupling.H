/*---------------------------------------------------------------------------*\
    CFD-CPM: the coupling on any OpenFOAM mesh (issue 29; docs/cpmFoam.md,
    "Any mesh").

    The general path beside the uniform grid's (cpmMeshGrid, cpmGridHalo):
    this rank's cells as a cpm::PolyMesh (OpenFOAM's own faces, owner and
    neighbour), CFDEM's void-fraction models on them, and the gas at a
    particle from the cell that holds its centre (CFDEM's cell value,
    "interpolation false").

      centre:  all of a particle in the cell that holds its centre;
      divided: 27 equal parts at {-r/2, 0, r/2}^3 about the centre, each in
               the cell that holds it; a part outside the domain goes to
               the centre's cell (as CFDEM's divided), so the volume is
               conserved. A particle centred outside every cell is not
               mapped (counted as outside the mesh).

    In parallel LIGGGHTS' sub-domains need not match OpenFOAM's: each atom
    goes to the ranks whose cells' bounding box, grown by its radius, holds
    it (messages to those ranks only; map() says how the parts are shared
    out exactly). The rank of the centre's cell sends the gas back at the
    next push.
\*---------------------------------------------------------------------------*/
#ifndef cpmPolyCoupling_H
#define cpmPolyCoupling_H

#include "fvMesh.H"
#include "cpm/poly_mesh.hpp"
#include "cpm/views.hpp"

#include <mpi.h>
#include <string>
#include <vector>

namespace Foam
{

class cpmPolyCoupling
{
public:
    enum class Parts { Centre, Divided };

private:
    const fvMesh& mesh_;
    cpm::PolyMesh cells_;
    Parts parts_;
    MPI_Comm comm_;
    std::vector<double> rankBoxes_;            // 6 per rank: its cells' bounding box
    std::vector<char> processorFace_;          // per boundary face: a processor patch's

    // the atoms this rank received at the last map(): their sender and
    // index there, and their centre cell here if this rank answers their
    // gas (-1: another rank does)
    std::vector<int> fromRank_;
    std::vector<std::int64_t> fromIndex_, centreCell_;
    std::vector<double> received_;             // the atoms (position, radius, index, values)
    std::vector<long> partCell_;               // 27 per received atom: this rank's cell of each part, or -1
    std::vector<int> sendCounts_, recvCounts_;  // per rank, in atoms, of the last map()
    std::vector<long> hint_;                    // per local atom: its last centre cell (a hint only)

    static cpm::PolyMeshData dataOf(const fvMesh& mesh);
    //- The rank's own cell of part x of a particle whose centre is in
    //  `centre` here (-1: not this rank's), or of a particle centred elsewhere
    void partPosition(const double* x, double r, int m, double* p) const;
    void locateParts(const double* x, double r, long centre, long* partCell) const;
    void mapOnOneRank
    (
        cpm::ConstVec3View x, cpm::ConstScalarView radii, const double* values, int ncomp,
        std::vector<double>& ownerSums
    );

public:
    //- `model`: CFDEM's voidFractionModel name (centre or divided; a
    //  stop naming the valid ones for any other); collective
    cpmPolyCoupling(const fvMesh& mesh, const word& model);
    ~cpmPolyCoupling();
    cpmPolyCoupling(const cpmPolyCoupling&) = delete;
    cpmPolyCoupling& operator=(const cpmPolyCoupling&) = delete;

    const cpm::PolyMesh& cells() const { return cells_; }

    //- Adds each local atom's `ncomp` values (per atom) to the cells that
    //  hold its parts, on whichever rank: ownerSums gets ncomp per local
    //  cell (collective)
    void map
    (
        cpm::ConstVec3View x, cpm::ConstScalarView radii, const double* values, int ncomp,
        std::vector<double>& ownerSums
    );

    //- The gas of each atom of the last map() from its centre cell:
    //  `ncomp` per local cell in, per atom out; an atom in no cell gets 0s.
    //  Returns the number of local atoms in no cell (collective)
    label gasAtParticles(const double* gasLocal, int ncomp, std::size_t atoms, double* perAtom);

    //- A line for the log: cells, faces and how far the decompositions differ
    std::string summary() const;
};

} // End namespace Foam

#endif
