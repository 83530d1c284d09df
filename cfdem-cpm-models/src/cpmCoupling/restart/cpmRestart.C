/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmRestart (see cpmRestart.H).
\*---------------------------------------------------------------------------*/
#include "cpmRestart.H"
#include "dataExchangeModel.H"

#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"

#include <mpi.h>
#include <sys/statvfs.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
const char* const particleSuffix = ".liggghts";
const char* const completeSuffix = ".complete";

// LIGGGHTS' restart file per particle (measured: 216 B for the coupled
// sphere atoms of cases/tests, more with DEM's contact history)
constexpr double restartBytesPerParticle = 300;

// true if a file can be written in dir (and is removed again)
bool canWriteIn(const Foam::fileName& dir)
{
    if (!Foam::isDir(dir) && !Foam::mkDir(dir)) return false;
    const Foam::fileName probe(dir/".cfdcpm-write-test");
    bool ok;
    {
        std::ofstream os(probe);
        os << "CFD-CPM checks that this folder can be written\n";
        os.flush();
        ok = bool(os);
    }
    Foam::rm(probe);
    return ok;
}

// A restart folder's entry "<time name><.ext>": true, with the time, its
// name and the extension, when the part before the last '.' reads as a time
bool timeOfEntry(const std::string& entry, Foam::scalar& t, Foam::word& timeName, std::string& ext)
{
    const std::string::size_type dot = entry.rfind('.');
    if (dot == std::string::npos) return false;
    timeName = Foam::word(entry.substr(0, dot));
    ext = entry.substr(dot);
    return Foam::readScalar(timeName, t);
}

// free bytes on the disk holding dir; CFDCPM_TEST_FREE_BYTES stands in for
// it in the tests (a full disk cannot be made without privileges)
double freeBytes(const Foam::fileName& dir)
{
    if (const char* test = std::getenv("CFDCPM_TEST_FREE_BYTES")) return std::atof(test);
    struct statvfs fs;
    if (statvfs(dir.c_str(), &fs) != 0) return -1;
    return double(fs.f_bavail)*double(fs.f_frsize);
}
}


Foam::cpmRestart::cpmRestart(const Time& runTime, const dictionary& couplingDict)
:
    dir_(runTime.rootPath()/runTime.globalCaseName()/"restart"),
    keep_(couplingDict.lookupOrDefault<label>("keepRestarts", 2)),
    resuming_(runTime.value() > 0),
    particleStep_(0),
    particles_(0),
    initialParticles_(0)
{
    if (keep_ < 0)
    {
        FatalIOErrorInFunction(couplingDict)
            << "keepRestarts " << keep_ << " is not valid: use 0 (keep all) or a positive count"
            << exit(FatalIOError);
    }
    if (Pstream::master()) mkDir(dir_);
    if (!resuming_) return;
    if (Pstream::master()) removeLaterThan(runTime);
    const word control(runTime.controlDict().get<word>("writeControl"));
    if (control == "runTime" || control == "adjustableRunTime")
    {
        Info<< "cpmRestart: writeControl " << control << " counts the write times from the resumed time "
            << runTime.timeName() << " s; writeControl timeStep keeps the run's schedule across resumes" << endl;
    }

    const fileName marker(dir_/runTime.timeName() + completeSuffix);
    if (!isFile(marker))
    {
        FatalErrorInFunction
            << "the run starts at t = " << runTime.timeName() << " s, but " << marker
            << " does not exist: that time has no complete restart pair (gas fields and particles)."
            << " Resume from the newest time that has one (the case's Allrun --resume picks it), or start at 0"
            << exit(FatalError);
    }
    IFstream is(marker);
    const dictionary d(is);
    particleStep_ = std::int64_t(d.get<scalar>("particleStep"));
    particles_ = d.get<scalar>("particles");
    initialParticles_ = d.get<scalar>("initialParticles");
    // The stopped run's clock, to the last bit: OpenFOAM starts the resumed
    // one at the time folder's value (0.05), where the stopped one held the
    // sum of its steps (0.050000000000000037), which a boundary condition
    // that is a function of time would see. The time's name stays.
    const scalar clock = d.get<scalar>("time");
    if (clock != runTime.value() && mag(clock - runTime.value()) < 0.5*runTime.deltaTValue())
    {
        const_cast<Time&>(runTime).setTime(clock, runTime.timeIndex());
    }
    if (!isFile(particleFile(runTime)))
    {
        FatalErrorInFunction
            << marker << " names the particle restart " << particleFile(runTime) << ", which does not exist"
            << exit(FatalError);
    }
}


void Foam::cpmRestart::checkOutput(const Time& runTime, double particles, double cells) const
{
    // every rank its own time folders' parent (processorN in parallel)
    const fileName caseDir(runTime.rootPath()/runTime.globalCaseName());
    std::vector<fileName> dirs{runTime.path()};
    if (Pstream::master())
    {
        dirs.push_back(dir_);
        dirs.push_back(caseDir/"postProcessing");
    }
    label unwritable = 0;
    for (const fileName& d : dirs)
    {
        if (!canWriteIn(d))
        {
            Pout<< "cpmFoam: cannot write in " << d << endl;
            ++unwritable;
        }
    }
    if (returnReduce(unwritable, sumOp<label>()) > 0)
    {
        FatalErrorInFunction
            << "the run could not write its results: a folder above cannot be written (permissions, a file of"
            << " that name, a read-only or full disk); nothing has been run" << exit(FatalError);
    }

    // what the run writes: gas fields at every write time (U, p, phi,
    // voidfraction, Us, Ksl: about 12 values per cell) and the newest
    // particle restart files; the scripts' own dumps come on top
    const dictionary& control = runTime.controlDict();
    const word writeControl(control.get<word>("writeControl"));
    scalar interval = control.get<scalar>("writeInterval");
    if (writeControl == "timeStep") interval *= runTime.deltaTValue();
    else if (writeControl != "runTime" && writeControl != "adjustableRunTime") return;   // clock-based: unknown
    const scalar span = runTime.endTime().value() - runTime.value();
    const double writes = std::ceil(span/max(interval, SMALL)) + 1;   // + the pair at the end time
    const double bytesPerValue = runTime.writeFormat() == IOstream::BINARY ? 8 : IOstream::defaultPrecision() + 7;
    const double fieldBytes = 12*cells*bytesPerValue;
    const double particleBytes = restartBytesPerParticle*particles;
    const double files = keep_ == 0 ? writes : std::min(writes, double(keep_ + 1));
    const double need = writes*fieldBytes + files*particleBytes;
    const double have = Pstream::master() ? freeBytes(dir_) : 0;
    if (Pstream::master() && have >= 0 && have < need)
    {
        const double MB = 1e6;
        FatalErrorInFunction
            << "the disk holding " << dir_ << " has " << have/MB << " MB free, and this run writes about "
            << need/MB << " MB (" << writes << " write times of " << fieldBytes/MB << " MB of gas fields, "
            << files << " particle restart files of " << particleBytes/MB << " MB), besides the scripts' dumps:"
            << " free some space, write less often (writeInterval) or keep fewer restarts (keepRestarts);"
            << " nothing has been run" << exit(FatalError);
    }
}


Foam::fileName Foam::cpmRestart::particleFile(const Time& runTime) const
{
    return resuming_ ? fileName(dir_/runTime.timeName() + particleSuffix) : fileName();
}


void Foam::cpmRestart::write(const Time& runTime, dataExchangeModel& exchange, double initialParticles) const
{
    if (exchange.totalParticles() == 0)
    {
        // LIGGGHTS' set-up stops on an empty granular system ("Atom types
        // must start from 1"): there is nothing to resume
        Info<< "cpmFoam: no particles left: no restart pair at t = " << runTime.timeName() << " s" << endl;
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    const fileName base(dir_/runTime.timeName());
    if (Pstream::master()) rm(base + completeSuffix);   // a pair of this time is rewritten: not complete meanwhile
    exchange.writeRestart(base + particleSuffix);
    // every rank's fields and particles are written once all ranks are here
    MPI_Barrier(MPI_COMM_WORLD);
    if (Pstream::master())
    {
        // LIGGGHTS' write_restart does not check its writes: a file cut
        // short by a full disk shows as no room left after it
        const double room = freeBytes(dir_);
        if (fileSize(base + particleSuffix) <= 0 || (room >= 0 && room < 1e6))
        {
            FatalErrorInFunction
                << "the particles' restart " << base + particleSuffix << " was not written (a full disk?):"
                << " no restart pair at t = " << runTime.timeName() << " s" << exit(FatalError);
        }
        const fileName part(base + completeSuffix + ".part");
        {
            OFstream os(part);
            os.precision(17);
            os  << "// CFD-CPM restart pair (docs/cpmFoam.md, \"Restart\"): gas fields in the time folder "
                << runTime.timeName() << ", particles in " << runTime.timeName() << particleSuffix << nl
                << "time             " << runTime.value() << ";" << nl
                << "particleStep     " << exchange.particleStep() << ";" << nl
                << "particles        " << exchange.totalParticles() << ";" << nl
                << "initialParticles " << initialParticles << ";" << nl;
            os.flush();
            if (!os.good())
            {
                FatalErrorInFunction
                    << "cannot write " << part << " (a full disk?): no restart pair at t = " << runTime.timeName()
                    << " s" << exit(FatalError);
            }
        }
        if (!mv(part, base + completeSuffix))
        {
            FatalErrorInFunction << "cannot rename " << part << " to " << base + completeSuffix << exit(FatalError);
        }
        prune();
        Info<< "cpmFoam: restart pair at t = " << runTime.timeName() << " s: particles "
            << fileSize(base + particleSuffix)/1e6 << " MB in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s" << endl;
    }
}


// An older pair resumed: the abandoned run's later pairs are no longer this
// run's, and its writes at those times would overwrite their fields under
// a marker that still said complete.
void Foam::cpmRestart::removeLaterThan(const Time& runTime) const
{
    for (const fileName& f : readDir(dir_, fileName::FILE))
    {
        scalar t;
        word timeName;
        std::string ext;
        if (timeOfEntry(f, t, timeName, ext) && t > runTime.value() + 0.5*runTime.deltaTValue())
        {
            Info<< "cpmRestart: removing " << dir_/f << " (later than the resumed time)" << endl;
            rm(dir_/f);
        }
    }
}


// The newest keep_ pairs stay; of an older one the marker goes first, so
// that a pair is never marked complete without its particle file.
void Foam::cpmRestart::prune() const
{
    if (keep_ == 0) return;
    std::vector<std::pair<scalar, word>> pairs;
    for (const fileName& f : readDir(dir_, fileName::FILE))
    {
        scalar t;
        word timeName;
        std::string ext;
        if (timeOfEntry(f, t, timeName, ext) && ext == completeSuffix) pairs.emplace_back(t, timeName);
    }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t k = 0; k + keep_ < pairs.size(); ++k)
    {
        rm(dir_/pairs[k].second + completeSuffix);
        rm(dir_/pairs[k].second + particleSuffix);
    }
}


void Foam::cpmRestart::keepRowsUpTo(const fileName& table, scalar t, scalar tolerance)
{
    std::ifstream in(table);
    if (!in) return;
    std::ostringstream kept;
    std::string line;
    while (std::getline(in, line))
    {
        std::istringstream row(line);
        double rowTime;
        const bool comment = line.empty() || line[0] == '#';
        if (comment || !(row >> rowTime) || rowTime <= t + tolerance) kept << line << '\n';
    }
    in.close();
    std::ofstream out(table, std::ios::trunc);
    out << kept.str();
    if (!out)
    {
        FatalErrorInFunction << "cannot rewrite " << table << exit(FatalError);
    }
}
