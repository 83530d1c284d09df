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

    Restart (docs/cpmFoam.md, "Restart"): writeRestart() ends the open-ended
    run and writes LIGGGHTS' restart file; the next run() is a first run
    again, with LIGGGHTS' full set-up. A resumed model runs the script with
    cpm_resume = 1 and cpm_restart_file set, appends to log.liggghts, and
    its first run() is the same kind of first run. Both print no thermo row
    the log already has.
\*---------------------------------------------------------------------------*/
#include "dataExchangeModel.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "IFstream.H"
#include "Vector.H"

#include <mpi.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <memory>
#include <limits>
#include <fstream>
#include <sstream>
#include <string>

#include "lammps.h"
#include "input.h"
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "thermo.h"
#include "timer.h"
#include "update.h"
#include "fix.h"
#include "fix_cpm.h"
#include "group.h"
#include "fix_wall_gran.h"
#include "fix_mesh_surface.h"
#include "primitive_wall.h"
#include "tri_mesh.h"

#include "cpm/surface_walls.hpp"

namespace
{
// LIGGGHTS stops on an error with Error::all (rank 0 prints "ERROR: ..." to
// its screen and to the log file that the script's last `log` command
// opened, then exit(1)) or Error::one (the rank that found it prints
// "ERROR on proc N: ..." to its screen only, then MPI_Abort). Its screen
// is therefore a stream of ours on every rank (errorScreen): each ERROR
// line goes to cpmFoam's output the moment LIGGGHTS prints it, since the
// process ends right after, with the log file that also holds it. The
// exit handler covers an exit from inside LIGGGHTS without an ERROR line.
LAMMPS_NS::LAMMPS* reportingLiggghts = nullptr;
FILE* mutedLogfile = nullptr;   // LIGGGHTS' log while quietly() keeps it from LIGGGHTS
std::string screenLine;
bool errorRepeated = false;
bool insideLiggghts = false;

struct InLiggghts
{
    InLiggghts() { insideLiggghts = true; }
    ~InLiggghts() { insideLiggghts = false; }
};

// The log file LIGGGHTS writes to (wherever the script's `log` sent it),
// or the one quietly() has muted
FILE* liggghtsLog()
{
    if (!reportingLiggghts) return nullptr;
    return reportingLiggghts->logfile ? reportingLiggghts->logfile : mutedLogfile;
}

// The path of that log file
std::string liggghtsLogPath()
{
    FILE* const log = liggghtsLog();
    if (!log) return "";
    const std::string link("/proc/self/fd/" + std::to_string(fileno(log)));
    char target[4096];
    const ssize_t n = readlink(link.c_str(), target, sizeof(target) - 1);
    return n > 0 ? std::string(target, std::size_t(n)) : std::string();
}

void reportLine(const std::string& line)
{
    if (line.compare(0, 5, "ERROR") != 0) return;
    const bool inLog = line.compare(0, 6, "ERROR:") == 0;   // Error::all also writes the log
    if (inLog && mutedLogfile && !reportingLiggghts->logfile)
    {
        // muted by quietly(): the log gets the line that Error::all could not write
        std::fprintf(mutedLogfile, "%s\n", line.c_str());
        std::fflush(mutedLogfile);
    }
    const std::string log(inLog ? liggghtsLogPath() : std::string());
    const std::string where
    (
        log.empty() ? "LIGGGHTS wrote it to its screen only, not to a log file" : "also in " + log
    );
    std::fprintf
    (
        stdout, "\n--> cpmFoam: LIGGGHTS stopped the run: %s\n    (%s; Allrun --resume goes on from the"
        " newest complete restart pair)\n", line.c_str(), where.c_str()
    );
    std::fflush(stdout);
    errorRepeated = true;
}

ssize_t screenWrite(void*, const char* text, size_t size)
{
    for (size_t i = 0; i < size; ++i)
    {
        if (text[i] != '\n') { screenLine += text[i]; continue; }
        reportLine(screenLine);
        screenLine.clear();
    }
    return ssize_t(size);
}

int screenClose(void*)
{
    reportLine(screenLine);
    screenLine.clear();
    return 0;
}

// Unbuffered: Error::one aborts without flushing
FILE* errorScreen()
{
    cookie_io_functions_t io{nullptr, screenWrite, nullptr, screenClose};
    FILE* screen = fopencookie(nullptr, "w", io);
    if (screen) std::setvbuf(screen, nullptr, _IONBF, 0);
    return screen;
}

void reportSilentExit()
{
    if (!insideLiggghts || errorRepeated) return;
    const std::string log(liggghtsLogPath());
    std::fprintf
    (
        stdout, "\n--> cpmFoam: LIGGGHTS ended the process without an ERROR line%s%s\n",
        log.empty() ? "" : "; its log: ", log.c_str()
    );
    std::fflush(stdout);
}
}

namespace Foam
{

class liggghtsInProcess : public dataExchangeModel
{
    LAMMPS_NS::LAMMPS* lmp_;
    bool firstRun_;
    bool readsRestartPair_ = false;   // the script (or a file it includes) names ${cpm_restart_file}
    bool started_ = false;        // a first run has happened
    bool quietSetup_ = false;     // the next first run prints no set-up rows (resume, after a restart write)
    bool printHeader_ = true;     // ... and a thermo header before its rows (not after a restart write)

    //- LIGGGHTS opens its log before it has a screen (-screen none), so a
    //  log it cannot open would abort the run with no text: say it here
    static void checkLogWritable(const char* log)
    {
        if (!Pstream::master()) return;
        FILE* const probe = std::fopen(log, "a");
        if (!probe)
        {
            const int why = errno;
            FatalErrorInFunction
                << "LIGGGHTS cannot open its log " << cwd()/log << ": " << std::strerror(why) << exit(FatalError);
        }
        std::fclose(probe);
    }

    //- Calls what() with LIGGGHTS' log muted. Its screen is errorScreen
    //  anyway, which passes on only ERROR lines, so an error inside what()
    //  still reaches cpmFoam's output, and the muted log (reportLine)
    template<class What>
    void quietly(const What& what)
    {
        FILE* const logfile = lmp_->logfile;
        mutedLogfile = logfile;
        lmp_->logfile = nullptr;
        what();
        lmp_->logfile = logfile;
        mutedLogfile = nullptr;
    }

    //- The thermo row of this step, unless the log has it
    void thermoRow()
    {
        LAMMPS_NS::Output* output = lmp_->output;
        const LAMMPS_NS::bigint step = lmp_->update->ntimestep;
        if (output->last_thermo == step) return;
        lmp_->modify->clearstep_compute();   // as Output::write around thermo
        output->thermo->compute(1);
        output->last_thermo = step;
    }

    //- Length of the open-ended run after the first (1e12 steps)
    static constexpr LAMMPS_NS::bigint openEndedSteps = 1000000000000LL;

    LAMMPS_NS::Fix* property(const char* name, const char* kind) const
    {
        LAMMPS_NS::Fix* f =
            lmp_->modify->find_fix_property(name, "property/atom", kind, 0, 0, "cpmFoam", false);
        if (!f)
        {
            for (int i = 0; i < lmp_->modify->nfix; ++i)
            {
                const LAMMPS_NS::Fix* fix = lmp_->modify->fix[i];
                if (std::string(fix->style) != "couple/cfd/force") continue;
                FatalErrorInFunction
                    << "the LIGGGHTS script's 'fix " << fix->id << " " << lmp_->group->names[fix->igroup] << " couple/cfd/force' is"
                    << " CFDEM's explicit drag coupling (no per-atom " << kind << " '" << name << "'); cpmFoam"
                    << " couples the drag implicitly: write 'fix " << fix->id << " all couple/cfd/force/implicit'"
                    << " instead (docs/cfdem-keywords.md)" << exit(FatalError);
            }
            FatalErrorInFunction
                << "the LIGGGHTS script defines no per-atom " << kind << " '" << name
                << "': in a CPM script 'fix ... cpm ... gas coupled' creates it, in a DEM script"
                << " 'fix ... couple/cfd/force/implicit' does" << exit(FatalError);
        }
        return f;
    }

public:
    TypeName("liggghtsInProcess");

    liggghtsInProcess(const dictionary& couplingDict, const fileName& casePath, const fileName& restartFile)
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
        // A resumed run appends to the log and tells the script, through two
        // index variables, to read_restart instead of creating its particles.
        const bool resume = !restartFile.empty();
        const std::string resumeFlag(resume ? "1" : "0");
        const std::string restartPath(resume ? restartFile : fileName("none"));
        // LIGGGHTS' processor grid follows the gas's decomposition: simple's
        // n (a b c), or LIGGGHTS' own choice ('*') for other methods
        const std::array<std::string, 3> grid(processorGrid(casePath));
        const char* args[] =
        {
            "liggghts", "-log", resume ? "none" : "log.liggghts", "-echo", "none", "-screen", "none",
            "-var", "cpm_resume", resumeFlag.c_str(), "-var", "cpm_restart_file", restartPath.c_str(),
            "-var", "cpm_px", grid[0].c_str(), "-var", "cpm_py", grid[1].c_str(), "-var", "cpm_pz", grid[2].c_str()
        };
        int argc = sizeof(args)/sizeof(args[0]);
        if (!resume) checkLogWritable("log.liggghts");
        lmp_ = new LAMMPS_NS::LAMMPS(argc, const_cast<char**>(args), MPI_COMM_WORLD);
        lmp_->screen = errorScreen();   // its errors reach cpmFoam's output (above)
        reportingLiggghts = lmp_;
        static const bool registered = std::atexit(reportSilentExit) == 0;
        (void)registered;
        if (resume)
        {
            lmp_->input->one("log log.liggghts append");
            quietSetup_ = true;
        }
        Info<< "LIGGGHTS in-process: running " << script.c_str();
        if (resume) Info<< " to resume from " << restartFile.c_str();
        Info<< " (log: log.liggghts)" << endl;
        readsRestartPair_ = namesRestartFile(script, script.path());
        const InLiggghts guard;
        lmp_->input->file(script.c_str());
        const std::string log(liggghtsLogPath());
        if (!log.empty() && fileName(log) != cwd()/"log.liggghts")
        {
            Info<< "LIGGGHTS in-process: the script's log command sends LIGGGHTS' log to " << log.c_str() << endl;
        }
        checkProcessorGrid(grid);
    }

    //- Whether the script or a file it includes (relative to the case's
    //  CFD/, where LIGGGHTS runs, or to the script's folder) names
    //  cpm_restart_file (docs/cpmFoam.md, "Restart")
    static bool namesRestartFile(const fileName& script, const fileName& scriptDir, int depth = 0)
    {
        std::ifstream in(script);
        std::string line;
        while (std::getline(in, line))
        {
            const std::string code(line.substr(0, line.find('#')));
            if (code.find("cpm_restart_file") != std::string::npos) return true;
            std::istringstream words(code);
            std::string command, file;
            if (!(words >> command >> file) || command != "include" || depth > 8) continue;
            for (const fileName& candidate : {fileName(cwd()/file), fileName(scriptDir/file)})
            {
                if (isFile(candidate) && namesRestartFile(candidate, scriptDir, depth + 1)) return true;
            }
        }
        return false;
    }

    bool scriptReadsRestartPair() const override { return readsRestartPair_; }

    //- system/decomposeParDict's simple n (a b c) as LIGGGHTS' processors
    //  arguments; '*' where the method is another (or the run is serial)
    static std::array<std::string, 3> processorGrid(const fileName& casePath)
    {
        std::array<std::string, 3> grid{{"*", "*", "*"}};
        if (!Pstream::parRun()) return grid;
        const fileName file(casePath/"system"/"decomposeParDict");
        if (!isFile(file)) return grid;
        IFstream is(file);
        const dictionary dict(is);
        if (dict.lookupOrDefault<word>("method", "") != "simple") return grid;
        const dictionary& coeffs =
            dict.found("coeffs") ? dict.subDict("coeffs") : dict.optionalSubDict("simpleCoeffs");
        const Vector<label> n(coeffs.get<Vector<label>>("n"));
        for (int d = 0; d < 3; ++d) grid[d] = std::to_string(n[d]);
        return grid;
    }

    //- The gas's simple sub-domains and LIGGGHTS' must be the same boxes
    //  (the halo exchange needs it); another method cannot be matched
    void checkProcessorGrid(const std::array<std::string, 3>& wanted) const
    {
        const int* have = lmp_->comm->procgrid;
        if (wanted[0] == "*")
        {
            if (Pstream::parRun())
            {
                Info<< "LIGGGHTS in-process: processor grid " << have[0] << " x " << have[1] << " x " << have[2]
                    << " (LIGGGHTS' choice: the gas's decomposition is not 'simple')" << endl;
            }
            return;
        }
        const std::string got(std::to_string(have[0]) + " " + std::to_string(have[1]) + " " + std::to_string(have[2]));
        if (got != wanted[0] + " " + wanted[1] + " " + wanted[2])
        {
            FatalErrorInFunction
                << "LIGGGHTS' processor grid is " << got.c_str() << " but system/decomposeParDict splits the gas simple"
                << " n (" << wanted[0].c_str() << " " << wanted[1].c_str() << " " << wanted[2].c_str() << "): the script"
                << " must say 'processors ${cpm_px} ${cpm_py} ${cpm_pz}' (cpmFoam sets them; docs/cpmFoam.md,"
                << " \"Parallel runs\")" << exit(FatalError);
        }
    }

    ~liggghtsInProcess() override
    {
        reportingLiggghts = nullptr;
        delete lmp_;
    }

    double particleTimeStep() const override { return lmp_->update->dt; }

    //- The last step's thermo row, as at the end of any LIGGGHTS run,
    //  unless the script's schedule has just written it; the open-ended run
    //  ends here (whichflag back to 0, as after any run)
    void finish() override
    {
        if (!started_) return;
        thermoRow();
        if (!firstRun_) endOpenEndedRun();   // (a restart write has ended it)
        if (const LAMMPS_NS::FixCPM* cpm = cpmFix())   // as at the end of a run
        {
            cpm->printSafeguards();
            cpm->printHaloTraffic();
        }
    }

    //- The open-ended run ends here (whichflag back to 0, as after any run)
    void endOpenEndedRun()
    {
        lmp_->timer->barrier_stop(TIME_LOOP);
        lmp_->update->whichflag = 0;
    }

    std::int64_t particleStep() const override { return lmp_->update->ntimestep; }

    //- LIGGGHTS' write_restart migrates the atoms to their ranks (its own
    //  comm->exchange) before writing them rank by rank, so a run that
    //  reads the file on as many ranks holds every atom where this one
    //  does, in the same order. The file is written as file.part and renamed.
    void writeRestart(const fileName& file) override
    {
        if (!started_)
        {
            FatalErrorInFunction << "no particle step has run yet" << exit(FatalError);
        }
        if (!firstRun_) endOpenEndedRun();
        const LAMMPS_NS::bigint lastThermo = lmp_->output->last_thermo;
        const std::string part(file + ".part");
        const InLiggghts guard;
        lmp_->input->one(("write_restart " + part).c_str());
        lmp_->output->last_thermo = lastThermo;
        if (Pstream::master() && std::rename(part.c_str(), file.c_str()) != 0)
        {
            FatalErrorInFunction << "cannot rename " << part << " to " << file << exit(FatalError);
        }
        firstRun_ = true;
        quietSetup_ = true;
        printHeader_ = false;
    }

    void run(label nSteps) override
    {
        const InLiggghts guard;
        LAMMPS_NS::Update* update = lmp_->update;
        if (firstRun_)
        {
            firstRun_ = false;
            started_ = true;
            const std::string command("run " + std::to_string(nSteps));
            const bool quiet = quietSetup_;
            if (quiet)
            {
                // the set-up's row is in the log already, the last step's
                // belongs there only on the script's schedule
                quietly([&] { lmp_->input->one(command.c_str()); });
                if (printHeader_) lmp_->output->thermo->header();
                const int every = lmp_->output->thermo_every;
                if (every > 0 && update->ntimestep % every == 0)
                {
                    lmp_->output->last_thermo = -1;
                    thermoRow();
                }
            }
            else
            {
                lmp_->input->one(command.c_str());
            }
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
            quietly([this] { lmp_->output->setup(0); });
            if (!quiet) lmp_->output->thermo->header();
            quietSetup_ = false;
            printHeader_ = true;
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

    long atomId(std::size_t i) const override { return long(lmp_->atom->tag[i]); }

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

    bool subDomain(cpm::SubDomain& sub) const override
    {
        const LAMMPS_NS::Domain* domain = lmp_->domain;
        const LAMMPS_NS::Comm* comm = lmp_->comm;
        for (int a = 0; a < 3; ++a)
        {
            sub.lo[a] = domain->sublo[a];
            sub.hi[a] = domain->subhi[a];
            sub.lowEnd[a] = comm->myloc[a] == 0;
            sub.highEnd[a] = comm->myloc[a] == comm->procgrid[a] - 1;
        }
        return true;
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

    long cpmMeshCells() const override
    {
        const LAMMPS_NS::FixCPM* fix = cpmFix();
        return fix ? fix->meshCells() : -1;
    }

    double cpmMeshVolume() const override
    {
        const LAMMPS_NS::FixCPM* fix = cpmFix();
        return fix ? fix->meshVolume() : -1.0;
    }

    std::vector<particleWall> particleWalls() const override
    {
        std::vector<particleWall> walls;
        LAMMPS_NS::Modify* modify = lmp_->modify;
        for (int f = 0; f < modify->nfix; ++f)
        {
            auto* wallFix = dynamic_cast<LAMMPS_NS::FixWallGran*>(modify->fix[f]);
            if (!wallFix) continue;
            const std::string id(wallFix->id);
            if (!wallFix->is_mesh_wall())
            {
                LAMMPS_NS::PrimitiveWall* primitive = wallFix->primitiveWall();
                if (!primitive) continue;
                particleWall wall;
                wall.name = "wall/gran fix '" + id + "' (primitive)";
                wall.distance = [primitive](const double* p)
                {
                    double x[3] = {p[0], p[1], p[2]}, delta[3];
                    return std::abs(primitive->resolveContact(x, 0.0, delta));   // two-sided, as LIGGGHTS'
                };
                wall.towards = [primitive](const double* p, double* delta)
                {
                    double x[3] = {p[0], p[1], p[2]};
                    primitive->resolveContact(x, 0.0, delta);
                };
                walls.push_back(std::move(wall));
                continue;
            }
            for (int k = 0; k < wallFix->n_meshes(); ++k)
            {
                LAMMPS_NS::FixMeshSurface* surface = wallFix->mesh_list()[k];
                LAMMPS_NS::TriMesh* mesh = surface->triMesh();
                auto triangles = std::make_shared<cpm::SurfaceWall>();
                triangles->shape = cpm::SurfaceShape::Triangles;
                particleWall wall;
                wall.name = "wall/gran fix '" + id + "' (mesh/surface '" + std::string(surface->id) + "')";
                for (int t = 0; t < mesh->sizeLocal(); ++t)
                {
                    double centroid[3] = {0, 0, 0};
                    for (int j = 0; j < 3; ++j)
                    {
                        double node[3];
                        mesh->node_slow(t, j, node);
                        triangles->triangles.insert(triangles->triangles.end(), node, node + 3);
                        for (int d = 0; d < 3; ++d) centroid[d] += node[d]/3.0;
                    }
                    wall.points.insert(wall.points.end(), centroid, centroid + 3);
                }
                wall.distance = [triangles](const double* p)
                {
                    if (triangles->triangles.empty()) return std::numeric_limits<double>::infinity();
                    return cpm::nearestContact(*triangles, cpm::Vec3(p[0], p[1], p[2])).distance;
                };
                walls.push_back(std::move(wall));
            }
        }
        return walls;
    }

    bool particlesMove() const override
    {
        LAMMPS_NS::Modify* modify = lmp_->modify;
        for (int f = 0; f < modify->nfix; ++f)
            if (modify->fix[f]->time_integrate) return true;
        return false;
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
