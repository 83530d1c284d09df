/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmLiggghtsCommands -- CFDEM's constant/liggghtsCommands
    (docs/cfdem-keywords.md):

        liggghtsCommandModels (runLiggghts writeLiggghts);
        writeLiggghtsProps { writeLastOnly off; writeEvery 1; path "../DEM"; writeName "liggghts.restartCFDEM"; overwrite off; }

    runLiggghts is what cpmFoam does at every coupling step. writeLiggghts
    writes LIGGGHTS' restart file (write_restart) where CFDEM writes it,
    with the defaults of CFDEM's writeLiggghts.C: path/writeName ("../DEM"
    and "liggghts.restartCFDEM", relative to the CFD case), at every
    writeEvery-th write time (1), or at the end of the run only
    (writeLastOnly on); with overwrite off (the default) each file gets the
    write time, writeName_<time>. CFDEM's old writeLast stops, as in CFDEM.
    Any other command model stops with its name. Without the file nothing
    is written.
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
    bool writeLastOnly_ = false; // only at the end of the run
    label writeEvery_ = 1;       // every n-th write time
    label writes_ = 0;           // write times seen
    bool overwrite_ = false;     // one file, else one per write time
    fileName path_, name_;

    fileName file(const Time& time) const;

public:
    explicit cpmLiggghtsCommands(const Time& time);

    //- After the write time's restart pair (end: the run's last step)
    void afterWrite(const Time& time, dataExchangeModel& exchange, bool end);
};

} // End namespace Foam

#endif
