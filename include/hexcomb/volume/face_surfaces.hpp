// Surfaces made of faces of a hex complex -- the candidates for insert_layer
// (complex_sheets.hpp), i.e. the interior surfaces that can be put into an
// arrangement without refining it: a set of faces with 0 or 2 of them at
// every edge, except the prescribed border edges (on the boundary) where
// there is exactly 1 -- or, for a pillow, 0, 1 or 2 at interior edges and
// none at boundary edges.  In the dual, each face is an intersection-curve
// segment the new surface crosses once.
#pragma once

#include "hexcomb/volume/hex_complex.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace hexcomb {

struct Face_surface_rules {
  std::vector<std::uint32_t> border;   // edge labels (Hex_complex::edges()) with exactly one face
  bool boundary_faces = false;         // boundary faces may belong to the surface (a layer along it)
  bool folds = false;                  // interior edges may hold 1 face: the faces of a pillow (Layer::pillow)
  // Above 1: a face may be crossed up to this many times (insert_folded);
  // the copies at every edge must then be even in number, odd at the border.
  std::uint8_t max_copies = 1;
  std::size_t max_faces = std::numeric_limits<std::size_t>::max();  // faces, or copies in all
};

// Calls found(faces), with face labels of Hex_complex::faces() in
// increasing order, for every non-empty face set meeting the rules, until it
// returns false.  Backtracking over faces in breadth-first order from the
// border, pruned by the count at each edge once all its faces are decided.
// Returns the number of surfaces reported.
std::size_t for_each_face_surface(const Hex_complex& complex, const Face_surface_rules& rules,
                                  const std::function<bool(std::span<const std::uint32_t>)>& found);
// The same with copies per face (all 1 unless rules.max_copies > 1).
std::size_t for_each_face_surface(
    const Hex_complex& complex, const Face_surface_rules& rules,
    const std::function<bool(std::span<const std::uint32_t> faces, std::span<const std::uint8_t> copies)>& found);

}  // namespace hexcomb
