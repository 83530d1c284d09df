/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmCouplingSettings -- constant/couplingProperties in cpmFoam's
    own keywords.

    A couplingProperties file may use cpmFoam's keywords or CFDEM's
    (docs/cfdem-keywords.md has the table):

        forceModels (gradPForce viscForce KochHillDrag);  ->  dragModel KochHillDrag;
                                                              explicitForces (gradPForce viscForce);
        momCoupleModels (implicitCouple);                 ->  (cpmFoam's drag is implicit)
        couplingInterval 100;                             ->  checked: deltaT = 100 DEM steps
        dataExchangeModel twoWayMPI;
        twoWayMPIProps { liggghtsPath "../DEM/in.run"; }  ->  liggghtsInProcessProps { liggghtsScript ...; }
        dividedProps { alphaMin 0.3; }                    ->  minVoidfraction 0.3;
        locateModel engine;                               ->  (the cell that holds the centre: the
                                                              uniform grid's, the one a search finds)

    read() returns a dictionary with cpmFoam's keywords only, which is what
    the particle cloud and its model families read. It stops with a message
    that names the keyword when a key is neither cpmFoam's nor a CFDEM one
    it understands, or when it names a CFDEM model cpmFoam does not have,
    and says what to use instead.
\*---------------------------------------------------------------------------*/
#ifndef cpmCouplingSettings_H
#define cpmCouplingSettings_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{

namespace cpmCouplingSettings
{
    //- couplingProperties translated into cpmFoam's keywords (see above)
    dictionary read(const dictionary& couplingProperties);

    //- The explicit per-particle forces read() chose (gradPForce, viscForce)
    bool hasExplicitForce(const dictionary& settings, const word& force);
}

} // End namespace Foam

#endif
