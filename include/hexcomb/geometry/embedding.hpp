// Coordinates for a hex mesh's interior vertices with its boundary fixed: a
// harmonic (uniform-weight Laplacian) placement from one sparse solve, then
// untangling and the min-scaled-Jacobian ascent of untangle.hpp.  A mesh whose
// boundary has no coordinates gets its boundary on the unit sphere first
// (sphere_embedding.hpp).  There is no 3D Tutte theorem: the harmonic
// placement alone can fold, which is why the optimisation follows.
//
// The optimisation costs about a millisecond per hex it sees, so it sees only
// the hexes that need it: those the harmonic placement leaves inverted or
// below a quality threshold, with a few rings of hexes around them, as one
// local problem whose other vertices stay put.  When hexes are still
// inverted afterwards, the rings are doubled and the problem solved again,
// up to the whole mesh or the time limit.  A mesh where nothing needs work
// (a grid, for one) costs the solve and a pass of scaled Jacobians.
#pragma once

#include "hexcomb/geometry/mesh_quality.hpp"
#include "hexcomb/geometry/untangle.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <vector>

namespace hexcomb::geometry {

struct Placement_options {
  bool optimise = true;  // untangle and raise the minimum after the harmonic solve
  // Hexes with a scaled Jacobian below this (and every inverted or degenerate
  // one) are optimised with their neighbourhood; the others only when they
  // are in it.  Knupp's acceptable range starts at 0.5; lower hexes are the
  // ones a placement is judged by.
  double quality_threshold = 0.3;
  std::size_t rings = 2;  // hex rings around them in the first local problem
  // A local problem holding at least this fraction of the mesh's hexes is
  // the whole mesh: every free vertex moves.
  double whole_mesh_fraction = 0.5;
  // The step, iteration and sweep limits of each local problem's two passes;
  // their time limit is not this one's but half of what is left of
  // time_limit_seconds.
  Untangle_options untangle;
  // All local problems together.  Where the untangler can win, it wins fast
  // (a grid needs no local problem, a dent one small one); on the construction's
  // meshes it gains little even in minutes, and a longer default would only
  // make every such run wait.
  double time_limit_seconds = 10;
};

struct Placement_report {
  bool boundary_on_sphere = false;  // the boundary had no coordinates
  Quality_summary harmonic;         // right after the harmonic solve
  Quality_summary final;
  std::size_t local_problems = 0;   // solved after the harmonic placement
  std::size_t optimised_hexes = 0;  // hexes in the largest of them
  bool whole_mesh = false;          // the last one was the whole mesh
  bool time_limit_reached = false;  // hexes still needed work when time ran out
  double harmonic_seconds = 0;      // the adjacency and the solve
  double seconds = 0;
  // The placement produced a coordinate that is not a finite number and was
  // undone: the points are those given (final describes them; harmonic
  // describes the attempt that was undone).
  bool undone = false;
  // No hex is inverted or degenerate.  When this is false the points are the
  // best the placement found (fewest such hexes, then the highest minimum),
  // and the caller should say so: the mesh is valid, its geometry is not.
  bool placed_well() const { return !undone && final.inverted == 0; }
};

// Moves every vertex with fixed[v] false; points holds one point per vertex
// id.  Works in a frame where the fixed points span [-1, 1]^3, so the result
// does not depend on the units (the fixed points come back bit for bit).
Placement_report place_interior_vertices(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                         const Vertex_map<bool>& fixed, const Placement_options& options = {});

// The boundary vertices are those of mesh.boundary(); their points are kept
// when the mesh has them, else they go on the sphere.
Placement_report place_interior_vertices(Hex_mesh& mesh, const Placement_options& options = {});

}  // namespace hexcomb::geometry
