/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmCouplingCheck

    Checks a coupled case before a long run: reads the OpenFOAM mesh, opens
    LIGGGHTS in-process on the solver's MPI communicator, runs the case's
    particle script, and reports the cell and particle counts.

    Usage (from the case's CFD/ folder):
        cpmCouplingCheck [-liggghts ../DEM/in.liggghts] [-parallel]
\*---------------------------------------------------------------------------*/

#include <mpi.h>

#include "fvCFD.H"

// LIGGGHTS (LAMMPS) library interface
#include "lammps.h"
#include "input.h"
#include "atom.h"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Read the mesh, run the LIGGGHTS script in-process and report "
        "the numbers of cells and particles"
    );
    argList::addOption
    (
        "liggghts",
        "file",
        "LIGGGHTS input script, relative to the case (default: ../DEM/in.liggghts)"
    );

    #include "setRootCase.H"

    // With -parallel, OpenFOAM's Pstream has initialised MPI; without it,
    // nothing has, and LIGGGHTS needs an MPI communicator: initialise it here.
    int mpiReady = 0;
    MPI_Initialized(&mpiReady);
    const bool ownMpi = !mpiReady;
    if (ownMpi)
    {
        MPI_Init(nullptr, nullptr);
    }

    #include "createTime.H"
    #include "createMesh.H"

    const fileName script =
        args.lookupOrDefault<fileName>("liggghts", "../DEM/in.liggghts");
    const fileName scriptPath =
        script.isAbsolute() ? script : fileName(args.rootPath()/args.globalCaseName()/script);
    if (!isFile(scriptPath))
    {
        FatalErrorInFunction
            << "LIGGGHTS input script " << scriptPath << " not found"
            << exit(FatalError);
    }

    // Ranks share MPI_COMM_WORLD with OpenFOAM's world communicator.
    const char *lmpArgs[] = {"liggghts", "-log", "log.liggghts", "-echo", "none"};
    int lmpArgc = sizeof(lmpArgs)/sizeof(lmpArgs[0]);
    LAMMPS_NS::LAMMPS *lmp =
        new LAMMPS_NS::LAMMPS(lmpArgc, const_cast<char**>(lmpArgs), MPI_COMM_WORLD);
    lmp->input->file(scriptPath.c_str());

    const label nCells = returnReduce(mesh.nCells(), sumOp<label>());
    const double nParticles = double(lmp->atom->natoms);

    Info<< "cpmCouplingCheck: mesh cells " << nCells
        << ", particles " << label(nParticles)
        << ", ranks " << Pstream::nProcs() << endl;

    delete lmp;

    if (ownMpi)
    {
        MPI_Finalize();
    }
    Info<< "End" << endl;
    return 0;
}
