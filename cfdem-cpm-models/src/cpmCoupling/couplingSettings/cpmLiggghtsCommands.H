/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmLiggghtsCommands -- CFDEM's constant/liggghtsCommands
    (docs/cfdem-keywords.md):

        liggghtsCommandModels (runLiggghts writeLiggghts);
        writeLiggghtsProps { writeLast on; path "../DEM"; writeName "liggghts.restartCFDEM"; overwrite on; }

    runLiggghts is what cpmFoam does at every coupling step. writeLiggghts
    writes LIGGGHTS' restart file (write_restart) where CFDEM writes it:
    path/writeName (CFDEM's defaults "../DEM" and "liggghts.restartCFDEM",
    relative to the CFD case), at the end of the run (writeLast on, the
    default) or at every write time; with overwrite off each file gets the
    write time, writeName_<time>. Any other command model stops with its
    name. Without the file nothing is written.
\*---------------------------------------------------------------------------*/
#ifndef cpmLiggghtsCommands_H
#define cpmLiggghtsCommands_H

#include "Time.H"
#include "fileName.H"

namespace Foam
{

class dataExchangeModel;

class cpmLiggghtsCommands
{
    bool write_ = false;         // writeLiggghts selected
    bool writeLast_ = true;      // only at the end of the run
    bool overwrite_ = true;      // one file, else one per write time
    fileName path_, name_;

    fileName file(const Time& time) const;

public:
    explicit cpmLiggghtsCommands(const Time& time);

    //- After the write time's restart pair (end: the run's last step)
    void afterWrite(const Time& time, dataExchangeModel& exchange, bool end) const;
};

} // End namespace Foam

#endif
