/*---------------------------------------------------------------------------*\
    CFD-CPM: DEM mode's walls against the mesh's (docs/cpmFoam.md, "Any
    mesh"; issue 29). The particles' walls are LIGGGHTS' wall/gran fixes,
    the gas's the mesh's wall patches. Where they differ the two phases do
    not share one domain, so cpmFoam stops at the start and says where:
    - a face of a wall patch that no LIGGGHTS wall lies on: particles would
      leave the gas there (into no cell, or out of LIGGGHTS' box); a script
      with no wall/gran fix at all (one settling particle) is warned of;
    - a LIGGGHTS wall that cuts through the mesh (a cylinder narrower than
      the mesh's, a plane inside it): the gas would flow where no particle
      can be.
    "Lies on": within half the face's size (sqrt |S_f|), which takes the
    chords of a coarse O-grid (its facets sit 0.19 mm inside the arcs of
    the test cylinder's 3.4 mm faces) and not a wall a face away.
    CPM mode's walls are fix cpm's: the six faces of the uniform grid's box,
    all of them, so every wall patch of that mesh lies on one.
\*---------------------------------------------------------------------------*/
#include "cpmParticleCloud.H"
#include "wallPolyPatch.H"
#include "processorPolyPatch.H"
#include "syncTools.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{

// Every rank's boundary faces (processor faces left out), in rank order
struct boundaryFaces
{
    std::vector<Foam::point> centre;
    std::vector<double> size;     // sqrt |S_f|
    std::vector<Foam::label> wallPatch;   // the patch index of a wall face, -1 for other patches
};

boundaryFaces gatherBoundaryFaces(const Foam::fvMesh& mesh)
{
    using namespace Foam;
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    List<List<point>> centres(nProcs);
    List<List<scalar>> sizes(nProcs);
    List<List<label>> patches(nProcs);
    DynamicList<point> c;
    DynamicList<scalar> s;
    DynamicList<label> w;
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (patch.coupled()) continue;   // processor faces are inside the domain
        const bool isWall = isA<wallPolyPatch>(patch);
        forAll(patch, i)
        {
            c.append(patch.faceCentres()[i]);
            s.append(std::sqrt(mag(patch.faceAreas()[i])));
            w.append(isWall ? patch.index() : -1);
        }
    }
    centres[me] = c;
    sizes[me] = s;
    patches[me] = w;
    Pstream::gatherList(centres);
    Pstream::scatterList(centres);
    Pstream::gatherList(sizes);
    Pstream::scatterList(sizes);
    Pstream::gatherList(patches);
    Pstream::scatterList(patches);
    boundaryFaces all;
    for (label p = 0; p < nProcs; ++p)
    {
        all.centre.insert(all.centre.end(), centres[p].begin(), centres[p].end());
        all.size.insert(all.size.end(), sizes[p].begin(), sizes[p].end());
        all.wallPatch.insert(all.wallPatch.end(), patches[p].begin(), patches[p].end());
    }
    return all;
}

std::string millimetres(double metres)
{
    std::ostringstream out;
    out.precision(3);
    out << 1e3*metres << " mm";
    return out.str();
}

} // End anonymous namespace


void Foam::cpmParticleCloud::checkParticleWallsMatchMesh() const
{
    std::array<int, 3> cells;
    std::array<double, 3> lo, hi;
    if (exchange_->cpmGrid(cells, lo, hi)) return;   // CPM mode: fix cpm's walls are the box's six faces
    if (!exchange_->particlesMove())
    {
        Info<< "cpmParticleCloud: no fix of the particle script integrates the particles (a fixed bed),"
            << " so its walls are not checked against the mesh's" << endl;
        return;
    }
    const auto walls = exchange_->particleWalls();
    const boundaryFaces faces = gatherBoundaryFaces(mesh_);
    const bool meshHasWalls = std::any_of(faces.wallPatch.begin(), faces.wallPatch.end(), [](label p) { return p >= 0; });
    if (walls.empty())   // a deliberate choice (one particle, a jet away from the walls): said, not stopped
    {
        if (meshHasWalls)
        {
            WarningInFunction
                << "the particle script has no wall/gran fix: a particle that reaches a wall patch of the mesh"
                << " leaves the gas there (docs/cpmFoam.md, \"Any mesh\")" << endl;
        }
        return;
    }
    std::ostringstream names;
    for (std::size_t w = 0; w < walls.size(); ++w) names << (w ? ", " : "") << walls[w].name;
    const std::string listed = "its walls: " + names.str();

    // (1) Each wall face of the mesh on a LIGGGHTS wall. A start-up check:
    //     at most 20,000 faces, evenly spread, are looked at, or 2,000 where
    //     an STL wall's every triangle is measured against each.
    std::vector<std::size_t> wallFaces;
    for (std::size_t f = 0; f < faces.centre.size(); ++f)
        if (faces.wallPatch[f] >= 0) wallFaces.push_back(f);
    const bool meshWalls = std::any_of(walls.begin(), walls.end(), [](const auto& w) { return !w.towards; });
    const std::size_t stride = std::max<std::size_t>(1, wallFaces.size()/(meshWalls ? 2000 : 20000));
    List<scalar> nearest(label((wallFaces.size() + stride - 1)/stride), GREAT);
    forAll(nearest, k)
        for (const auto& wall : walls)
            nearest[k] = std::min(nearest[k], scalar(wall.distance(faces.centre[wallFaces[k*stride]].cdata())));
    Pstream::listCombineGather(nearest, minEqOp<scalar>());   // a mesh wall's triangles are spread over the ranks
    Pstream::listCombineScatter(nearest);
    label uncovered = 0, first = -1;
    forAll(nearest, k)
    {
        if (nearest[k] <= 0.5*faces.size[wallFaces[k*stride]]) continue;
        if (uncovered++ == 0) first = k;
    }
    if (uncovered > 0)
    {
        const std::size_t f = wallFaces[first*stride];
        FatalErrorInFunction
            << "the mesh's wall patch '" << mesh_.boundaryMesh()[faces.wallPatch[f]].name() << "' has "
            << uncovered << " of " << nearest.size() << " faces" << (stride > 1 ? " looked at" : "")
            << " that lie on no wall of the particle script (" << listed.c_str() << "); the first at "
            << faces.centre[f] << " m, "
            << (nearest[first] < GREAT ? millimetres(nearest[first]) + " from the nearest" : std::string("with none"))
                   .c_str()
            << ". Particles would leave the gas there: give the script a wall/gran fix on it, a primitive"
            << " (zcylinder R cx cy, zplane z) or the patch itself as an STL (after blockMesh:"
            << " surfaceMeshExtract -patches '(" << mesh_.boundaryMesh()[faces.wallPatch[f]].name()
            << ")' ../DEM/walls.stl, then fix mesh/surface file ../DEM/walls.stl; docs/cpmFoam.md, \"Any mesh\")"
            << exit(FatalError);
    }

    // (2) No LIGGGHTS wall cuts through the mesh. A primitive (planes and
    //     cylinders are unbounded, so they may meet the boundary anywhere):
    //     no two neighbouring cell centres lie on its two sides. A mesh wall:
    //     every sampled triangle centroid within a face's size of a
    //     boundary face centre. Processor faces count too (their other
    //     cell's centre from the neighbour rank): a plane on the
    //     decomposition's own cut parts only those.
    for (const auto& wall : walls)
    {
        if (wall.towards)
        {
            const labelUList& owner = mesh_.owner();
            const labelUList& neighbour = mesh_.neighbour();
            const vectorField& centres = mesh_.cellCentres();
            label crossed = 0, first = -1;
            // a and b on the wall's two sides: their nearest points lie in
            // opposite directions, and no farther apart than the segment
            // (the wall meets it). The second half tells two centres on
            // either side of a cylinder's axis, far from its wall, apart.
            const auto parts = [&](const point& a, const point& b)
            {
                vector toA, toB;
                wall.towards(a.cdata(), toA.data());
                wall.towards(b.cdata(), toB.data());
                return (toA & toB) < 0 && mag(toA) + mag(toB) <= mag(b - a)*(1 + 1e-9);
            };
            forAll(neighbour, f)
            {
                if (parts(centres[owner[f]], centres[neighbour[f]]) && crossed++ == 0) first = f;
            }
            // a processor face: the cell beyond it is another rank's (a
            // plane on the decomposition's own cut parts only those)
            pointField beyond;
            syncTools::swapBoundaryCellPositions(mesh_, centres, beyond);
            for (const polyPatch& patch : mesh_.boundaryMesh())
            {
                const auto* processor = isA<processorPolyPatch>(patch) ? &refCast<const processorPolyPatch>(patch) : nullptr;
                if (!patch.coupled() || (processor && !processor->owner())) continue;   // each such face once
                forAll(patch, i)
                {
                    const label f = patch.start() + i;
                    if (parts(centres[owner[f]], beyond[f - mesh_.nInternalFaces()]) && crossed++ == 0) first = f;
                }
            }
            if (returnReduce(crossed, sumOp<label>()) == 0) continue;
            if (crossed > 0)
            {
                Pout<< "cpmParticleCloud: " << wall.name.c_str() << " parts the cells on the two sides of face "
                    << first << ", centred at " << mesh_.faceCentres()[first] << " m" << endl;
            }
            FatalErrorInFunction
                << "the particle script's " << wall.name.c_str() << " cuts through the mesh: it lies between the"
                << " centres of " << returnReduce(crossed, sumOp<label>()) << " pairs of neighbouring cells (the"
                << " line above names one). The gas would flow where no particle can be: put the wall on the"
                << " mesh's boundary (its radius or position), or make the mesh the wall's" << exit(FatalError);
        }
        // a mesh wall: its centroids on this rank, at most 200
        label off = 0, first = -1;
        const std::size_t n = wall.points.size()/3, step = std::max<std::size_t>(1, n/200);
        for (std::size_t t = 0; t < n; t += step)
        {
            const point p(wall.points[3*t], wall.points[3*t + 1], wall.points[3*t + 2]);
            bool on = false;
            for (std::size_t f = 0; f < faces.centre.size() && !on; ++f)
                on = mag(p - faces.centre[f]) <= faces.size[f];
            if (!on && off++ == 0) first = label(t);
        }
        if (returnReduce(off, sumOp<label>()) == 0) continue;
        if (off > 0)
        {
            Pout<< "cpmParticleCloud: the centroid of triangle " << first << " of " << wall.name.c_str() << " at ("
                << wall.points[3*first] << " " << wall.points[3*first + 1] << " " << wall.points[3*first + 2]
                << ") m is on no boundary face of the mesh" << endl;
        }
        FatalErrorInFunction
            << "the particle script's " << wall.name.c_str() << " has triangles that lie on no boundary face of"
            << " the mesh (the line above names one): the gas would flow where no particle can be. An STL of the"
            << " mesh's own wall patch (surfaceMeshExtract -patches '(walls)' ../DEM/walls.stl) lies on it"
            << exit(FatalError);
    }
}
