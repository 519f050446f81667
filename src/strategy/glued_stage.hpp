// A stage of auto's shell made of hexes glued one at a time onto a surface
// through a Cavity (untangling flips, quad reduction), and what the stages
// share: the check that keeps the surface they leave fit for whatever
// meshes it next, and the result on the numbering the shell expects.
#pragma once

#include "cavity.hpp"

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <vector>

namespace hexcomb {

struct Glued_stage {
  std::vector<Hex> hexes;  // input vertex ids first, new ones after
  std::size_t vertex_count = 0;
  // The surface the hexes leave, on compact ids: vertex v of left is vertex
  // left_ids[v] of hexes.
  Quad_soup left;
  Vertex_map<Vertex_id> left_ids;
};

// The ids a cavity over surface with placed hexes starts from: the placed
// hexes' own vertices come after the surface's.
std::size_t cavity_vertex_count(const Quad_soup& surface, const std::vector<Hex>& placed);

// The cavity checks a new hex against the hexes placed before it and its new
// faces against the faces there; a quad that stays on the surface is checked
// only when a hex is glued onto it later.  The search does glue one onto
// every quad; a stage's surface goes on to a pillow, a search or a
// construction that know nothing of the stage's hexes, so a hex must meet
// each quad it does not take in a vertex or an edge of both (not in two
// opposite corners of the quad, or two corners that are not an edge of the
// hex): then the pillow's hex on that quad meets it properly too.
bool meets_surface_in_cells(const Cavity& cavity, const Move& m);

// The stage the cavity's hexes after its first `placed` ones make on
// surface: the hexes and the surface left, with the placed hexes' own
// vertices (cavity_vertex_count) numbered out, so that new vertices follow
// the surface's.
Glued_stage glued_stage(const Cavity& cavity, const Quad_soup& surface, std::size_t placed, std::size_t vertex_count);

}  // namespace hexcomb
