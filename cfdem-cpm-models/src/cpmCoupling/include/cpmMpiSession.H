/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmMpiSession -- MPI for an application that hosts LIGGGHTS.

    With -parallel OpenFOAM's Pstream initialises (and finalises) MPI; a
    serial run has no MPI at all, but LIGGGHTS needs a communicator. Create
    one of these after setRootCase.H: it initialises MPI only if nobody has,
    and finalises only what it initialised. Destroy LIGGGHTS before it.
\*---------------------------------------------------------------------------*/
#ifndef cpmMpiSession_H
#define cpmMpiSession_H

#include <mpi.h>

namespace Foam
{

class cpmMpiSession
{
    bool own_ = false;

public:
    cpmMpiSession()
    {
        int ready = 0;
        MPI_Initialized(&ready);
        own_ = !ready;
        if (own_) MPI_Init(nullptr, nullptr);
    }
    ~cpmMpiSession()
    {
        if (own_) MPI_Finalize();
    }
    cpmMpiSession(const cpmMpiSession&) = delete;
    cpmMpiSession& operator=(const cpmMpiSession&) = delete;
};

} // End namespace Foam

#endif
