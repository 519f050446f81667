// Self-intersecting points of a chord and their types (Suzuki, Takahashi &
// Shepherd, §3 and §4.1).
//
// Around a self-intersection of an oriented closed curve the four regions
// have orders (i, i+1, i+2, i+1) in cyclic order; i is the point's minimum
// order.  Two self-intersecting points are of identical type when their
// minimum orders are equal, else distinct.  Moving the window adds the same
// constant to every order of a chord and reversing the chord maps i to
// -i-2, so the type of a pair depends on neither.
//
// The simple interior surface bounded by a chord with at most two
// self-intersections is then (a) a disk, (b) an orientable sweep surface with
// one self-intersection curve joining the two points (identical type), or (c)
// a non-orientable surface containing a Möbius band (distinct type).
#pragma once

#include "hexcomb/surface/window.hpp"

#include <array>
#include <optional>
#include <vector>

namespace hexcomb {

struct Self_intersection_point {
  std::size_t chord = 0;
  Quad_index quad{};
  std::array<std::size_t, 2> steps{};  // the two visits, in traversal order
  std::array<int, 4> orders{};         // of the regions at corners 0..3 of the quad
  int minimum_order = 0;
};

// The self-intersecting points of chord c, in the order of their first visit.
std::vector<Self_intersection_point> self_intersection_points(const Chords& chords, const Window_orders& window,
                                                              std::size_t c);
// True when orders, read cyclically, are (i, i+1, i+2, i+1) for some start.
bool has_crossing_pattern(const std::array<int, 4>& orders);

enum class Point_type { identical, distinct };
const char* to_string(Point_type t);
inline Point_type point_type(int minimum_order_a, int minimum_order_b) {
  return minimum_order_a == minimum_order_b ? Point_type::identical : Point_type::distinct;
}
inline Point_type point_type(const Self_intersection_point& a, const Self_intersection_point& b) {
  return point_type(a.minimum_order, b.minimum_order);
}

// What the paper derives for the interior surface bounded by one chord.
enum class Surface_class {
  disk,                  // (a) no self-intersection
  orientable_sweep,      // (b) two points of identical type
  non_orientable,        // (c) two points of distinct type: contains a Möbius band
  needs_partner,         // an odd number: the chord bounds a surface only with another chord (§4.2)
  needs_decomposition,   // four or more: circuits and triple-circuits (§5.1)
};
const char* to_string(Surface_class c);

// The class for a closed curve with self-intersecting points of these
// minimum orders (in any order).
Surface_class surface_class(const std::vector<int>& minimum_orders);
// The class for a chord with these self-intersecting points.
Surface_class surface_class(const std::vector<Self_intersection_point>& points);

}  // namespace hexcomb
