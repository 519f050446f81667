// The buffer cells of the linear construction and their template hex meshes
// (research-algorithms §4.3-4.4).
//
// A buffer cell sits between one input quad q = (a, b, c, d) (a and c black)
// and the six core-boundary quads under it.  It is a topological cube: top q,
// bottom the six quads of the split triangles (a'b'c') and (a'c'd'), and one
// wall per edge of q.  A wall over the edge (u black, v white) is the hexagon
// u, v, x_v, v', m_uv, u', split into two quads, or into three around a wall
// vertex w_uv when the edge is in the parity T-join.  A cell has one or three
// three-quad walls, which makes its quad count even (16 or 18).
//
// A cell's vertices are numbered by the slots below; a template mesh of a
// cell names its interior vertices slot_count, slot_count + 1, ...
// `hexcomb generate buffer-templates` computes the built-in ones.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hexcomb::construct {

// Edges of q in its own order: ab, bc, cd, da.
enum Wall : int { wall_ab, wall_bc, wall_cd, wall_da };

enum Slot : std::uint8_t {
  slot_a, slot_b, slot_c, slot_d,              // the input quad's corners (a, c black)
  slot_a_in, slot_b_in, slot_c_in, slot_d_in,  // their copies on the core boundary
  slot_x_b, slot_x_d,                          // midpoints of the white vertical edges
  slot_m_ab, slot_m_bc, slot_m_cd, slot_m_da,  // core-boundary edge midpoints
  slot_m_q,                                    // midpoint of the diagonal a'c'
  slot_t1, slot_t2,                            // centres of a'b'c' and a'c'd'
  slot_w_ab, slot_w_bc, slot_w_cd, slot_w_da,  // wall vertices (three-quad walls only)
  slot_count
};

// A slot's vertex id in the cell's numbering, and a quad of slots.
constexpr Vertex_id vertex_of(Slot s) { return Vertex_id(s); }
constexpr Quad slot_quad(Slot a, Slot b, Slot c, Slot d) {
  return {vertex_of(a), vertex_of(b), vertex_of(c), vertex_of(d)};
}

// Which walls have three quads, indexed by Wall.
using Wall_pattern = std::array<bool, 4>;

// The cell's boundary in slot ids, every quad oriented away from the cell, the
// top quad first and in the same cyclic order (a, b, c, d) as the input quad.
std::vector<Quad> buffer_cell_boundary(const Wall_pattern& walls);

// The interface pieces of §4.4 that a cell shares with its neighbours or the
// core: the top quad, the bottom disk, each wall disk, each vertical path and
// each bottom path, each given by its cells as vertex sets (sorted).
struct Interface_piece {
  const char* name;
  std::vector<std::vector<Vertex_id>> cells;  // vertices, edges and quads of the piece
};
std::vector<Interface_piece> buffer_cell_pieces(const Wall_pattern& walls);

// The parity T-join of the dual graph: for every edge of the surface (in
// Quad_surface::edge_labels() numbering), whether its wall has three quads.
// Every quad gets an odd number of them: from a breadth-first spanning tree,
// the edge to a quad's parent is in the T-join iff the quad's subtree holds
// an odd number of quads; the root is odd because the quad count is even.
// O(n); the surface must be connected with an even number of quads.
std::vector<std::uint8_t> three_quad_walls(const Quad_surface& surface, const Dart_map<std::uint32_t>& edge_of_dart);

// A template: a hex mesh of the cell with the given walls, on the cell's
// slots (interior vertices slot_count, slot_count + 1, ...), positively
// oriented for buffer_cell_boundary(walls).  The built-in templates are the
// meshes the search found (`hexcomb generate buffer-templates`), as they are.
//
// The pillowed variant (pillowed()) adds one hex per boundary quad, so that
// every hex meets the cell's boundary in nothing or a single cell of it (a
// vertex, an edge or a quad; see hexes_touching_boundary_badly).  That
// condition makes any two cells, and a cell and the core, meet properly: two
// hexes on either side of an interface meet inside the intersection of one
// boundary cell of each, and on the complex formed by Q, the walls and R two
// cells meet in nothing or a single cell, which is then a face of both.  The
// bare templates do not meet it; their assembly is certified like any other
// result, and the mesher falls back on the pillowed ones if it fails.
struct Buffer_template {
  Wall_pattern walls{};
  std::size_t vertex_count = 0;
  std::vector<Hex> hexes;
};
inline constexpr Wall_pattern template_walls_a16{true, false, false, false};
inline constexpr Wall_pattern template_walls_b18{true, true, true, false};
const Buffer_template& template_a16();
const Buffer_template& template_b18();
// The template wrapped in one pillow layer (|cell| more hexes).
Buffer_template pillowed(const Buffer_template& t);

// The hexes whose vertices on the boundary (a closed quad surface) are not
// exactly the vertices of one boundary vertex, edge or quad.
std::vector<Hex_index> hexes_touching_boundary_badly(const std::vector<Hex>& hexes, const std::vector<Quad>& boundary);

// The colour-preserving symmetries of a quad (a, b, c, d) with a, c black:
// corner i of a template cell goes to corner corners[i] of the actual cell.
// The reflections reverse orientation (a template mesh is then turned inside
// out by swapping each hex's bottom and top faces).
struct Cell_symmetry {
  std::array<int, 4> corners;
  bool reflection;
};
inline constexpr std::array<Cell_symmetry, 4> cell_symmetries{{{{0, 1, 2, 3}, false},
                                                               {{2, 3, 0, 1}, false},
                                                               {{0, 3, 2, 1}, true},
                                                               {{2, 1, 0, 3}, true}}};
// Slot of the template cell -> slot of the actual cell under a symmetry.
std::array<std::uint8_t, slot_count> slot_permutation(const Cell_symmetry& g);
// The walls of the actual cell that the template walls go to.
Wall_pattern permuted_walls(const Wall_pattern& template_walls, const Cell_symmetry& g);

}  // namespace hexcomb::construct
