// Sheet surgery on hex complexes: the primal side of taking an interior
// surface out of an arrangement and of putting one in, on complexes that
// need not be valid meshes (the stages of the paper's arrangement).
//
// A face is named by any one of its darts (Hex_complex::faces()).
#pragma once

#include "hexcomb/volume/hex_complex.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hexcomb {

// Taking sheet `sheet` out: each hex it crosses is flattened along the
// sheet's direction, so its two faces across that direction become one and
// their outer neighbours are glued to each other (through a stack of
// flattened hexes when there are several).  In the dual, the surface and its
// triple points are removed and the chambers on its two sides merge.
// Nothing when the sheet crosses a hex in two directions (it meets itself),
// or when a face would end up glued to itself.
std::optional<Hex_complex> collapse_sheet(const Hex_complex& complex, const Sheet_analysis& analysis,
                                          std::uint32_t sheet);

// Putting a surface of faces in.  A sheet: one new hex per face, its bottom
// glued to one side of the face (the given dart's hex) and its top to the
// other, its side faces glued to the new hexes of the surface's next faces
// around each edge.  At every interior edge the surface has 0 or 2 of its
// faces; at a boundary edge 0, 1 or 2, and where it has 1 (the surface's
// border) the new hex's side face is left free: a strip of new boundary
// quads.  Boundary faces may be in the surface (a layer along the boundary).
// In the dual, the new surface splits the chambers it goes through and
// crosses each intersection curve at one of its faces: one triple point each.
//
// A pillow: the closed surface wrapped around the faces, two stacked hexes
// per face, folding over the faces' border, which must be interior edges
// with 1 face; boundary faces are refused.  In the dual it is the paper's
// closed cylinder that crosses each of these curve segments twice -- what
// separates a face glued to its own hex (a self-loop of the dual graph).
enum class Layer { sheet, pillow };
struct Layer_insertion {
  std::optional<Hex_complex> complex;
  std::vector<std::size_t> new_hexes;  // per face, in the order given: 1 (sheet) or 2 (pillow, bottom first)
  std::string problem;                 // why the faces are not such a surface
};
Layer_insertion insert_layer(const Hex_complex& complex, std::span<const Dart> faces, Layer kind = Layer::sheet);

// Pillowing a set of hexes: a sheet along the boundary of the set, its
// faces on the domain boundary included (repair/pillow.hpp on meshes).
Layer_insertion pillow_hexes(const Hex_complex& complex, std::span<const std::size_t> hexes);

}  // namespace hexcomb
