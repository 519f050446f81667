// Fewer quads on a surface, by short sequences of hexes glued onto it.
//
// What auto's shell leaves goes to the construction at about 64 hexes a
// quad (construct.hpp), or to the search when it is small, so every quad
// taken off the core is worth far more than the few hexes that take it.
// Untangling glues hexes for fewer self-crossings and stops where no lens
// shrinks; peeling takes whole layers.  Here the measure is the quads
// alone: a sequence of up to `depth` hexes, each with its first glued face
// at a vertex of the ones before it, whose glued faces outnumber the faces
// they add (a cap
// takes four quads off, a wedge two; a domino adds two that a cap beside
// it can take off again, and so on).  Every hex passes the checks of the
// hex-insertion search (cavity.hpp) and meets the quads it leaves in
// cells of both (glued_stage.hpp), so the surface stays a polyhedral quad
// sphere that a pillow, the search or the construction can take as it is.
//
// From each face in turn, a depth-first search over the sequences that
// start with a hex on it keeps the one that takes most quads off (of
// those, the shortest); it is applied when it takes any, and the faces
// around it are tried again.  A local optimum: on the gmsh surfaces' cores
// it leaves 40 to 60 percent of the quads (notes/issue-16.md).
#pragma once

#include "glued_stage.hpp"

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexcomb {

struct Reduction_options {
  // Hexes in one sequence.
  int depth = 4;
  // Hexes tried in the search from one face, before its best sequence is
  // taken.
  std::size_t seed_nodes = 500;
  std::size_t max_hexes = 2'000'000;
  // Hexes that take most quads off are tried first at every step, so the
  // best sequence found early bounds the rest; with fewest_first, the
  // other way round, which within the budget finds other sequences and
  // leaves another surface.
  bool fewest_first = false;
};

struct Quad_reduction : Glued_stage {
  std::size_t quads_before = 0;
  std::size_t quads_after = 0;
  std::size_t sequences = 0;  // applied, each taking two quads off or more
  bool took_quads_off() const { return quads_after < quads_before; }
};

// surface and placed as for untangle_chords (untangling.hpp): a closed
// polyhedral quad sphere, oriented outward, and the hexes on its other side
// that touch it, which every hex is checked against.  The result numbers
// its new vertices from surface.vertex_count.
Quad_reduction reduce_quads(const Quad_soup& surface, const std::vector<Hex>& placed = {},
                            const Reduction_options& options = {});

}  // namespace hexcomb
