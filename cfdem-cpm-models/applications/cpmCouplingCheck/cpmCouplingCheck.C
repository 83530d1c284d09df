/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmCouplingCheck

    Checks a coupled case before a long run: reads the OpenFOAM mesh, opens
    LIGGGHTS in-process on the solver's MPI communicator, runs the case's
    particle script, and reports the cell and particle counts.

    Usage (from the case's CFD/ folder):
        cpmCouplingCheck [-liggghts ../DEM/in.liggghts] [-parallel]
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "Random.H"
#include "zeroGradientFvPatchFields.H"

#include "cpmMeshGrid.H"
#include "cpmMpiSession.H"
#include "cpmPolyCoupling.H"
#include "cpmParticleCloud.H"
#include "dataExchangeModel.H"
#include "../solvers/cpmFoam/patchPressure.H"

namespace
{
// The grid cell of every point by the coupling's index arithmetic (-1 outside)
Foam::labelList gridCells(const Foam::cpmMeshGrid& grid, const Foam::List<Foam::point>& points)
{
    Foam::labelList cells(points.size(), -1);
    forAll(points, i)
    {
        const double x[3] = {points[i].x(), points[i].y(), points[i].z()};
        if (grid.holds(x)) cells[i] = Foam::label(grid.grid().cellOf(x));
    }
    return cells;
}

// The same by OpenFOAM's fvMesh::findCell on each rank's part of the mesh,
// combined over the ranks (what CFDEM's engine search does; slow)
Foam::labelList searchedCells
(
    const Foam::fvMesh& mesh, const Foam::cpmMeshGrid& grid, const Foam::List<Foam::point>& points
)
{
    using namespace Foam;
    List<List<point>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = points;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    List<labelList> found(Pstream::nProcs());
    forAll(all, proci)
    {
        found[proci].setSize(all[proci].size(), -1);
        forAll(all[proci], i)
        {
            const label celli = mesh.findCell(all[proci][i]);
            if (celli >= 0) found[proci][i] = grid.globalIndex()[celli];
        }
        Pstream::listCombineGather(found[proci], maxEqOp<label>());
        Pstream::listCombineScatter(found[proci]);
    }
    return found[Pstream::myProcNo()];
}
} // namespace

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Read the mesh, run the LIGGGHTS script in-process and report "
        "the numbers of cells and particles"
    );
    argList::addOption
    (
        "checkLocate",
        "N",
        "compare the coupling's locate (the uniform grid's index arithmetic) "
        "with OpenFOAM's findCell on N random points per rank, then stop"
    );
    argList::addOption
    (
        "checkGradient",
        "patch",
        "Gauss grad p of a linear p with a zero-gradient patch, plain and with"
        " cpmFoam's extrapolatedPressurePatches correction on that patch, then stop"
    );
    argList::addBoolOption
    (
        "checkViscousForce",
        "CFDEM's viscForce (div tau) of U = (0 0 z^2) against 8/3 nu (0 0 1) in the"
        " cells two or more away from the z ends (needs cases/common/fvSchemes), then stop"
    );
    argList::addOption
    (
        "checkPolyMapping",
        "N",
        "the general path on this mesh (issue 29): N random particles per rank anywhere in the mesh's"
        " bounding box, mapped by CFDEM's divided model (their volume to the cells, exactly) and given"
        " their cell's centre back (the cell OpenFOAM's findCell names, on whichever rank), then stop"
    );
    argList::addOption
    (
        "liggghts",
        "file",
        "LIGGGHTS input script, relative to the case (default: ../DEM/in.liggghts)"
    );

    #include "setRootCase.H"

    const cpmMpiSession mpi;   // a serial run needs MPI for LIGGGHTS

    #include "createTime.H"
    #include "createMesh.H"

    if (args.found("checkViscousForce"))
    {
        // U = (0, 0, z^2): laplacian nu (0 0 2), div(nu dev2(T(grad U))) =
        // nu d/dz (2z - 2/3 2z) = nu (0 0 2/3): div tau = 8/3 nu (0 0 1),
        // exact for Gauss linear on a uniform grid away from the ends
        const scalar nu = 1.5e-5;
        volVectorField U
        (
            IOobject("UCheck", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh, dimensionedVector(dimVelocity, Zero)
        );
        forAll(U, celli) U[celli] = vector(0, 0, sqr(mesh.C()[celli].z()));
        forAll(U.boundaryField(), patchi)
        {
            fvPatchVectorField& pf = U.boundaryFieldRef()[patchi];
            forAll(pf, facei) pf[facei] = vector(0, 0, sqr(mesh.C().boundaryField()[patchi][facei].z()));
        }
        const volVectorField divTau(cpmParticleCloud::viscousStressDivergence(U, nu));
        const cpmMeshGrid grid(mesh);
        const cpm::Grid& g = grid.grid();
        const vector exact(0, 0, 8.0/3.0*nu);
        scalar worst = 0;
        label checked = 0;
        forAll(divTau, celli)
        {
            const int k = g.ijk(grid.globalIndex()[celli])[2];
            if (k < 2 || k > g.cells(2) - 3) continue;
            worst = max(worst, mag(divTau[celli] - exact));
            ++checked;
        }
        reduce(worst, maxOp<scalar>());
        reduce(checked, sumOp<label>());
        Info<< "cpmCouplingCheck: viscForce div tau of U = (0 0 z^2), nu " << nu << ": exact " << exact
            << ", off by up to " << worst << " in " << checked << " cells" << endl;
        if (checked == 0 || worst > 1e-6*mag(exact))
        {
            FatalErrorInFunction << "div tau is not 8/3 nu (0 0 1)" << exit(FatalError);
        }
        Info<< "End" << endl;
        return 0;
    }

    if (args.found("checkGradient"))
    {
        // p = 3 + 2 x - 5 y + 7 z with zero-gradient patches: the cells on the
        // patch get half the normal component from Gauss linear, the
        // correction must give the exact gradient (a linear p is extrapolated
        // exactly on a uniform mesh)
        const word patchName(args.get<word>("checkGradient"));
        const label patchi = mesh.boundaryMesh().findPatchID(patchName);
        if (patchi < 0)
        {
            FatalErrorInFunction << "no patch " << patchName << exit(FatalError);
        }
        volScalarField p
        (
            IOobject("pCheck", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh, dimensionedScalar(dimless, Zero), zeroGradientFvPatchScalarField::typeName
        );
        const vector exact(2, -5, 7);
        p.primitiveFieldRef() = 3 + (mesh.C().primitiveField() & exact);
        p.correctBoundaryConditions();
        volVectorField g("gCheck", fvc::grad(p));
        const patchPressureExtrapolation probe(mesh, patchi);
        // the component normal to the patch (the tangential ones of cells
        // that also touch a wall stay halved: the correction is for the patch)
        const vectorField nf(mesh.boundary()[patchi].nf());   // empty on a rank without patch faces
        scalar plainWorst = 0, corrected = 0, normal = 0;
        const labelList& cells = mesh.boundary()[patchi].faceCells();
        forAll(cells, i) plainWorst = max(plainWorst, mag((g[cells[i]] - exact) & nf[i]));
        probe.correctGradient(p, g);
        forAll(cells, i)
        {
            corrected = max(corrected, mag((g[cells[i]] - exact) & nf[i]));
            normal = max(normal, mag(exact & nf[i]));
        }
        reduce(plainWorst, maxOp<scalar>());
        reduce(corrected, maxOp<scalar>());
        reduce(normal, maxOp<scalar>());
        Info<< "cpmCouplingCheck: grad p on patch " << patchName << ": exact normal component " << normal
            << ", Gauss linear off by up to " << plainWorst << ", corrected off by up to " << corrected << endl;
        if (corrected > 1e-8*mag(exact))
        {
            FatalErrorInFunction << "the corrected gradient is not exact for a linear p" << exit(FatalError);
        }
        Info<< "End" << endl;
        return 0;
    }

    if (args.found("checkLocate"))
    {
        // Random points in (and slightly beyond) the mesh's bounding box
        const cpmMeshGrid grid(mesh);
        const label n = args.get<label>("checkLocate");
        const boundBox& bb = mesh.bounds();
        Random rnd(1234567 + Pstream::myProcNo());
        List<point> points(n);
        for (point& p : points)
        {
            for (direction d = 0; d < 3; ++d)
            {
                p[d] = bb.min()[d] + (1.1*rnd.sample01<scalar>() - 0.05)*(bb.max()[d] - bb.min()[d]);
            }
        }
        // a quarter exactly on cell faces and corners, where a locate is most fragile
        for (label i = 0; i < n/4; ++i)
        {
            for (direction d = 0; d < 3; ++d)
            {
                const int cells = grid.grid().cells(d);
                points[i][d] = bb.min()[d] + (bb.max()[d] - bb.min()[d])*(rnd.position<label>(0, cells))/cells;
            }
        }
        const labelList a(gridCells(grid, points)), b(searchedCells(mesh, grid, points));
        label differ = 0, onFaces = 0, inside = 0;
        forAll(points, i)
        {
            if (a[i] >= 0) ++inside;
            if (a[i] == b[i]) continue;
            // On a shared face both neighbours are right: accept a cell of
            // which the point is on the boundary.
            bool onFace = false;
            if (a[i] >= 0 && b[i] >= 0)
            {
                const cpm::Vec3 ca = grid.grid().cellCentre(a[i]), cb = grid.grid().cellCentre(b[i]);
                onFace = true;
                for (direction d = 0; d < 3; ++d)
                {
                    const scalar h = 0.5*grid.grid().spacing(d) + 1e-9;
                    onFace = onFace && mag(points[i][d] - ca[d]) <= h && mag(points[i][d] - cb[d]) <= h;
                }
            }
            // On the outer boundary one may say inside and the other outside.
            if (a[i] < 0 || b[i] < 0)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    const scalar tol = 1e-9*(bb.max()[d] - bb.min()[d]);
                    onFace = onFace || mag(points[i][d] - bb.min()[d]) <= tol || mag(points[i][d] - bb.max()[d]) <= tol;
                }
            }
            if (!onFace && differ < 5)
            {
                Pout<< "  point " << points[i] << ": uniform grid " << a[i] << ", findCell " << b[i] << endl;
            }
            onFace ? ++onFaces : ++differ;
        }
        reduce(differ, sumOp<label>());
        reduce(onFaces, sumOp<label>());
        reduce(inside, sumOp<label>());
        Info<< "cpmCouplingCheck: locate on the uniform grid vs findCell on " << returnReduce(n, sumOp<label>())
            << " points (" << inside << " inside): " << differ << " differ, " << onFaces
            << " on a face shared by the two cells found" << endl;
        if (differ)
        {
            FatalErrorInFunction << "the uniform grid's cells and findCell's disagree" << exit(FatalError);
        }
        Info<< "End" << endl;
        return 0;
    }

    if (args.found("checkPolyMapping"))
    {
        const label n = args.get<label>("checkPolyMapping");
        cpmPolyCoupling poly(mesh, "divided");
        const boundBox& bb = mesh.bounds();
        // radii up to 0.4 of the smallest cell's extent; centres anywhere in the bounding box
        scalar minExtent = GREAT;
        forAll(mesh.cells(), celli)
        {
            minExtent = min(minExtent, cmptMin(boundBox(mesh.points(), mesh.cellPoints(celli), false).span()));
        }
        reduce(minExtent, minOp<scalar>());
        Random rnd(7654321 + Pstream::myProcNo());
        std::vector<double> x(3*n), r(n), volume(n);
        for (label i = 0; i < n; ++i)
        {
            for (direction d = 0; d < 3; ++d) x[3*i + d] = bb.min()[d] + rnd.sample01<scalar>()*bb.span()[d];
            r[i] = 0.4*minExtent*rnd.sample01<scalar>();
            volume[i] = 4.0/3.0*M_PI*r[i]*r[i]*r[i];
        }
        // the truth: OpenFOAM's findCell on every rank for every particle
        List<List<point>> all(Pstream::nProcs());
        all[Pstream::myProcNo()].setSize(n);
        for (label i = 0; i < n; ++i) all[Pstream::myProcNo()][i] = point(x[3*i], x[3*i + 1], x[3*i + 2]);
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        List<List<point>> centreOf(Pstream::nProcs());   // the holding cell's centre, or GREAT
        forAll(all, q)
        {
            centreOf[q].setSize(all[q].size(), point::max);
            forAll(all[q], i)
            {
                const label c = mesh.findCell(all[q][i]);
                if (c >= 0) centreOf[q][i] = mesh.C()[c];
            }
            Pstream::listCombineGather(centreOf[q], minEqOp<point>());
            Pstream::listCombineScatter(centreOf[q]);
        }
        std::vector<double> sums;
        poly.map({x.data(), std::size_t(n)}, {r.data(), std::size_t(n)}, volume.data(), 1, sums);
        std::vector<double> centres(3*mesh.nCells()), got(3*n);
        forAll(mesh.C(), c) for (direction d = 0; d < 3; ++d) centres[3*c + d] = mesh.C()[c][d];
        const label outside = returnReduce(poly.gasAtParticles(centres.data(), 3, std::size_t(n), got.data()), sumOp<label>());
        double mapped = 0, inMesh = 0;
        label wrongCell = 0, truthOutside = 0;
        for (const double v : sums) mapped += v;
        for (label i = 0; i < n; ++i)
        {
            const point& truth = centreOf[Pstream::myProcNo()][i];
            if (truth == point::max) { ++truthOutside; continue; }
            inMesh += volume[i];
            if (mag(truth - point(got[3*i], got[3*i + 1], got[3*i + 2])) > 1e-12) ++wrongCell;
        }
        reduce(mapped, sumOp<double>());
        reduce(inMesh, sumOp<double>());
        reduce(wrongCell, sumOp<label>());
        reduce(truthOutside, sumOp<label>());
        const double volumeError = mag(mapped - inMesh)/max(inMesh, VSMALL);
        Info<< "cpmCouplingCheck: general path on " << returnReduce(n, sumOp<label>()) << " particles ("
            << truthOutside << " outside the mesh, the coupling says " << outside << "): mapped volume off by "
            << volumeError << " (relative), " << wrongCell << " given another cell's gas than findCell's" << endl;
        if (volumeError > 1e-12 || wrongCell > 0 || outside != truthOutside)
        {
            FatalErrorInFunction << "the general path's mapping or locate is wrong" << exit(FatalError);
        }
        Info<< "End" << endl;
        return 0;
    }

    // The same in-process LIGGGHTS as cpmFoam's, on the solver's ranks
    dictionary coupling;
    coupling.add("dataExchangeModel", word("liggghtsInProcess"));
    dictionary props;
    props.add("liggghtsScript", args.lookupOrDefault<fileName>("liggghts", "../DEM/in.liggghts"));
    coupling.add("liggghtsInProcessProps", props);
    const label nParticles =
        label(dataExchangeModel::New(coupling, args.rootPath()/args.globalCaseName())->totalParticles());

    Info<< "cpmCouplingCheck: mesh cells " << returnReduce(mesh.nCells(), sumOp<label>())
        << ", particles " << nParticles << ", ranks " << Pstream::nProcs() << endl;

    Info<< "End" << endl;
    return 0;
}
