// cpm-core: hard-sphere walls of any shape (docs/model.md section 9,
// eqs. 31-32; issue 29): the walls DEM mode takes from LIGGGHTS' `fix
// wall/gran` (`primitive` planes and cylinders, `mesh` STL surfaces), for
// CPM on a mesh that is not the uniform box.
//
// walls.hpp keeps the six faces of the uniform grid's box: the fast path,
// bit for bit what every committed result used. A SurfaceWall is one
// surface with its own eq. 31-32 parameters: a plane of any orientation, a
// cylinder about a coordinate axis (the particles inside or outside), or a
// set of triangles (an STL surface, two-sided). The impact is the box's: a
// particle whose centre is closer than its radius to the surface and that
// moves towards it gets wallCollisionVelocity() with the surface's normal
// at the nearest point, and any particle closer than its radius is put back
// to contact distance along that normal, so no particle crosses a wall.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "cpm/poly_mesh.hpp"
#include "cpm/views.hpp"
#include "cpm/walls.hpp"

namespace cpm {

enum class SurfaceShape { Plane, Cylinder, Triangles };

struct SurfaceWall {
  SurfaceShape shape = SurfaceShape::Plane;
  WallParameters parameters;
  // Plane: a point on it, and the unit normal pointing to the particles' side.
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3(0, 0, 1);
  // Cylinder: the coordinate axis (0, 1, 2) it runs along, the centre in the
  // two other coordinates (in axis order: y z for x, x z for y, x y for z,
  // as LIGGGHTS' xcylinder/ycylinder/zcylinder take them), the radius, and
  // the particles' side.
  int axis = 2;
  double centre[2] = {0.0, 0.0};
  double radius = 0.0;
  bool particlesInside = true;
  // Triangles: 9 coordinates per triangle. Either side of a triangle is a
  // particle side: a particle is kept on the side its centre is on.
  std::vector<double> triangles;
  // Triangles, optional (indexTriangles): buckets of the triangles near each
  // part of space, so that a contact reads a few of them, not all.
  std::shared_ptr<const struct TriangleIndex> index;

  std::size_t numTriangles() const { return triangles.size() / 9; }
};

// Buckets wall's triangles (a lattice over their box, grown by `reach`, each
// bucket listing the triangles within `reach` of it), so that nearestContact
// reads only a point's bucket: exact for a point within reach of the
// surface, and distance +infinity (no contact) for a point further from
// every triangle. reach must be at least the largest particle radius and
// any distance a caller compares (the reachable band, a face's tolerance).
void indexTriangles(SurfaceWall& wall, double reach);

// LIGGGHTS' primitive walls: "xplane"/"yplane"/"zplane" with {position}
// (particles on the side of `particlesAbove`), "xcylinder"/"ycylinder"/
// "zcylinder" with {radius, centre1, centre2} (particles inside).
// Throws std::invalid_argument naming the primitive or the value that is wrong.
SurfaceWall primitiveWall(const std::string& type, const std::vector<double>& values, bool particlesAbove = true,
                          const WallParameters& parameters = {});
// A wall of the triangles of an STL file (ASCII or binary, as fix
// mesh/surface reads it), scaled by `scale` (LIGGGHTS' `scale` keyword).
// Throws std::runtime_error naming the file and what is wrong (missing,
// no triangle, cut short, a word where a number belongs).
SurfaceWall stlWall(const std::string& path, const WallParameters& parameters = {}, double scale = 1.0);
// The primitive names primitiveWall() takes.
const std::vector<std::string>& primitiveWallNames();

// Where the surface is nearest to the particle centre r: the distance from r
// to the surface, measured positive on the particles' side (negative where r
// is past a plane or a cylinder; a triangle set is two-sided, so never
// negative), and the unit normal there pointing to the particles' side.
struct SurfaceContact {
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();
};
SurfaceContact nearestContact(const SurfaceWall& wall, const Vec3& r);

// Eqs. 31-32 against every wall for one particle (position r and velocity v
// changed in place): a particle closer than `radius` that moves towards a
// wall rebounds off it, and is put back to contact distance [choice, as the
// box walls]. Returns the number of impacts. Walls are taken in order, so a
// particle in a corner (a cylinder and its floor) meets each in turn.
int applySurfaceWallsToParticle(const std::vector<SurfaceWall>& walls, double* r, double* v, double radius);
std::size_t applySurfaceWalls(const std::vector<SurfaceWall>& walls, const ParticleArrays& particles);

// The reachable fraction of each cell of a mesh with curved or slanted walls
// (docs/model.md section 4, the `reachable` wall fraction; issue 29): the
// part of the cell's volume where a particle centre can be, at least
// `reach` (the particle radius) from every enabled wall, on its particles'
// side. A uniform packing of centres maps eps_s,c = n V_p f_c into cell c,
// so eps_s,c / f_c reads it as uniform in the cells a wall bounds or cuts
// as in the bulk. A cell whose vertices are all `reach` or more from every
// plane and cylinder has f = 1 exactly (their distance is concave over a
// convex cell, so its smallest value is at a vertex); the other cells are
// sampled on samplesPerAxis^3 points of their bounding box that the cell
// contains (PolyMesh::contains), the fraction of those that are reachable.
// A cell with no reachable sample has f = 0 (one that none of the samples
// fall in keeps 1).
// p is at least `reach` from every enabled wall (a particle centre of that
// radius can be there).
bool clearOfWalls(const std::vector<SurfaceWall>& walls, const Vec3& p, double reach);
// Every vertex of cell c is clear of the walls, and so the whole cell is:
// exact for planes and cylinders; with an enabled triangle wall never true
// (its reachable set is not convex: such a cell is sampled).
bool cellClearOfWalls(const PolyMesh& mesh, const std::vector<SurfaceWall>& walls, std::size_t c, double reach);

std::vector<double> reachableFractions(const PolyMesh& mesh, const std::vector<SurfaceWall>& walls, double reach,
                                       int samplesPerAxis = 24);

// The point of triangle (a, b, c) nearest to p (the Voronoi regions of its
// vertices, edges and face).
Vec3 nearestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace cpm
