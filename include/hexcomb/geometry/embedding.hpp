// Coordinates for a hex mesh's interior vertices with its boundary fixed: a
// harmonic (uniform-weight Laplacian) placement from one sparse solve, then
// untangling and the min-scaled-Jacobian ascent of untangle.hpp.  A mesh whose
// boundary has no coordinates gets its boundary on the unit sphere first
// (sphere_embedding.hpp).  There is no 3D Tutte theorem: the harmonic
// placement alone can fold, which is why the optimisation follows.
#pragma once

#include "hexcomb/geometry/mesh_quality.hpp"
#include "hexcomb/geometry/untangle.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <vector>

namespace hexcomb::geometry {

struct Placement_options {
  bool optimise = true;  // untangle and raise the minimum after the harmonic solve
  Untangle_options untangle;
};

struct Placement_report {
  bool boundary_on_sphere = false;  // the boundary had no coordinates
  Quality_summary harmonic;         // right after the harmonic solve
  Quality_summary final;
  Untangle_report untangle;
  Untangle_report ascent;
  double seconds = 0;
  // The placement produced a coordinate that is not a finite number and was
  // undone: the points are those given (final describes them; harmonic,
  // untangle and ascent describe the attempt that was undone).
  bool undone = false;
};

// Moves every vertex with fixed[v] false; points holds one point per vertex
// id.  Works in a frame where the fixed points span [-1, 1]^3, so the result
// does not depend on the units (the fixed points come back bit for bit).
Placement_report place_interior_vertices(const std::vector<Hex>& hexes, std::vector<Point>& points,
                                         const std::vector<bool>& fixed, const Placement_options& options = {});

// The boundary vertices are those of mesh.boundary(); their points are kept
// when the mesh has them, else they go on the sphere.
Placement_report place_interior_vertices(Hex_mesh& mesh, const Placement_options& options = {});

}  // namespace hexcomb::geometry
