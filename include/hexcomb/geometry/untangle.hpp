// Moving a hex mesh's free vertices to remove inverted hexes and raise the
// worst scaled Jacobian, the fixed (boundary) vertices staying where they are.
//
// untangle(): minimises, over the 9 frames of every hex (its 8 corners and
// its centre), the regularised elliptic energy of Garanzha, Kaporin, Kudryavtseva,
// Protais, Ray and Sokolov ("Foldover-free maps in 50 lines of code", 2021):
// tr(J^T J) / chi(det J)^(2/3) plus a volume term, where chi(D) =
// (D + sqrt(eps^2 + D^2)) / 2 is positive for every D, so the energy is finite
// on tangled meshes and becomes a barrier against inversion as eps -> 0.
// maximize_min_scaled_jacobian(): a local ascent on the worst hexes that moves
// one vertex at a time and accepts a move only when the minimum scaled
// Jacobian of the hexes around that vertex increases, so the mesh's minimum
// never decreases.
#pragma once

#include "hexcomb/geometry/mesh_quality.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <vector>

namespace hexcomb::geometry {

struct Untangle_options {
  std::size_t max_steps = 1000;          // eps continuation steps
  std::size_t max_iterations = 300;      // L-BFGS iterations per step
  std::size_t max_sweeps = 200;          // local ascent sweeps
  double time_limit_seconds = 20;        // for each of the two passes
};

struct Untangle_report {
  Quality_summary before;
  Quality_summary after;
  std::size_t steps = 0;  // continuation steps (untangle) or sweeps (ascent) done
  bool time_limit_reached = false;
};

// fixed[v] is true for the vertices that must not move; points holds one
// point per vertex id.
Untangle_report untangle(const Hex_map<Hex>& hexes, Vertex_map<Point>& points, const Vertex_map<bool>& fixed,
                         const Untangle_options& options = {});

Untangle_report maximize_min_scaled_jacobian(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                             const Vertex_map<bool>& fixed, const Untangle_options& options = {});

}  // namespace hexcomb::geometry
