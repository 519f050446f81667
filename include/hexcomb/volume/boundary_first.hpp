// A hex mesh renumbered so that its boundary vertices come first: the
// numbering of every strategy's output (input vertices, then interior ones),
// in which the boundary is a quad surface on ids 0..B-1 of its own.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

namespace hexcomb {

struct Boundary_first {
  Hex_mesh mesh;       // boundary vertices 0..B-1 in their old order, interior ones after, points moved along
  Quad_soup boundary;  // its boundary quads, vertex_count = B, with the points of those vertices
};

Boundary_first boundary_first(const Hex_mesh& mesh);

}  // namespace hexcomb
