/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmFoam

    Transient incompressible gas-particle solver: the model's (docs/model.md) volume-averaged
    gas equations (Model A or B, PISO, semi-implicit drag) with the particles
    in an in-process LIGGGHTS. The same solver and case run CPM (fix cpm,
    one particle step per fluid step) or DEM (pair_style gran, N steps per
    fluid step): the LIGGGHTS script named in constant/couplingProperties
    decides. See docs/cpmFoam.md.

    At every write time the particles' restart goes next to the gas fields;
    a run whose start time is a written time resumes from that pair
    (docs/cpmFoam.md, "Restart").

    Usage (in the case's CFD/ folder):  cpmFoam [-parallel]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pisoControl.H"
#include "constrainHbyA.H"
#include "OFstream.H"
#include "sigStopAtWriteNow.H"

#include <chrono>

#include "cpmMpiSession.H"
#include "cpmParticleCloud.H"
#include "patchPressure.H"
#include "cpmRestart.H"
#include "cpmFaultReport.H"
#include "cpmFluidDensity.H"
#include "cpmLiggghtsCommands.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Gas-particle flow: volume-averaged incompressible gas (PISO) coupled"
        " to LIGGGHTS in-process, CPM or DEM"
    );

    #include "setRootCase.H"

    const cpmMpiSession mpi;   // a serial run needs MPI for LIGGGHTS

    #include "createTime.H"
    #include "createMesh.H"

    pisoControl piso(mesh);
    cpmFaultReport::install(Pstream::myProcNo());   // after OpenFOAM's own SIGFPE handler

    #include "createFields.H"

    scalar cumulativeContErr = 0;

    // The cloud is destroyed (LIGGGHTS closed) before MPI is finalised.
    {
        cpmFaultReport::setPhase("the start-up (the LIGGGHTS script)");
        cpmParticleCloud cloud(mesh, couplingProperties, rho.value(), nu.value());
        const bool modelA = cloud.modelType() == cpmParticleCloud::ModelType::A;
        cpmLiggghtsCommands liggghtsCommands(runTime);   // CFDEM's constant/liggghtsCommands

        cloud.initialise(voidfraction, Us, Ksl, KslUs);
        if (cloud.cpmMode() && cloud.particleSteps() > 1)
        {
            // CPM's step is the fluid step (the paper's 2e-4 s for both)
            Info<< "cpmFoam: WARNING: the LIGGGHTS timestep " << runTime.deltaTValue()/cloud.particleSteps()
                << " s is not the fluid step " << runTime.deltaTValue() << " s: fix cpm takes "
                << cloud.particleSteps() << " particle steps per fluid step (the paper's CPM takes one)" << endl;
        }
        if (!sigStopAtWriteNow::active())
        {
            Info<< "cpmFoam: no stopAtWriteNowSignal in system/controlDict's OptimisationSwitches: a batch"
                << " system's SIGTERM stops the run without a restart pair (docs/cpmFoam.md, \"Restart\")" << endl;
        }
        if (runTime.writeFormat() == IOstream::ASCII && IOstream::defaultPrecision() < 17)
        {
            Info<< "cpmFoam: writeFormat ascii with writePrecision " << IOstream::defaultPrecision()
                << ": a run resumed from these time folders starts from rounded gas fields"
                << " (binary, or writePrecision 17, resumes exactly)" << endl;
        }
        voidfraction.oldTime();   // ddt(eps_f) starts from the initial particles

        // Pressure drop between two patches, for fluidisation checks
        const wordList dpPatches(pressureDropPatchNames(mesh, couplingProperties));
        const label patchA = dpPatches.empty() ? -1 : mesh.boundaryMesh().findPatchID(dpPatches[0]);
        const label patchB = dpPatches.empty() ? -1 : mesh.boundaryMesh().findPatchID(dpPatches[1]);
        const patchPressureExtrapolation pressureA(mesh, patchA), pressureB(mesh, patchB);
        autoPtr<OFstream> dpFile;
        if (Pstream::master() && patchA >= 0 && patchB >= 0)
        {
            const fileName dir(runTime.rootPath()/runTime.globalCaseName()/"postProcessing");
            mkDir(dir);
            const fileName table(dir/"pressureDrop.dat");
            if (cloud.resuming() && isFile(table))
            {
                // the rows up to the restart time stay, the resumed run writes the rest
                cpmRestart::keepRowsUpTo(table, runTime.value(), 0.5*runTime.deltaTValue());
                dpFile.reset(new OFstream(table, IOstream::ASCII, IOstream::currentVersion,
                                          IOstream::UNCOMPRESSED, true));
            }
            else
            {
                dpFile.reset(new OFstream(table));
                dpFile() << "# time  p(" << dpPatches[0] << ") - p(" << dpPatches[1]
                         << ") [Pa], area averages extrapolated to the faces; the same from the"
                         << " patch values that grad p sees [Pa]; particles" << nl;
            }
        }

        // Patches whose cells' grad p takes the extrapolated face value of p
        // (docs/cpmFoam.md, "Choices"): none by default
        const wordList extrapolatedPatches
        (
            couplingProperties.lookupOrDefault<wordList>("extrapolatedPressurePatches", wordList())
        );
        PtrList<patchPressureExtrapolation> gradientCorrections(extrapolatedPatches.size());
        forAll(extrapolatedPatches, k)
        {
            const label patchi = mesh.boundaryMesh().findPatchID(extrapolatedPatches[k]);
            if (patchi < 0)
            {
                FatalIOErrorInFunction(couplingProperties)
                    << "extrapolatedPressurePatches: no patch " << extrapolatedPatches[k] << " in the mesh; patches: "
                    << mesh.boundaryMesh().names() << exit(FatalIOError);
            }
            gradientCorrections.set(k, new patchPressureExtrapolation(mesh, patchi));
            Info<< "cpmFoam: grad p of the cells on patch " << extrapolatedPatches[k]
                << " from the extrapolated face pressure 1.5 p_P - 0.5 p_Q" << endl;
        }
        const auto pressureGradient = [&](volVectorField& g)
        {
            g = fvc::grad(p);
            forAll(gradientCorrections, k) gradientCorrections[k].correctGradient(p, g);
        };

        // grad p (kinematic) of the latest p: set by each pressure corrector and
        // used by the next step's push to the particles and momentum predictor
        volVectorField gradp("gradp", fvc::grad(p));
        pressureGradient(gradp);

        // After the gas fields of a write time (written: whether they were):
        // the particles' half of the restart pair (docs/cpmFoam.md, "Restart")
        const auto completeRestartPair = [&](bool written)
        {
            if (!written)
            {
                FatalErrorInFunction
                    << "the gas fields of t = " << runTime.timeName() << " s could not be written (a full"
                    << " disk?): no restart pair at that time" << exit(FatalError);
            }
            cloud.writeRestart(voidfraction, Us, Ksl, KslUs);
            const bool end = runTime.value() >= runTime.endTime().value() - 0.5*runTime.deltaTValue();
            liggghtsCommands.afterWrite(runTime, cloud.exchange(), end);   // writeLiggghts
        };

        Info<< "\nStarting time loop\n" << endl;
        while (runTime.loop())
        {
            Info<< "Time = " << runTime.timeName() << nl << endl;
            cpmFaultReport::setTime(runTime.value(), cloud.exchange().particleStep());

            cloud.evolve(U, gradp, voidfraction, Us, Ksl, KslUs);
            // eps_f in front of grad p and tau_f: Model A eps_f, Model B 1
            volScalarField pressureWeight("pressureWeight", voidfraction);
            if (!modelA) pressureWeight == dimensionedScalar("one", dimless, 1.0);
            const surfaceScalarField voidfractionf(fvc::interpolate(voidfraction));
            const surfaceScalarField pressureWeightf(fvc::interpolate(pressureWeight));
            // d(eps_f)/dt of this step, used by UEqn, every pEqn and the continuity error
            const volScalarField ddtVoidfraction(fvc::ddt(voidfraction));

            cpmFaultReport::setPhase("the gas solver");
            const auto momentumStart = std::chrono::steady_clock::now();
            #include "UEqn.H"
            const auto pressureStart = std::chrono::steady_clock::now();

            while (piso.correct())
            {
                #include "pEqn.H"
            }
            cloud.addGasSolverTime(momentumStart, pressureStart, std::chrono::steady_clock::now());

            #include "continuityErrors.H"

            if (patchA >= 0 && patchB >= 0)
            {
                const scalar dp = rho.value()*(pressureA(p) - pressureB(p));
                const scalar dpPatchValues = rho.value()*(pressureA.boundaryAverage(p) - pressureB.boundaryAverage(p));
                if (dpFile.valid())
                {
                    dpFile() << runTime.value() << " " << dp << " " << dpPatchValues << " "
                             << cloud.totalParticles() << endl;
                }
            }

            cloud.log(runTime);
            cpmFaultReport::setPhase("writing the results");
            bool written = runTime.write();
            // A stop signal that lands in Time::operator++ between its reduce
            // and its write-time test sets the write time of one rank only;
            // the restart pair is collective, so the other ranks follow that
            // rank: they write and end now too (a scheduled write time is
            // every rank's, so only the signal's race parts them)
            const bool pairTime = returnReduce(runTime.writeTime(), orOp<bool>());
            if (pairTime && !runTime.writeTime()) written = runTime.writeAndEnd();
            if (pairTime) completeRestartPair(written);
            runTime.printExecutionTime(Info);
        }
        // the end time is a restart pair too, off the write schedule or not,
        // so that a finished run can be extended (Allrun --resume --end T)
        // (not when no step ran: a resumed run already at its end time)
        if (runTime.timeIndex() != runTime.startTimeIndex() && !runTime.writeTime())
        {
            completeRestartPair(runTime.writeNow());
        }
        if (runTime.timeIndex() == runTime.startTimeIndex())
        {
            Info<< "cpmFoam: the run starts at its end time " << runTime.timeName() << " s: nothing to do"
                << " (a longer endTime extends it)" << endl;
        }
        cloud.log(runTime, true);   // the final numbers, whatever the interval
        cloud.finish();             // LIGGGHTS' last thermo row
    }

    Info<< "End\n" << endl;
    return 0;
}
