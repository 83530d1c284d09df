/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmParticleCloud's stops on a fault (docs/cpmFoam.md, "Faults"):
    a non-finite gas field or particle, the fields written before the stop.
\*---------------------------------------------------------------------------*/
#include "cpmParticleCloud.H"
#include "globalIndex.H"

#include <algorithm>
#include <cmath>
#include <sstream>

// A NaN or Inf stops the run at once (docs/cpmFoam.md, "Faults"): every rank
// checks its window, and all stop with the first bad cell (global index).
void Foam::cpmParticleCloud::checkGasFinite() const
{
    static const char* const names[kGas] =
        {"U", "U", "U", "grad p (or div tau)", "grad p (or div tau)", "grad p (or div tau)", "voidfraction", "p"};
    // the window of the grid, or (the general path) this rank's cells
    const std::vector<double>& gas = halo_.valid() ? gasOnGrid_ : gasLocal_;
    const auto bad = std::find_if_not(gas.begin(), gas.end(), [](double v) { return std::isfinite(v); });
    label first = labelMax;
    if (bad != gas.end())
    {
        const std::size_t k = std::size_t(bad - gas.begin());
        const label cell = halo_.valid() ? halo_->globalIndex(k/kGas) : globalIndex(mesh_.nCells()).toGlobal(label(k/kGas));
        first = label(kGas)*cell + label(k % kGas);
    }
    reduce(first, minOp<label>());
    if (first == labelMax) return;
    std::ostringstream what;
    what << "non-finite gas field " << names[first % kGas] << " in cell " << first/kGas
         << " (global index) before the particle step at t = " << mesh_.time().timeName()
         << " s: the gas solver diverged (check the time step, the boundary conditions, minVoidfraction)";
    stopWithFieldsWritten(what.str());
}


// Each rank checks its own atoms; the rank that has a bad one says which.
void Foam::cpmParticleCloud::checkParticlesFinite()
{
    localParticles atoms = exchange_->particles();
    label bad = 0;
    for (std::size_t i = 0; i < atoms.size(); ++i)
    {
        const double* x = atoms.position.at(i);
        const double* v = atoms.velocity.at(i);
        bool finite = true;
        for (int d = 0; d < 3; ++d) finite = finite && std::isfinite(x[d]) && std::isfinite(v[d]);
        if (!finite && bad++ == 0)
        {
            Pout<< "cpmFoam: rank " << Pstream::myProcNo() << ": atom " << exchange_->atomId(i)
                << " has position (" << x[0] << " " << x[1] << " " << x[2] << ") and velocity ("
                << v[0] << " " << v[1] << " " << v[2] << ") after particle step " << exchange_->particleStep()
                << endl;
        }
    }
    const label badAnywhere = returnReduce(bad, sumOp<label>());
    if (badAnywhere == 0) return;
    const label firstRank = returnReduce(bad > 0 ? Pstream::myProcNo() : Pstream::nProcs(), minOp<label>());
    std::ostringstream what;
    what << badAnywhere << " particle(s) with a non-finite position or velocity after particle step "
         << exchange_->particleStep() << " (t = " << mesh_.time().timeName() << " s), the first on rank "
         << firstRank << " (its line above names the atom): check the particle time step and the forces";
    stopWithFieldsWritten(what.str());
}


// What the run has goes to disk (the gas fields of this time, not a restart
// pair: the particles may be bad), then every rank stops.
void Foam::cpmParticleCloud::stopWithFieldsWritten(const std::string& what) const
{
    Time& runTime = const_cast<Time&>(mesh_.time());   // the fields are the solver's; writing them is all this does
    runTime.writeNow();
    FatalErrorInFunction
        << what.c_str() << ". The gas fields of t = " << runTime.timeName() << " s are written for inspection;"
        << " resume from the newest complete restart pair (Allrun --resume)" << exit(FatalError);
}


// The general path: a particle in no cell is between the mesh's walls and
// LIGGGHTS' box, where no gas is (a wall the mesh has and the particle
// script does not). Said when the count first reaches a new high, never silent.
void Foam::cpmParticleCloud::warnParticlesOutsideMesh()
{
    if (outsideMesh_ <= outsideWarned_) return;
    outsideWarned_ = outsideMesh_;
    WarningInFunction
        << outsideMesh_ << " particle(s) are in no cell of the mesh at t = " << mesh_.time().timeName()
        << " s: they are inside LIGGGHTS' box but outside the mesh's walls, so they get no drag and are not mapped."
        << " Give the particle script the mesh's walls (for a cylinder: fix wall/gran ... primitive zcylinder R 0 0;"
        << " a mesh's own surface: fix mesh/surface with the patch's STL), or insert the particles inside them"
        << endl;
}
