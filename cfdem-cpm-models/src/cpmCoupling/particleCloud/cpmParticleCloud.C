/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmParticleCloud (see cpmParticleCloud.H).
\*---------------------------------------------------------------------------*/
#include "cpmParticleCloud.H"
#include "uniformDimensionedFields.H"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cpmFaultReport.H"
#include "cpmCouplingSettings.H"
#include "fvc.H"
#include "cpm/grid.hpp"
#include "cpm/mapping.hpp"
#include "cpm/walls.hpp"


Foam::cpmParticleCloud::cpmParticleCloud
(
    const fvMesh& mesh,
    const dictionary& couplingDict,
    scalar rho,
    scalar nu
)
:
    mesh_(mesh),
    settings_(cpmCouplingSettings::read(couplingDict)),
    modelType_(ModelType::A),
    pressureForce_(cpmCouplingSettings::hasExplicitForce(settings_, "gradPForce")),
    viscousForce_(cpmCouplingSettings::hasExplicitForce(settings_, "viscForce")),
    buoyancy_(Zero),
    minVoidfraction_(settings_.lookupOrDefault<scalar>("minVoidfraction", 0.3)),
    logInterval_(settings_.lookupOrDefault<label>("logInterval", 10)),
    reachableWallFraction_(false),
    drag_(dragModel::New(settings_)),
    restart_(mesh.time(), settings_),
    exchange_
    (
        dataExchangeModel::New
        (
            settings_, mesh.time().rootPath()/mesh.time().globalCaseName(), restart_.particleFile(mesh.time())
        )
    ),
    particleSteps_(1),
    initialParticles_(0),
    lostParticles_(0),
    outsideMesh_(0),
    couplingSteps_(0),
    wallStart_(std::chrono::steady_clock::now()),
    pushSeconds_(0),
    particleSeconds_(0),
    mapSeconds_(0),
    momentumSeconds_(0),
    pressureSeconds_(0),
    simStart_(mesh.time().value())
{
    {
        // a keyword with two values: true for the second, a stop naming both for any other
        const auto second = [&](const word& key, const word& first, const word& other)
        {
            const word value(settings_.lookupOrDefault<word>(key, first));
            if (value != first && value != other)
                FatalIOErrorInFunction(couplingDict)
                    << key << " " << value << " is not valid: use " << first << " or " << other
                    << exit(FatalIOError);
            return value == other;
        };
        // docs/cpmFoam.md "Choices": grad p at the particles from the cell
        // values (Gauss, interpolated trilinearly) or from the face
        // differences of p, interpolated as fix cpm interpolates grad p_s
        facePressureGradient_ = second("pressureGradientAtParticles", "cell", "face");
        // the gas' eps_s in wall cells, the folded mapping or that over the
        // cells' reachable fraction (the solids stress's wall_fraction
        // reachable of fix cpm, docs/model.md section 4)
        reachableWallFraction_ = second("solidsFractionAtWalls", "fold", "reachable");
        generalPath_ = second("meshPath", "auto", "general");   // general: also on a uniform mesh ("Any mesh")
    }
    const word type(settings_.get<word>("modelType"));
    if (type == "A") modelType_ = ModelType::A;
    else if (type == "B") modelType_ = ModelType::B;
    else
    {
        FatalIOErrorInFunction(couplingDict)
            << "modelType " << type << " is not valid: use A or B" << exit(FatalIOError);
    }
    fluid_.density = rho;
    fluid_.viscosity = rho*nu;
    if (cpmCouplingSettings::hasExplicitForce(settings_, "Archimedes")) buoyancy_ = readBuoyancy();
    if (!settings_.found("minVoidfraction"))
    {
        Info<< "cpmParticleCloud: minVoidfraction " << minVoidfraction_ << " (cpmFoam's default; CFDEM's alphaMin"
            << " in a voidfraction model's Props defaults to 0.1)" << endl;
    }

    // DEM runs N particle steps per fluid step; CPM runs one.
    const scalar dtFluid = mesh.time().deltaTValue();
    const double dtParticle = exchange_->particleTimeStep();
    const double ratio = dtFluid/dtParticle;
    particleSteps_ = label(std::lround(ratio));
    if (particleSteps_ < 1 || std::abs(ratio - particleSteps_) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "the fluid time step " << dtFluid << " s is not a whole multiple of the"
            << " LIGGGHTS time step " << dtParticle << " s" << exit(FatalError);
    }
    // CFDEM's couplingInterval: the DEM steps per coupling step, which
    // cpmFoam takes from the two time steps; a file that says it must agree
    if (settings_.found("couplingInterval") && settings_.get<label>("couplingInterval") != particleSteps_)
    {
        FatalIOErrorInFunction(couplingDict)
            << "couplingInterval " << settings_.get<label>("couplingInterval") << " (particle steps per coupling"
            << " step) but the fluid time step " << dtFluid << " s is " << particleSteps_ << " LIGGGHTS steps of "
            << dtParticle << " s: set deltaT in system/controlDict to couplingInterval x the LIGGGHTS timestep"
            << exit(FatalIOError);
    }
    chooseMesh();
    checkCpmGridIsMesh();
    checkParticleWallsMatchMesh();
    if (halo_.valid())
    {
        cpm::SubDomain sub;   // default: the whole grid
        exchange_->subDomain(sub);
        halo_->plan(sub, 1);
    }
    initialParticles_ = exchange_->totalParticles();
    restart_.checkOutput(mesh.time(), initialParticles_, returnReduce(double(mesh.nCells()), sumOp<double>()));
    const bool ownRestart =   // CFDEM's way to go on: the script read its own restart
        restart_.resuming() && !exchange_->scriptReadsRestartPair()
     && exchange_->particleStep() >= restart_.particleStep() && initialParticles_ == restart_.particles();
    if (ownRestart)
    {
        // (writeLiggghts' file, at least as new as the pair) and may run steps of
        // its own (its final `run 1`); one that created its particles, or read an
        // older state, is stopped below
        Info<< "cpmParticleCloud: starting at t = " << mesh.time().timeName() << " s with the script's own "
            << initialParticles_ << " particles at step " << exchange_->particleStep() << " (it does not read"
            << " ${cpm_restart_file}; cpmFoam's restart pair there, " << restart_.particles() << " at step "
            << restart_.particleStep() << ", is not used: docs/cpmFoam.md, \"Restart\")" << endl;
    }
    else if (restart_.resuming())
    {
        const fileName file(restart_.particleFile(mesh.time()));
        if
        (
            exchange_->scriptReadsRestartPair() && initialParticles_ == restart_.particles()
         && exchange_->particleStep() > restart_.particleStep()
        )
        {
            // it read the pair, then ran steps of its own (CFDEM's final `run 1`)
            FatalErrorInFunction
                << "resuming at t = " << mesh.time().timeName() << " s: the particle script read " << file
                << " (step " << restart_.particleStep() << ") and then ran "
                << exchange_->particleStep() - restart_.particleStep() << " step(s) of its own before the coupling,"
                << " so the particles are no longer where the gas of that time has them. Give its `run` after"
                << " read_restart (CFDEM's final `run 1`) 0 steps, or skip it when cpm_resume is 1"
                << " (docs/cpmFoam.md, \"Restart\")" << exit(FatalError);
        }
        if (exchange_->particleStep() != restart_.particleStep() || initialParticles_ != restart_.particles())
        {
            FatalErrorInFunction
                << "resuming at t = " << mesh.time().timeName() << " s: the particle script holds "
                << initialParticles_ << " particles at step " << exchange_->particleStep() << ", the restart pair "
                << restart_.particles() << " at step " << restart_.particleStep() << ". The script must read "
                << file << " with 'read_restart ${cpm_restart_file}' when cpm_resume is 1, instead of"
                << " creating its particles (docs/cpmFoam.md, \"Restart\")" << exit(FatalError);
        }
        initialParticles_ = restart_.initialParticles();
        lostParticles_ = initialParticles_ - restart_.particles();
        Info<< "cpmParticleCloud: resuming at t = " << mesh.time().timeName() << " s, particle step "
            << restart_.particleStep() << ", from " << file.c_str() << " (" << lostParticles_ << " lost before)" << endl;
    }
    Info<< "cpmParticleCloud: modelType " << type << ", " << initialParticles_ << " particles, ";
    if (grid_.valid())
        Info<< "grid " << grid_->grid().cells(0) << " x " << grid_->grid().cells(1) << " x " << grid_->grid().cells(2);
    else
        Info<< poly_->summary().c_str();
    Info<< ", " << particleSteps_ << " particle step(s) of " << dtParticle << " s per fluid step" << endl;
}


// The uniform grid's fast path, or (DEM mode) the general one on any mesh
void Foam::cpmParticleCloud::chooseMesh()
{
    std::string why = "meshPath general asks for the general path";
    const bool cpmOnMesh = exchange_->cpmMeshCells() >= 0;   // fix cpm ... mesh DIR: its own cells
    if (cpmOnMesh) why = "fix cpm runs on the mesh itself (its keyword 'mesh')";
    if (!generalPath_ && !cpmOnMesh && cpmMeshGrid::uniformGrid(mesh_, &why))
    {
        grid_.reset(new cpmMeshGrid(mesh_));
        halo_.reset(new cpmGridHalo(grid_()));   // before the model: its window grid is the model's
        voidFraction_ = voidFractionModel::New(settings_, halo_->windowGrid());
        return;
    }
    const char* const needs = cpmMode() && !cpmOnMesh ? "fix cpm on its uniform grid (fix cpm cells NX NY NZ)"
        : reachableWallFraction_ ? "solidsFractionAtWalls reachable"
        : facePressureGradient_ ? "pressureGradientAtParticles face" : nullptr;
    if (needs && cpmOnMesh)
    {
        FatalErrorInFunction
            << needs << " needs the uniform grid's fast path, which the coupling does not take when fix cpm runs on"
            << " the mesh (its keyword 'mesh'): use solidsFractionAtWalls fold and pressureGradientAtParticles cell"
            << " (docs/cpmFoam.md, \"Any mesh\")" << exit(FatalError);
    }
    if (needs)
    {
        FatalErrorInFunction
            << needs << " needs a uniform Cartesian mesh, and " << why.c_str() << ". particleMode dem with"
            << " solidsFractionAtWalls fold and pressureGradientAtParticles cell runs on any mesh, and so does"
            << " fix cpm with 'mesh ../CFD/constant/polyMesh' and its walls as 'surface primitive ...'"
            << " (docs/cpmFoam.md, \"Any mesh\")" << exit(FatalError);
    }
    poly_.reset(new cpmPolyCoupling(mesh_, settings_.lookupOrDefault<word>("voidFractionModel", "trilinear")));
    Info<< "cpmParticleCloud: " << why.c_str() << ", so the coupling takes the general path" << endl;
}


// fix cpm and the gas must map eps_s on the same grid (or mesh).
void Foam::cpmParticleCloud::checkCpmGridIsMesh() const
{
    const long meshCells = exchange_->cpmMeshCells();
    if (meshCells >= 0)
    {
        const label cfdCells = returnReduce(mesh_.nCells(), sumOp<label>());
        const double cfdVolume = gSum(mesh_.V()), cpmVolume = exchange_->cpmMeshVolume();
        if (meshCells != long(cfdCells) || std::abs(cpmVolume - cfdVolume) > 1e-9*cfdVolume)
        {
            FatalErrorInFunction
                << "fix cpm's mesh has " << meshCells << " cells of " << cpmVolume << " m^3 in all, the CFD mesh "
                << cfdCells << " of " << cfdVolume << " m^3: give fix cpm the CFD case's own mesh"
                << " (mesh ../CFD/constant/polyMesh)" << exit(FatalError);
        }
        return;
    }
    std::array<int, 3> cells;
    std::array<double, 3> lo, hi;
    if (!exchange_->cpmGrid(cells, lo, hi)) return;   // DEM script: no fix cpm
    const cpm::Grid& g = grid_->grid();
    bool same = true;
    for (int d = 0; d < 3; ++d)
    {
        const double tol = 1e-6*(g.hi(d) - g.lo(d));
        same = same && cells[d] == g.cells(d) && std::abs(lo[d] - g.lo(d)) <= tol && std::abs(hi[d] - g.hi(d)) <= tol;
    }
    if (!same)
    {
        FatalErrorInFunction
            << "the grid of fix cpm (" << cells[0] << " x " << cells[1] << " x " << cells[2] << " cells over ["
            << lo[0] << ", " << hi[0] << "] x [" << lo[1] << ", " << hi[1] << "] x [" << lo[2] << ", " << hi[2]
            << "]) is not the CFD mesh (" << g.cells(0) << " x " << g.cells(1) << " x " << g.cells(2)
            << " cells over [" << g.lo(0) << ", " << g.hi(0) << "] x [" << g.lo(1) << ", " << g.hi(1) << "] x ["
            << g.lo(2) << ", " << g.hi(2) << "]): set 'cells' and the box (or 'bounds') of fix cpm to the mesh's"
            << exit(FatalError);
    }
}


// The window follows the particles (docs/parallel.md): re-planned when one
// is further outside its sub-domain than the margin, or a sub-domain moved.
void Foam::cpmParticleCloud::followParticles()
{
    if (!halo_.valid()) return;   // the general path sends each atom where its cells are
    cpm::SubDomain sub;
    exchange_->subDomain(sub);
    localParticles atoms = exchange_->particles();
    const int margin = halo_->marginNeeded(sub, atoms.size() ? atoms.position.at(0) : nullptr, atoms.size());
    if (margin > 0) halo_->plan(sub, margin);
}


void Foam::cpmParticleCloud::pushToParticles
(
    const volVectorField& U,
    const volVectorField& gradp,
    const volScalarField& voidfraction
)
{
    // grad p is kinematic (p/rho_f), as in OpenFOAM's incompressible solvers
    const scalar rho = fluid_.density;
    // slots 3-5: minus the explicit force per particle volume [Pa/m]
    // (gradPForce: grad p, from the cells or, in face mode, added at the
    // particle below; viscForce: - div tau)
    const bool cellPressureForce = pressureForce_ && !facePressureGradient_;
    tmp<volVectorField> divTau;
    if (viscousForce_) divTau = viscousStressDivergence(U, fluid_.viscosity/rho);
    const vectorField* viscous = viscousForce_ ? &divTau().primitiveField() : nullptr;
    gasLocal_.resize(kGas*mesh_.nCells());
    forAll(U, celli)
    {
        double* v = &gasLocal_[kGas*celli];
        for (direction d = 0; d < 3; ++d)
        {
            v[d] = U[celli][d];
            v[3 + d] = cellPressureForce ? rho*gradp[celli][d] : 0.0;
            if (viscous) v[3 + d] -= rho*(*viscous)[celli][d];
        }
        v[6] = voidfraction[celli];
        v[7] = 0;
    }
    if (facePressureGradient_)
    {
        const volScalarField& p = mesh_.lookupObject<volScalarField>("p");
        forAll(p, celli) gasLocal_[kGas*celli + 7] = rho*p[celli];
    }
    localParticles atoms = exchange_->particles();
    const double* faceGradient[3] = {nullptr, nullptr, nullptr};
    if (poly_.valid())   // the gas of each atom's cell, from the rank that holds it
    {
        checkGasFinite();
        gasAtAtoms_.resize(kGas*atoms.size());
        outsideMesh_ = returnReduce(poly_->gasAtParticles(gasLocal_.data(), kGas, atoms.size(), gasAtAtoms_.data()),
                                    sumOp<label>());
        warnParticlesOutsideMesh();
    }
    else
    {
        // the window was fitted to these positions in the last mapToGrid()
        // (nothing moves the atoms between it and this push)
        halo_->toWindow(gasLocal_.data(), kGas, gasOnGrid_);
        checkGasFinite();
        if (facePressureGradient_ && pressureForce_)
        {
            facePressureGradient(halo_->windowGrid());
            pressureFaceGradient_.pointers(faceGradient);
        }
    }
    for (std::size_t i = 0; i < atoms.size(); ++i)
    {
        double gas[kGas];
        if (poly_.valid())
        {
            std::copy_n(&gasAtAtoms_[kGas*i], kGas, gas);   // eps_f 0: in no cell, no drag below
        }
        else
        {
            const cpm::Grid& g = halo_->windowGrid();
            const cpm::ParticleStencil s = cpm::computeStencil(g, atoms.position.at(i));
            cpm::interpolateFixed<kGas>(g, s, gasOnGrid_.data(), gas);   // docs/model.md section 4
            if (facePressureGradient_ && pressureForce_)
            {
                const cpm::Vec3 gradP = cpm::interpolateFaceVector(g, s, faceGradient);
                for (direction d = 0; d < 3; ++d) gas[3 + d] += gradP[d];
            }
        }
        const double* v = atoms.velocity.at(i);
        const double slip = std::sqrt
        (
            (gas[0] - v[0])*(gas[0] - v[0]) + (gas[1] - v[1])*(gas[1] - v[1]) + (gas[2] - v[2])*(gas[2] - v[2])
        );
        cpm::DragInput in;
        in.epsF = gas[6];
        in.slip = slip;
        in.diameter = 2.0*atoms.radius[i];
        in.fluid = fluid_;
        const double volume = cpm::sphereVolume(atoms.radius[i]);
        double K = gas[6] > 0 ? drag_->coefficient(volume, in) : 0.0;   // docs/model.md section 3
        double* uf = atoms.fluidVelocity.at(i);
        double* force = atoms.explicitForce.at(i);
        for (direction d = 0; d < 3; ++d)
        {
            uf[d] = gas[d];
            force[d] = volume*(buoyancy_[d] - gas[3 + d]);   // docs/model.md section 2 (0 without explicit forces)
        }
        if (modelType_ == ModelType::B) K /= std::max(gas[6], minVoidfraction_);
        atoms.dragCoefficient[i] = K;
    }
}


Foam::vector Foam::cpmParticleCloud::readBuoyancy() const
{
    const word name(settings_.subOrEmptyDict("ArchimedesProps").lookupOrDefault<word>("gravityFieldName", "g"));
    IOobject io(name, mesh_.time().constant(), mesh_, IOobject::MUST_READ, IOobject::NO_WRITE, false);
    if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        FatalErrorInFunction
            << "forceModels Archimedes needs the gravity constant/" << name << " (a uniformDimensionedVectorField,"
            << " as CFDEM's cases have it; ArchimedesProps gravityFieldName names it)" << exit(FatalError);
    }
    const uniformDimensionedVectorField g(io);
    if (g.dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << io.objectPath() << " has dimensions " << g.dimensions() << ", not an acceleration's" << exit(FatalError);
    }
    const vector buoyancy(-fluid_.density*g.value());
    Info<< "cpmParticleCloud: Archimedes: -rho_f V_i g = V_i " << buoyancy << " N/m^3 on each particle (g from "
        << io.objectPath() << "; the gas equation has no gravity, so gradPForce holds no buoyancy)" << endl;
    return buoyancy;
}


// CFDEM's viscForce per particle volume is div tau (times rho_f): tau of the
// interstitial u_f, discretised as the gas's own stress term (the same
// fvSchemes entries), without eps_f (docs/cfdem-keywords.md)
Foam::tmp<Foam::volVectorField> Foam::cpmParticleCloud::viscousStressDivergence
(
    const volVectorField& U,
    scalar nu
)
{
    const dimensionedScalar viscosity("nu", dimViscosity, nu);
    return fvc::laplacian(viscosity, U, "laplacian((pressureWeight*nu),U)")
         + fvc::div(viscosity*dev2(T(fvc::grad(U))), "div(((pressureWeight*nu)*dev2(T(grad(U)))))");
}


// grad p on the window's faces from its p (gasOnGrid_ entry 7):
// (p_c - p_{c-1}) / h between cells; a boundary face takes the value of the
// nearest interior face of its axis (cpm-core, collision.hpp).
void Foam::cpmParticleCloud::facePressureGradient(const cpm::Grid& g)
{
    const std::size_t n = g.numCells();
    pressureOnGrid_.resize(n);
    for (std::size_t c = 0; c < n; ++c) pressureOnGrid_[c] = gasOnGrid_[kGas*c + 7];
    pressureFaceGradient_.resize(g);
    cpm::faceGradient(g, pressureOnGrid_.data(), pressureFaceGradient_);
    cpm::extrapolateToBoundaryFaces(g, pressureFaceGradient_);
}


void Foam::cpmParticleCloud::mapToGrid
(
    volScalarField& voidfraction,
    volVectorField& Us,
    volScalarField& Ksl,
    volVectorField& KslUs
)
{
    followParticles();
    localParticles atoms = exchange_->particles();
    const std::size_t n = atoms.size();
    // members, not locals: no allocation in a step with as many atoms as the last
    perParticle_.resize(kMapped*n);
    label outside = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        double* out = &perParticle_[kMapped*i];
        if (grid_.valid() && !grid_->holds(atoms.position.at(i)))   // counted, not mapped (the general path: its own count)
        {
            ++outside;
            std::fill(out, out + kMapped, 0.0);
            continue;
        }
        const double V = cpm::sphereVolume(atoms.radius[i]);
        const double K = atoms.dragCoefficient[i];
        const double* u = atoms.velocity.at(i);
        out[0] = V;
        out[1] = K;
        for (direction d = 0; d < 3; ++d)
        {
            out[2 + d] = K*u[d];
            out[5 + d] = V*u[d];
        }
    }
    if (poly_.valid())
    {
        poly_->map({atoms.position.data, n}, {atoms.radius.data, n}, perParticle_.data(), kMapped, ownerSums_);
    }
    else
    {
        outsideMesh_ = returnReduce(outside, sumOp<label>());
        if (reachableWallFraction_ && wallFractionFactor_.empty()) reachableWallFactors(atoms);
        cellSums_.assign(kMapped*halo_->windowCells(), 0.0);
        voidFraction_->map
        (
            {atoms.position.data, n}, {atoms.radius.data, n}, perParticle_.data(), kMapped, cellSums_.data()
        );
        halo_->toOwners(cellSums_.data(), kMapped, ownerSums_);   // docs/parallel.md
    }
    const scalarField& V = mesh_.V();
    const double uniformVolume = grid_.valid() ? grid_->grid().cellVolume() : 0.0;
    const double rho = fluid_.density;
    scalarField& eps = voidfraction.primitiveFieldRef();
    forAll(eps, celli)
    {
        const double* s = &ownerSums_[kMapped*celli];
        const double Vcell = grid_.valid() ? uniformVolume : V[celli];
        const double volume = wallFractionFactor_.empty() ? s[0] : s[0]*wallFractionFactor_[celli];
        eps[celli] = max(1.0 - volume/Vcell, minVoidfraction_);  // eq. 18, [choice] floor
        Ksl[celli] = s[1]/(Vcell*rho);                           // K_c / rho_f [1/s]
        for (direction d = 0; d < 3; ++d)
        {
            KslUs[celli][d] = s[2 + d]/(Vcell*rho);
            Us[celli][d] = s[0] > 0 ? s[5 + d]/s[0] : 0.0;
        }
    }
    voidfraction.correctBoundaryConditions();
    Us.correctBoundaryConditions();
    Ksl.correctBoundaryConditions();
    KslUs.correctBoundaryConditions();
}


void Foam::cpmParticleCloud::reachableWallFactors(const localParticles& atoms)
{
    // r: the number mean radius of all particles, as fix cpm's wallReach
    double sums[2] = {0.0, double(atoms.size())};
    for (std::size_t i = 0; i < atoms.size(); ++i) sums[0] += atoms.radius[i];
    reduce(sums[0], sumOp<double>());
    reduce(sums[1], sumOp<double>());
    if (!(sums[1] > 0)) return;   // no particles yet: the next mapping tries again
    const double reach = sums[0]/sums[1];
    const cpm::Grid& whole = grid_->grid();
    std::vector<double> ones(whole.numCells(), 1.0), factor(whole.numCells());
    cpm::reachableFraction(whole, cpm::WallSet{}, reach, ones.data(), factor.data());   // every bound a particle wall
    const labelList& global = grid_->globalIndex();
    wallFractionFactor_.resize(global.size());
    forAll(global, celli) wallFractionFactor_[celli] = factor[global[celli]];
    Info<< "cpmParticleCloud: solidsFractionAtWalls reachable: the gas sees eps_s over the reachable fraction"
        << " of wall cells (mean radius " << reach << " m; a wall cell of the smallest spacing x "
        << 1.0/(1.0 - reach/whole.minSpacing()) << ")" << endl;
}


void Foam::cpmParticleCloud::initialise
(
    volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs
)
{
    mapToGrid(voidfraction, Us, Ksl, KslUs);
    // no drag is known before the first exchange (evolve() maps it anew
    // before the gas solver uses it, in a resumed run too)
    Ksl = dimensionedScalar(Ksl.dimensions(), Zero);
    KslUs = dimensionedVector(KslUs.dimensions(), Zero);
    partsAtStart_ = exchange_->particleStepParts();
    wallStart_ = std::chrono::steady_clock::now();
}


void Foam::cpmParticleCloud::writeRestart
(
    volScalarField& voidfraction, volVectorField& Us, volScalarField& Ksl, volVectorField& KslUs
)
{
    restart_.write(mesh_.time(), exchange_(), initialParticles_);
    mapToGrid(voidfraction, Us, Ksl, KslUs);
}


void Foam::cpmParticleCloud::evolve
(
    const volVectorField& U,
    const volVectorField& gradp,
    volScalarField& voidfraction,
    volVectorField& Us,
    volScalarField& Ksl,
    volVectorField& KslUs
)
{
    using clock = std::chrono::steady_clock;
    const auto seconds = [](clock::time_point a, clock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    };
    const auto t0 = clock::now();
    cpmFaultReport::setPhase("gas to particles (interpolation, drag)");
    pushToParticles(U, gradp, voidfraction);
    const auto t1 = clock::now();
    cpmFaultReport::setPhase("the particle step (LIGGGHTS)");
    exchange_->run(particleSteps_);
    checkParticlesFinite();
    const auto t2 = clock::now();
    cpmFaultReport::setPhase("particles to gas (mapping)");
    mapToGrid(voidfraction, Us, Ksl, KslUs);
    const auto t3 = clock::now();
    pushSeconds_ += seconds(t0, t1);
    particleSeconds_ += seconds(t1, t2);
    mapSeconds_ += seconds(t2, t3);
    const double lost = initialParticles_ - exchange_->totalParticles();
    if (lost != lostParticles_)
    {
        Info<< "cpmFoam: " << lost - lostParticles_ << " particle(s) left the LIGGGHTS box at t = "
            << mesh_.time().timeName() << " s (" << lost << " lost in all)" << endl;
    }
    lostParticles_ = lost;
    ++couplingSteps_;
}


void Foam::cpmParticleCloud::log(const Time& runTime, bool force)
{
    if (!force && couplingSteps_ % logInterval_ != 0 && !runTime.writeTime()) return;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
    const double simulated = runTime.value() - simStart_;
    const double rate = wall > 0 ? couplingSteps_/wall : 0;
    const double eta = simulated > 0 ? wall*(runTime.endTime().value() - runTime.value())/simulated : 0;
    const label etaS = label(eta);
    Info<< "cpmFoam: t = " << runTime.timeName() << " s, " << couplingSteps_ << " coupling steps, "
        << rate << " steps/s, " << wall/max(simulated, SMALL) << " s wall per simulated s, ETA "
        << etaS/3600 << "h" << (etaS/60)%60 << "m" << etaS%60 << "s; particles "
        << exchange_->totalParticles() << " (lost " << lostParticles_ << ", outside the mesh "
        << outsideMesh_ << ")" << endl;
    const double share = wall > 0 ? 100.0/wall : 0;
    Info<< "cpmFoam: wall time split: particles (LIGGGHTS) " << share*particleSeconds_
        << "%, gas to particles " << share*pushSeconds_ << "%, particles to gas " << share*mapSeconds_
        << "%, gas solver and output " << 100.0 - share*(particleSeconds_ + pushSeconds_ + mapSeconds_)
        << "% (momentum " << share*momentumSeconds_ << "%, pressure " << share*pressureSeconds_ << "%)" << endl;
    const auto parts = exchange_->particleStepParts();
    if (!parts.empty())
    {
        double inFix = 0;
        Info<< "cpmFoam: particle step split (fix cpm on rank 0):";
        for (std::size_t k = 0; k < parts.size(); ++k)
        {
            const double before = k < partsAtStart_.size() ? partsAtStart_[k].second : 0.0;
            Info<< " " << parts[k].first.c_str() << " " << share*(parts[k].second - before) << "%,";
            inFix += parts[k].second - before;
        }
        Info<< " rest of LIGGGHTS (run set-up; comm; output) " << share*(particleSeconds_ - inFix) << "%" << endl;
    }
}
