/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmParticleCloud -- the particles as the gas solver sees them.

    Holds the in-process LIGGGHTS (dataExchangeModel) and the model families
    (dragModel, voidFractionModel) selected in constant/couplingProperties
    (in cpmFoam's keywords or CFDEM's: cpmCouplingSettings), and does one
    coupling step:

      1. gas fields (u_f, grad p, eps_f) onto this rank's window of the CPM
         grid, from the ranks that own its cells (cpmGridHalo);
      2. per local atom: trilinear interpolation, drag coefficient K_i,
         fluid velocity and explicit force into LIGGGHTS' per-atom arrays;
      3. LIGGGHTS advances dt_fluid (CPM: 1 step; DEM: N = dt_fluid/dt_DEM);
      4. particles mapped back: eps_s, K_c, K_c U_s and U_s per cell, the
         window's sums added up by the cells' owners.

    Model A: K_i = V_i beta/eps_s, explicit force -V_i grad p (docs/model.md section 2);
    Model B: K_i / eps_f, no explicit force (as CFDEM's modelType B).
    The explicit forces (Model A only) are CFDEM's gradPForce (-V_i grad p,
    the default) and viscForce (V_i div tau).
\*---------------------------------------------------------------------------*/
#ifndef cpmParticleCloud_H
#define cpmParticleCloud_H

#include "fvCFD.H"
#include "cpmMeshGrid.H"
#include "cpmGridHalo.H"
#include "cpmPolyCoupling.H"
#include "dragModel.H"
#include "voidFractionModel.H"
#include "dataExchangeModel.H"
#include "cpmRestart.H"
#include "cpm/collision.hpp"   // cpm::FaceVectorField

#include <chrono>
#include <string>
#include <vector>

namespace Foam
{

class cpmParticleCloud
{
public:
    enum class ModelType { A, B };

private:
    // per cell, gas to particles: u_f (3), minus the explicit force per
    // volume (3: grad p - div tau, without grad p in face mode), eps_f, p in
    // face mode or 0 (padding: 4 SSE2 pairs per cell)
    static constexpr int kGas = 8;
    static constexpr int kMapped = 8;    // per particle, to the gas: V, K, K u (3), V u (3)

    const fvMesh& mesh_;
    const dictionary settings_;         // couplingProperties in cpmFoam's keywords
    ModelType modelType_;
    bool pressureForce_;                // gradPForce: -V_i grad p on each particle
    bool viscousForce_;                 // viscForce: V_i div tau on each particle
    vector buoyancy_;                   // Archimedes: -rho_f g, times V_i on each particle (else 0)
    cpm::FluidProperties fluid_;
    scalar minVoidfraction_;
    label logInterval_;
    // the mesh: a uniform grid (the fast path: grid_, halo_, voidFraction_)
    // or any other (poly_: DEM mode; docs/cpmFoam.md, "Any mesh")
    autoPtr<cpmMeshGrid> grid_;
    autoPtr<cpmGridHalo> halo_;
    autoPtr<voidFractionModel> voidFraction_;
    autoPtr<cpmPolyCoupling> poly_;
    autoPtr<dragModel> drag_;
    cpmRestart restart_;                // before exchange_: it names the file to resume from
    autoPtr<dataExchangeModel> exchange_;
    label particleSteps_;   // particle steps per coupling step

    // Work buffers, kept between steps so that a step allocates nothing
    std::vector<double> gasLocal_;      // 8 per local cell: u_f, grad p - div tau [Pa/m], eps_f, p or 0
    std::vector<double> gasOnGrid_;     // the same on this rank's window of the grid
    std::vector<double> gasAtAtoms_;    // the general path: the same per atom, from its cell
    std::vector<double> perParticle_;   // 8 per atom: V, K, K u, V u
    std::vector<double> cellSums_;      // 8 per window cell
    std::vector<double> ownerSums_;     // 8 per local cell: the totals
    // solidsFractionAtWalls reachable (docs/cpmFoam.md): per local cell the
    // factor 1/prod_a (1 - r/h_a) of the gas' eps_s (1 in the bulk); empty
    // for fold, or until the first mapping knows the mean radius r
    bool reachableWallFraction_;
    std::vector<double> wallFractionFactor_;

    // bookkeeping for the log
    double initialParticles_, lostParticles_;
    label outsideMesh_, couplingSteps_;
    std::chrono::steady_clock::time_point wallStart_;
    double pushSeconds_, particleSeconds_, mapSeconds_;   // where the coupling step's time goes
    double momentumSeconds_, pressureSeconds_;            // the gas solver's parts (addGasSolverTime)
    // the particle code's own timers when coupling began (a script may run
    // steps of its own before; those are not the coupled run's)
    std::vector<std::pair<std::string, double>> partsAtStart_;
    scalar simStart_;

    bool facePressureGradient_ = false;      // pressureGradientAtParticles face
    bool generalPath_ = false;               // meshPath general
    std::vector<double> pressureOnGrid_;     // p (times rho) on the window
    cpm::FaceVectorField pressureFaceGradient_;
    void facePressureGradient(const cpm::Grid& g);

    void chooseMesh();
    void checkCpmGridIsMesh() const;
    void checkParticleWallsMatchMesh() const;   // cpmParticleWallsCheck.C
    void followParticles();
    void checkGasFinite() const;
    label outsideWarned_ = 0;           // the most particles outside the mesh said so far
    void warnParticlesOutsideMesh();
    void checkParticlesFinite();
    void stopWithFieldsWritten(const std::string& what) const;
    void pushToParticles(const volVectorField& U, const volVectorField& gradp, const volScalarField& voidfraction);
    void mapToGrid
    (
        volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs
    );
    //- Archimedes' -rho_f g, from the uniform field constant/<gravityFieldName>
    vector readBuoyancy() const;
    //- wallFractionFactor_ from the particles' mean radius (collective)
    void reachableWallFactors(const localParticles& atoms);

public:
    cpmParticleCloud(const fvMesh& mesh, const dictionary& couplingDict, scalar rho, scalar nu);

    ModelType modelType() const { return modelType_; }
    //- Particle steps per coupling step, and whether LIGGGHTS runs fix cpm
    label particleSteps() const { return particleSteps_; }
    bool cpmMode() const
    {
        std::array<int, 3> cells;
        std::array<double, 3> lo, hi;
        return exchange_->cpmGrid(cells, lo, hi);
    }
    //- The gas' share of Archimedes in Model B, per unit gas mass: the
    //  reaction of -rho_f V_i g summed over a cell is rho_f eps_s g, so the
    //  kinematic momentum equation gains eps_s times this (g); zero in Model
    //  A, where the buoyancy acts on the particles only (CFDEM's pairing)
    vector gasBuoyancyReaction() const
    {
        return modelType_ == ModelType::B ? vector(-buoyancy_/fluid_.density) : vector(Zero);
    }
    dataExchangeModel& exchange() { return exchange_(); }
    double totalParticles() const { return exchange_->totalParticles(); }

    //- A run resumed from a restart pair (docs/cpmFoam.md, "Restart")
    bool resuming() const { return restart_.resuming(); }

    //- div tau / rho_f of the gas velocity U [m/s^2] (kinematic viscosity
    //  nu): the viscForce per particle volume, over rho_f
    static tmp<volVectorField> viscousStressDivergence(const volVectorField& U, scalar nu);

    //- Maps the particles as they are (before the first step)
    void initialise(volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs);

    //- At a write time, after runTime.write(): the particles' restart and
    //  the pair's marker; then the particles mapped again, as the resumed
    //  run maps them (their ranks and order after the restart write)
    void writeRestart(volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs);

    //- One coupling step (see above). U interstitial, grad p kinematic
    //  (of the p the solver has just corrected)
    void evolve
    (
        const volVectorField& U, const volVectorField& gradp,
        volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs
    );

    //- The solver's momentum predictor ran from momentumStart to
    //  pressureStart, its pressure correctors from there to end (for the log)
    void addGasSolverTime
    (
        std::chrono::steady_clock::time_point momentumStart,
        std::chrono::steady_clock::time_point pressureStart,
        std::chrono::steady_clock::time_point end
    )
    {
        momentumSeconds_ += std::chrono::duration<double>(pressureStart - momentumStart).count();
        pressureSeconds_ += std::chrono::duration<double>(end - pressureStart).count();
    }

    //- At the end of the run: the particle code's final output
    void finish() { exchange_->finish(); }

    //- Every logInterval coupling steps, at write times and when forced:
    //  time, speed, ETA, particle counts, wall-time split
    void log(const Time& runTime, bool force = false);
};

} // End namespace Foam

#endif
