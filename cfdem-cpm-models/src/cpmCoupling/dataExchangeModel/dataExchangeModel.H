/*---------------------------------------------------------------------------*\
    CFD-CPM: dataExchangeModel -- how the gas solver talks to LIGGGHTS.

        dataExchangeModel  liggghtsInProcess;   // the only one so far
        particleMode       cpm;    // cpm | dem: runs ../DEM/in.liggghts_<mode>
        liggghtsInProcessProps
        {
            liggghtsScript  "../DEM/my_script";   // optional: overrides particleMode's
        }

    Restart (docs/cpmFoam.md, "Restart"): writeRestart() writes LIGGGHTS'
    own restart file at a coupled write time; a model constructed with that
    file as restartFile resumes from it (the script reads it with
    read_restart when cpm_resume is 1).

    In from LIGGGHTS: each rank's own atoms (positions, velocities, radii),
    viewed in place -- no gathering of all particles on every rank.
    Out to LIGGGHTS: the per-atom drag coefficient Ksl, fluid velocity uf and
    explicit force dragforce (the fix property/atom arrays that fix cpm, or
    LIGGGHTS' couple/cfd/force/implicit in DEM mode, read).
\*---------------------------------------------------------------------------*/
#ifndef cpmDataExchangeModel_H
#define cpmDataExchangeModel_H

#include "dictionary.H"
#include "fileName.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "cpm/halo.hpp"
#include "cpm/views.hpp"

#include <array>
#include <functional>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace Foam
{

//- Per-atom arrays of the local atoms, valid until the next run
struct localParticles
{
    cpm::Vec3View position, velocity;
    cpm::ConstScalarView radius;
    cpm::ScalarView dragCoefficient;   // Ksl [kg/s]
    cpm::Vec3View fluidVelocity;       // uf [m/s]
    cpm::Vec3View explicitForce;       // dragforce [N]
    std::size_t size() const { return position.n; }
};

class dataExchangeModel
{
public:
    TypeName("dataExchangeModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dataExchangeModel, dictionary,
        (const dictionary& couplingDict, const fileName& casePath, const fileName& restartFile),
        (couplingDict, casePath, restartFile)
    );

    //- restartFile: the particle restart to resume from (empty: a new run)
    static autoPtr<dataExchangeModel> New
    (
        const dictionary& couplingDict, const fileName& casePath, const fileName& restartFile = fileName()
    );

    virtual ~dataExchangeModel() = default;

    //- The particle time step of the script [s]
    virtual double particleTimeStep() const = 0;

    //- Advances the particles by nSteps of their time step
    virtual void run(label nSteps) = 0;

    //- The particle code's step counter
    virtual std::int64_t particleStep() const = 0;

    //- Writes the particles' state to file, complete when this returns
    //  (written under another name and renamed). Every rank calls it. The
    //  next run() starts as a new particle run (atoms migrated to their
    //  ranks and sorted, neighbour lists built), as a run resumed from the
    //  file starts, so that both continue alike.
    virtual void writeRestart(const fileName& file) = 0;

    //- At the end of the coupled run (the particle code's final output)
    virtual void finish() {}

    //- Whether the particle script reads cpmFoam's restart file when it
    //  resumes (it names ${cpm_restart_file}); a CFDEM script that reads
    //  its own restart (writeLiggghts' file) does not
    virtual bool scriptReadsRestartPair() const { return true; }

    //- The local atoms and the coupling arrays (re-read after each run:
    //  atoms migrate between ranks)
    virtual localParticles particles() = 0;

    //- Global number of particles
    virtual double totalParticles() const = 0;

    //- The particle code's id of local atom i (for messages)
    virtual long atomId(std::size_t i) const = 0;

    //- The grid of the script's fix cpm (false: the script has none, DEM)
    virtual bool cpmGrid(std::array<int, 3>& cells, std::array<double, 3>& lo, std::array<double, 3>& hi) const = 0;

    //- fix cpm on an OpenFOAM mesh (its keyword 'mesh', issue 29): the
    //  number of cells of that mesh; -1 when fix cpm is on a uniform grid
    //  (cpmGrid) or there is none
    virtual long cpmMeshCells() const { return -1; }
    //- and that mesh's total cell volume [m^3] (-1 as above)
    virtual double cpmMeshVolume() const { return -1.0; }

    //- This rank's particle sub-domain (false: unknown; the coupling then
    //  works on the whole grid on every rank)
    virtual bool subDomain(cpm::SubDomain&) const { return false; }

    //- A wall of the particle script (DEM mode: a LIGGGHTS wall/gran fix),
    //  for the start-up check against the mesh's boundary (docs/cpmFoam.md,
    //  "Any mesh")
    struct particleWall
    {
        std::string name;   // what the messages call it: "wall/gran fix 'cyl' (primitive)"
        //- Distance [m] of a point to the wall; a mesh wall's to this rank's
        //  triangles (infinity where it has none: the check takes the
        //  smallest over the ranks)
        std::function<double(const double*)> distance;
        //- A primitive's vector from a point to its nearest point (the
        //  check's test of a wall that cuts through the mesh); empty for a
        //  mesh wall
        std::function<void(const double*, double*)> towards;
        //- Points on the wall to look for on the mesh's boundary: a mesh
        //  wall's triangle centroids on this rank (3 per point); none for a
        //  primitive, whose distance to the boundary faces says it
        std::vector<double> points;
    };
    virtual std::vector<particleWall> particleWalls() const { return {}; }

    //- Whether a fix of the script integrates the particles (false: a fixed
    //  bed, whose particles meet no wall)
    virtual bool particlesMove() const { return true; }

    //- Wall seconds of the particle step's parts since the start, for the
    //  log (fix cpm's phases; empty where the script has no fix cpm)
    virtual std::vector<std::pair<std::string, double>> particleStepParts() const { return {}; }
};

} // End namespace Foam

#endif
