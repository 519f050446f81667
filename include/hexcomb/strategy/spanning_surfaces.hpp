// Interior surfaces spanning the single chord of a quad sphere, enumerated
// as arrangements: the surface alone in the ball, with a given number of
// triple points, dualized into a hex complex.
//
// A surface alone may have self-intersection curves that join two of its
// boundary self-crossings with no triple point on them (the paper's sweep
// for Schneiders' pyramid has one).  No hex complex bounded by the surface
// holds such a curve, so the complex gets a collar: a closed sheet along the
// boundary, one hex per quad, which crosses every curve where it reaches the
// boundary.  A bare curve is then a face shared by two collar hexes, and the
// surface's triple points are the other hexes.  Once later surfaces cross
// the bare curves, remove_collar() gives the complex bounded by the sphere.
//
// The search glues the triple points' hexes among themselves in every way
// (up to a symmetry of the first face) and onto the collar wherever the
// free faces match, and keeps one complex per isomorphism class that is a
// ball with manifold vertex links.
#pragma once

#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_complex.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace hexcomb {

// The collar of a quad surface: hex q on quad q, its top face (reference
// face 1) the quad itself, on the boundary; its bottom face (face 0) free,
// facing inwards; side faces glued across the surface's edges.
Hex_complex collar(const Quad_surface& surface);

struct Spanning_options {
  std::size_t triple_points = 2;  // 1 or 2 (hexes inside the collar)
  std::size_t bare_curves = 1;    // self-intersection curves without triple point
  // Called every 100,000 gluings with the count so far (progress).
  std::function<void(std::size_t gluings)> progress;
};

struct Spanning_surface {
  Hex_complex complex;  // collar hexes 0..F-1 as collar(), then the triple points
  std::uint32_t sheet = 0;              // the spanning surface's sheet
  bool orientable = true;
  long euler_characteristic = 0;
  std::size_t self_intersection_columns = 0;  // hex chords along which it meets itself
  std::vector<std::array<Quad_index, 2>> bare_curves;  // the two quads each one joins
};

struct Spanning_result {
  std::vector<Spanning_surface> surfaces;  // one per isomorphism class, orientable first
  std::size_t gluings_tried = 0;
  std::size_t complexes_found = 0;  // before removing isomorphic copies
};

// Nothing when the surface has more than one chord or the counts cannot fit
// (6 * triple_points faces against the quads not on bare curves).
std::optional<Spanning_result> spanning_surfaces(const Quad_surface& surface, const Spanning_options& options = {});

// The collar of a complex built on collar(surface) (its first F hexes)
// removed: nothing when a bare curve is still bare (its two collar hexes
// would leave no hex between two boundary quads) or the collar's sheet does
// not collapse.
std::optional<Hex_complex> remove_collar(const Hex_complex& complex, std::size_t collar_hexes);

}  // namespace hexcomb
