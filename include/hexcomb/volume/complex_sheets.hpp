// Sheet surgery on hex complexes: the primal side of taking an interior
// surface out of an arrangement and of putting one in, on complexes that
// need not be valid meshes (the stages of the paper's arrangement).
//
// A face is named by any one of its darts (Hex_complex::faces()).
#pragma once

#include "hexcomb/volume/hex_complex.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <cstdint>
#include <functional>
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
// With `trace`, also the faces of the result the sheet crossed and how many
// times (its hexes stacked there): insert_folded's input for putting it back.
struct Folded_layer;
std::optional<Hex_complex> collapse_sheet(const Hex_complex& complex, const Sheet_analysis& analysis,
                                          std::uint32_t sheet, Folded_layer* trace = nullptr);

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
  std::vector<Hex_index> new_hexes;    // per face, in the order given: 1 (sheet) or 2 (pillow, bottom first)
  std::string reason;                  // why the faces are not such a surface
};
Layer_insertion insert_layer(const Hex_complex& complex, std::span<const Dart> faces, Layer kind = Layer::sheet);

// The general layer: a surface crossing faces any number of times (a fold
// crosses one twice in a row).  Face i gets copies[i] stacked hexes, the
// bottom one on the given dart's side.  Around each edge, the copies in
// their order around it are joined in pairs of neighbours, every other gap:
// either gaps inside a stack (the surface turns over the face's edge) or gaps
// across the hexes between two faces.  Where there are two ways, `choose`
// gets the gaps in walking order and returns 0 (the first, third, ...) or 1.
// On a boundary edge the copies at the two ends may stay unpaired: their
// side faces become boundary quads.
struct Folded_layer {
  std::vector<Dart> faces;
  std::vector<std::uint8_t> copies;
};
struct Fold_gap {
  enum Kind { middle, sector } kind;
  std::uint32_t from_face, to_face;  // Hex_complex::faces() labels (equal for a middle gap)
};
using Fold_choice = std::function<int(std::uint32_t edge, std::span<const Fold_gap> gaps)>;
// The default: the way with more gaps across hexes to another face (the
// surface goes on), then with more folds, rather than around the edge back
// to the same face.  insert_layer uses it; it also puts Table 1's folded
// disk back from its copy counts.
int continue_across(std::uint32_t edge, std::span<const Fold_gap> gaps);
Layer_insertion insert_folded(const Hex_complex& complex, const Folded_layer& layer,
                              const Fold_choice& choose = continue_across);

// Pillowing a set of hexes: a sheet along the boundary of the set, its
// faces on the domain boundary included (repair/pillow.hpp on meshes).
Layer_insertion pillow_hexes(const Hex_complex& complex, std::span<const Hex_index> hexes);

}  // namespace hexcomb
