/*---------------------------------------------------------------------------*\
    CFD-CPM: dataExchangeModel liggghtsInProcess -- LIGGGHTS as a library in
    the solver's processes, on MPI_COMM_WORLD (OpenFOAM's world), with the
    same ranks: each rank reads and writes only its own atoms.

    The first run is "run N" (LIGGGHTS' full set-up). Later ones advance the
    integrator directly, as one open-ended run: CFDEM's "run N pre no post
    no" still re-initialises the output, prints two thermo lines and a
    "Loop time" summary and reduces the timers over the ranks at every
    coupling step, which for CPM's single particle step per fluid step cost
    about as much as the step's walls, kicks and cell fields together
    (docs/cpmFoam.md, "One coupling step"). Dumps and thermo output come at the steps the
    script asks for.
\*---------------------------------------------------------------------------*/
#include "dataExchangeModel.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"

#include <mpi.h>
#include <string>

#include "lammps.h"
#include "input.h"
#include "atom.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "thermo.h"
#include "timer.h"
#include "update.h"
#include "fix.h"
#include "fix_cpm.h"

namespace Foam
{

class liggghtsInProcess : public dataExchangeModel
{
    LAMMPS_NS::LAMMPS* lmp_;
    bool firstRun_;

    //- Length of the open-ended run after the first (1e12 steps)
    static constexpr LAMMPS_NS::bigint openEndedSteps = 1000000000000LL;

    LAMMPS_NS::Fix* property(const char* name, const char* kind) const
    {
        LAMMPS_NS::Fix* f =
            lmp_->modify->find_fix_property(name, "property/atom", kind, 0, 0, "cpmFoam", false);
        if (!f)
        {
            FatalErrorInFunction
                << "the LIGGGHTS script defines no per-atom " << kind << " '" << name
                << "': CPM scripts need 'fix ... property/atom " << name << " ...',"
                << " DEM scripts 'fix ... couple/cfd/force/implicit'" << exit(FatalError);
        }
        return f;
    }

public:
    TypeName("liggghtsInProcess");

    liggghtsInProcess(const dictionary& couplingDict, const fileName& casePath)
    :
        lmp_(nullptr),
        firstRun_(true)
    {
        // The one CPM/DEM switch: particleMode selects DEM/in.liggghts_<mode>
        // unless liggghtsScript names a script explicitly.
        const word mode(couplingDict.lookupOrDefault<word>("particleMode", "cpm"));
        if (mode != "cpm" && mode != "dem")
        {
            FatalIOErrorInFunction(couplingDict)
                << "particleMode " << mode << " is not valid: use cpm or dem" << exit(FatalIOError);
        }
        const dictionary& props = couplingDict.optionalSubDict(typeName + "Props");
        fileName script(props.lookupOrDefault<fileName>("liggghtsScript", "../DEM/in.liggghts_" + mode));
        script.expand();
        if (!script.isAbsolute()) script = casePath/script;
        if (!isFile(script))
        {
            FatalIOErrorInFunction(props)
                << "LIGGGHTS input script " << script << " not found" << exit(FatalIOError);
        }
        const char* args[] = {"liggghts", "-log", "log.liggghts", "-echo", "none", "-screen", "none"};
        int argc = sizeof(args)/sizeof(args[0]);
        lmp_ = new LAMMPS_NS::LAMMPS(argc, const_cast<char**>(args), MPI_COMM_WORLD);
        Info<< "LIGGGHTS in-process: running " << script << " (log: log.liggghts)" << endl;
        lmp_->input->file(script.c_str());
    }

    ~liggghtsInProcess() override { delete lmp_; }

    double particleTimeStep() const override { return lmp_->update->dt; }

    //- The last step's thermo row, as at the end of any LIGGGHTS run,
    //  unless the script's schedule has just written it; the open-ended run
    //  ends here (whichflag back to 0, as after any run)
    void finish() override
    {
        if (firstRun_) return;
        LAMMPS_NS::Output* output = lmp_->output;
        const LAMMPS_NS::bigint step = lmp_->update->ntimestep;
        if (output->last_thermo != step)
        {
            lmp_->modify->clearstep_compute();   // as Output::write around thermo
            output->thermo->compute(1);
            output->last_thermo = step;
        }
        lmp_->timer->barrier_stop(TIME_LOOP);
        if (const LAMMPS_NS::FixCPM* cpm = cpmFix()) cpm->printSafeguards();   // as at the end of a run
        lmp_->update->whichflag = 0;
    }

    void run(label nSteps) override
    {
        LAMMPS_NS::Update* update = lmp_->update;
        if (firstRun_)
        {
            firstRun_ = false;
            lmp_->input->one(("run " + std::to_string(nSteps)).c_str());
            // From here on one open-ended run: the output schedule (dumps,
            // thermo) is set once for steps far beyond any coupled run.
            // A run is in progress from here on, as Run::command would say
            // during one (variables with computes, ramp(), the thermo cpu
            // keywords and occasional neighbour lists check whichflag).
            update->whichflag = 1;
            update->firststep = update->beginstep = update->ntimestep;
            update->laststep = update->endstep = update->ntimestep + openEndedSteps;
            // Output::setup prints a thermo row, the one the run just
            // printed for this step: screen and log are muted for it, and
            // only the header is printed, for the rows to come.
            FILE* const screen = lmp_->screen;
            FILE* const logfile = lmp_->logfile;
            lmp_->screen = nullptr;
            lmp_->logfile = nullptr;
            lmp_->output->setup(0);
            lmp_->screen = screen;
            lmp_->logfile = logfile;
            lmp_->output->thermo->header();
            // thermo's cpu keyword: the loop time of the open-ended run
            lmp_->timer->init();
            lmp_->timer->barrier_start(TIME_LOOP);
            return;
        }
        // What "run N pre no post no" does, without the output set-up and
        // the Finish summary of every call (see the header comment).
        update->nsteps = int(nSteps);
        update->firststep = update->ntimestep;   // beginstep stays the open-ended run's
        if (update->ntimestep + nSteps > update->laststep)
        {
            FatalErrorInFunction
                << "the open-ended LIGGGHTS run reached its last step " << update->laststep
                << exit(FatalError);
        }
        update->integrate->run(int(nSteps));
        update->integrate->cleanup();
    }

    localParticles particles() override
    {
        LAMMPS_NS::Atom* a = lmp_->atom;
        const std::size_t n = a->nlocal;
        auto vec = [n](double** p) { return cpm::Vec3View{n ? p[0] : nullptr, n}; };
        localParticles p;
        p.position = vec(a->x);
        p.velocity = vec(a->v);
        p.radius = {a->radius, n};
        p.dragCoefficient = {property("Ksl", "scalar")->vector_atom, n};
        p.fluidVelocity = vec(property("uf", "vector")->array_atom);
        p.explicitForce = vec(property("dragforce", "vector")->array_atom);
        return p;
    }

    double totalParticles() const override { return double(lmp_->atom->natoms); }

    //- The script's fix cpm (nullptr: none, DEM)
    const LAMMPS_NS::FixCPM* cpmFix() const
    {
        LAMMPS_NS::Modify* modify = lmp_->modify;
        for (int f = 0; f < modify->nfix; ++f)
        {
            const auto* found = dynamic_cast<const LAMMPS_NS::FixCPM*>(modify->fix[f]);
            if (found) return found;
        }
        return nullptr;
    }

    bool cpmGrid(std::array<int, 3>& cells, std::array<double, 3>& lo, std::array<double, 3>& hi) const override
    {
        const LAMMPS_NS::FixCPM* fix = cpmFix();
        if (!fix) return false;
        for (int d = 0; d < 3; ++d)
        {
            cells[d] = fix->options().cells[d];
            lo[d] = fix->gridLo()[d];
            hi[d] = fix->gridHi()[d];
        }
        return true;
    }

    std::vector<std::pair<std::string, double>> particleStepParts() const override
    {
        std::vector<std::pair<std::string, double>> parts;
        const LAMMPS_NS::FixCPM* fix = cpmFix();
        if (!fix) return parts;
        for (int k = 0; k < LAMMPS_NS::FixCPM::NUM_PHASES; ++k)
        {
            parts.emplace_back(LAMMPS_NS::FixCPM::phaseName(k), fix->phaseSeconds()[k]);
        }
        return parts;
    }
};

defineTypeNameAndDebug(liggghtsInProcess, 0);
addToRunTimeSelectionTable(dataExchangeModel, liggghtsInProcess, dictionary);

} // End namespace Foam
