// Collapsing quads along a diagonal: the two opposite corners of each quad
// glued into one vertex, the quad gone, and its two pairs of sides meeting
// at the glued corner glued into single edges.
//
// On a quad that a chord crosses twice, this smooths the crossing: the two
// passes no longer cross but turn into each other, one way or the other
// depending on the diagonal.  It is what collapsing a column of hexes along
// the same diagonal of its cross-sections does to the boundary, so it is the
// boundary side of taking a self-intersection curve out of an interior
// surface (column_insertion.hpp puts it back).
#pragma once

#include "hexcomb/surface/chord_collapse.hpp"
#include "hexcomb/surface/quad_surface.hpp"

#include <span>

namespace hexcomb {

struct Diagonal {
  Quad_index quad{};
  int corner = 0;  // 0 or 1: corners corner and corner + 2 are glued
};

// The gluing in the record a chord collapse uses (rep, kept, quads; no
// sides).  Nothing when a kept quad would repeat a vertex (the glued corners
// were already joined some other way).  Whether the result is a quad sphere
// that bounds a mesh is for Quad_surface::from_soup and hexability_problems.
std::optional<Chord_collapse> collapse_diagonals(const Quad_surface& s, std::span<const Diagonal> diagonals);

}  // namespace hexcomb
