// The paper's window (Suzuki, Takahashi & Shepherd, §3): the quad sphere
// drawn in the plane with one quad, the window, as the outer face, and the
// order (winding number) of every region of the plane with respect to each
// chord, computed combinatorially.
//
// Regions.  The chords cut the sphere into one region per vertex (the dual
// face around it), so "the order of a region" is the order of a vertex.
//
// The window quad.  The point at infinity lies inside the window, in the
// corner region at corner `infinity_corner` (0 by default); the window's own
// chord segments are drawn through the outer face around the rest of the
// picture, on the side away from that corner.  So the region at infinity is
// the region of the vertex at that corner of the window, of order 0, and
// every vertex, the window's corners included, gets a well-defined order.
// Another corner or another window moves infinity across some chords; this
// adds a constant to every order of those chords, which is the paper's
// remark that a "jump" over the window does not change point types.
//
// Orders.  A chord is oriented by its traversal (see chords.hpp); points on
// its left have order one more than points on its right.  The order of a
// vertex w.r.t. chord c is the signed number of times any vertex-edge path
// from infinity to it crosses c; it does not depend on the path because every
// closed curve on a sphere bounds (so the surface must be a sphere).
//
// Cost: O(V + F) for all chords, the orders being kept only at the corners
// of the quads each chord crosses; region_orders() gives all vertices for
// one chord in O(V).
#pragma once

#include "hexcomb/surface/chords.hpp"

#include <array>
#include <vector>

namespace hexcomb {

// Calls f(e, w) for every edge around vertex v, once each: e is a dart at v on
// that edge, w the vertex at its other end.
template <typename F>
void for_each_edge_at(const Quad_surface& s, Vertex_id v, F&& f) {
  const Dart first = s.dart_at(v);
  Dart e = first;
  do {
    f(e, s.vertex(s.map().alpha(e, 0)));
    e = s.map().alpha(e, 1, 2);
  } while (e != first);
}

// A deterministic window: the first quad that is no chord's self-intersection
// (a picture whose outer face is a plain crossing reads best), else quad 0.
Quad_index default_window_quad(const Chords& chords);

class Window_orders {
 public:
  // Throws Surface_error (not_a_sphere) when the surface is not a sphere, and
  // std::out_of_range for a window quad or corner out of range.
  Window_orders(const Quad_surface& surface, const Chords& chords, Quad_index window_quad, int infinity_corner = 0);

  Quad_index window_quad() const { return window_; }
  int infinity_corner() const { return corner_; }
  // The vertex whose region contains the point at infinity (order 0 for every chord).
  Vertex_id infinity_vertex() const { return infinity_; }

  // The orders w.r.t. chord c of the four corners (0..3) of the quad that
  // chord c crosses at step k.
  const std::array<int, 4>& corner_orders(std::size_t c, std::size_t k) const { return orders_[start_[c] + k]; }

  // The order of every vertex w.r.t. chord c.  O(V).
  Vertex_map<int> region_orders(const Quad_surface& surface, const Chords& chords, std::size_t c) const;

 private:
  Quad_index window_{};
  int corner_ = 0;
  Vertex_id infinity_{0};
  std::vector<std::size_t> start_;  // step index offsets, as in Chords
  std::vector<std::array<int, 4>> orders_;
};

}  // namespace hexcomb
