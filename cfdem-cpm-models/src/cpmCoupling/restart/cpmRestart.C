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
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
const char* const particleSuffix = ".liggghts";
const char* const completeSuffix = ".complete";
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
    if (!isFile(particleFile(runTime)))
    {
        FatalErrorInFunction
            << marker << " names the particle restart " << particleFile(runTime) << ", which does not exist"
            << exit(FatalError);
    }
}


Foam::fileName Foam::cpmRestart::particleFile(const Time& runTime) const
{
    return resuming_ ? fileName(dir_/runTime.timeName() + particleSuffix) : fileName();
}


void Foam::cpmRestart::write(const Time& runTime, dataExchangeModel& exchange, double initialParticles) const
{
    const fileName base(dir_/runTime.timeName());
    exchange.writeRestart(base + particleSuffix);
    // every rank's fields and particles are written once all ranks are here
    MPI_Barrier(MPI_COMM_WORLD);
    if (Pstream::master())
    {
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
        }
        if (!mv(part, base + completeSuffix))
        {
            FatalErrorInFunction << "cannot rename " << part << " to " << base + completeSuffix << exit(FatalError);
        }
        prune();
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
        const std::string name(f);
        const std::string suffix(completeSuffix);
        if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        {
            continue;
        }
        const word timeName(name.substr(0, name.size() - suffix.size()));
        scalar t;
        if (readScalar(timeName, t)) pairs.emplace_back(t, timeName);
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
