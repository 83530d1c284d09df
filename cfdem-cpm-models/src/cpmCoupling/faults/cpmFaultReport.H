/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmFaultReport -- what a floating-point exception says
    (docs/cpmFoam.md, "Faults").

    OpenFOAM traps floating-point exceptions (FOAM_SIGFPE, trapFpe): a NaN
    or Inf produced anywhere in the process, in the gas solver or in
    LIGGGHTS, stops the run at once with a stack trace. This adds, before
    that trace, the rank, the time and particle step, and the part of the
    coupling step that produced it. The handler only formats what was
    stored before (async-signal-safe), then hands over to OpenFOAM's.
    With trapping off, cpmParticleCloud's finite checks stop the run instead.
\*---------------------------------------------------------------------------*/
#ifndef cpmFaultReport_H
#define cpmFaultReport_H

#include <cstdint>

namespace Foam
{
namespace cpmFaultReport
{

//- Chains the report in front of the SIGFPE handler in place (call it
//  after OpenFOAM has set up its own, i.e. after createTime)
void install(int rank);

//- The part of the step now running (a string literal)
void setPhase(const char* phase);

//- The time and particle step now running
void setTime(double t, std::int64_t particleStep);

} // End namespace cpmFaultReport
} // End namespace Foam

#endif
