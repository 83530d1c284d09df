/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmRestart -- the coupled run's restart pairs (docs/cpmFoam.md,
    "Restart").

    At every write time the gas fields go to OpenFOAM's time folder (or
    processorN/<time> in parallel) and the particles to LIGGGHTS' own restart file
    restart/<time>.liggghts; restart/<time>.complete, written last (as
    .part, then renamed), says that the pair is whole. A run whose start
    time is not 0 is a resumed run: it needs that time's .complete, and
    stops with a message naming it otherwise, so a half-written pair is
    never used.

        keepRestarts  2;   // in couplingProperties: the newest pairs whose
                           // particle files are kept (0: all); the time
                           // folders stay as results
\*---------------------------------------------------------------------------*/
#ifndef cpmRestart_H
#define cpmRestart_H

#include "Time.H"
#include "dictionary.H"
#include "fileName.H"

#include <cstdint>

namespace Foam
{

class dataExchangeModel;

class cpmRestart
{
    fileName dir_;                  // <case>/restart
    label keep_;
    bool resuming_;
    // of the pair resumed from
    std::int64_t particleStep_;
    double particles_, initialParticles_;

    void prune() const;
    void removeLaterThan(const Time& runTime) const;

public:
    cpmRestart(const Time& runTime, const dictionary& couplingDict);

    bool resuming() const { return resuming_; }

    //- The particle restart to resume from (empty: a new run)
    fileName particleFile(const Time& runTime) const;

    //- Of the pair resumed from: LIGGGHTS' step, the particle count then
    //  and at the start of the first run
    std::int64_t particleStep() const { return particleStep_; }
    double particles() const { return particles_; }
    double initialParticles() const { return initialParticles_; }

    //- Before the first step, every rank: the case's output folders can be
    //  written, and the disk has room for the run's gas fields and restart
    //  files (docs/cpmFoam.md, "Faults"); stops with a message otherwise.
    //  particles and cells: the global counts
    void checkOutput(const Time& runTime, double particles, double cells) const;

    //- After runTime.write(): the particles' file, then the .complete
    //  marker (every rank calls it)
    void write(const Time& runTime, dataExchangeModel& exchange, double initialParticles) const;

    //- Cuts the rows after time t from a table whose first column is the
    //  time, beyond tolerance (the rows print fewer digits than t has): a
    //  resumed run's postProcessing files continue without repeats
    static void keepRowsUpTo(const fileName& table, scalar t, scalar tolerance);
};

} // End namespace Foam

#endif
