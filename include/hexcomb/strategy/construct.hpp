// The linear construction (research-algorithms §4): a mesh of every even
// 3-connected quad sphere Q, in O(n) time and space for n quads.
//
// The core (construct_core.hpp) fills the ball inside Q's triangle-split copy
// R with 8n hexes.  Between Q and R lies one buffer cell per quad of Q, whose
// walls follow the parity T-join (three_quad_walls), so every cell is an A16
// or a B18 up to a symmetry of its quad; each is filled by its template
// (buffer_templates.hpp), bare or pillowed.  The hexes of a cell are the
// template's, mapped through the symmetry onto the cell's vertices: Q's
// corners, their copies, the core's midpoints and centres, one vertical
// midpoint per white vertex and one wall vertex per T-join edge, shared with
// the neighbouring cells; the template's interior vertices are the cell's own.
#pragma once

#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexcomb::construct {

struct Construction {
  std::vector<Hex> hexes;    // positively oriented for Q as given
  std::size_t vertex_count = 0;  // Q's vertices keep their ids 0..V-1
  std::size_t core_hexes = 0;
  std::size_t a16_cells = 0, b18_cells = 0;
  std::size_t pillowed_cells = 0;
  // The hexes of quad q's cell are cell_begin[q] .. cell_begin[q + 1] - 1
  // (the core's come first).
  std::vector<std::size_t> cell_begin;
  std::size_t fitting_rounds = 0;  // assemblies Templates::fitted built, the kept one included
};

// Which templates fill the cells: the search's meshes as they are (64 hexes
// per quad, but the assembly is valid only on some inputs: on 44 of the 58
// even 14-quad spheres, hardly ever on large ones, where some vertical path,
// wall or bottom path is met badly from two sides), their pillowed variants
// (80 per quad; always valid, by the gluing condition), or fitted: bare
// except around the assembly's violations.
//
// Fitted assembles the bare templates, certifies the result against Q and
// pillows, for each violation, one cell holding a hex of it; again until it
// certifies (the last of max_fitting_rounds assemblies all pillowed).  A
// violation is local: two cells, or a cell and the core, meet badly there,
// and a pillowed cell meets its neighbours in single cells of their common
// boundary only.  On every gmsh surface one round mends all, pillowing at
// most 4% of the cells: about 64 hexes a quad, certified.
enum class Templates { bare, pillowed, fitted };
inline constexpr std::size_t max_fitting_rounds = 8;

// The surface must be an even 3-connected sphere (hexability_problems()
// empty), oriented outward.  The result of bare and pillowed is not
// certified here; the mesher certifies it like every other strategy's.
Construction construct_hexes(const Quad_surface& surface, Templates templates = Templates::pillowed);

// The assembly with the pillowed template in the cells of the quads flagged
// (one flag per quad), the bare one elsewhere; not certified.
Construction construct_hexes(const Quad_surface& surface, const Quad_map<std::uint8_t>& pillowed_cells);

}  // namespace hexcomb::construct
