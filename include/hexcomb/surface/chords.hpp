// Chords (dual cycles) of a closed quad surface, as orbits of its 2-G-map.
//
// A chord enters a quad through one side, leaves it through the opposite side
// (Quad_surface::across = alpha_1 alpha_0 alpha_1) and steps into the next quad
// through the shared edge (alpha_2).  A quad has two segments, one for its
// sides {0, 2} and one for {1, 3}; every segment belongs to exactly one chord,
// so the chord lengths (quads crossed, with multiplicity) sum to 2F.  A chord
// self-intersects in a quad whose two segments are both its own; two chords
// cross in a quad holding one segment of each.
//
// Orientation.  On a consistently oriented surface the step
// phi(d) = alpha_2(across(d)) maps the dart at the left end of a quad's entry
// side (dart 8q+2s, at corner s of side s, "left" for a traveller going from
// side s to side s+2 with the quad counter-clockwise) to the dart at the left
// end of the next entry side.  So each chord, traversed in one direction, is
// one phi-cycle of even darts, and the darts record on which side of it every
// corner lies: entering quad q at side s, corner s is on the left and corner
// s+1 on the right.
//
// Numbering is canonical and depends on vertex ids only: chords are numbered
// in the order of the smallest edge (u, v), u < v, they cross; each chord
// starts there, entering the quad along whose side that edge runs from u to
// v.  So `hexcomb chords` of a surface and the boundary chords of a mesh of
// it (sheets.hpp, which numbers them the same way) agree whatever the order
// of the quads.
#pragma once

#include "hexcomb/surface/quad_surface.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hexcomb {

// Where a chord crosses a quad: the k-th step of chord `chord`.
struct Chord_step {
  std::uint32_t chord = 0;
  std::uint32_t step = 0;
};

// Two distinct chords and the quads where they cross (in increasing order).
struct Chord_crossing {
  std::size_t first = 0;
  std::size_t second = 0;
  std::vector<Quad_index> quads;
};

class Chords {
 public:
  explicit Chords(const Quad_surface& surface);

  std::size_t size() const { return start_.size() - 1; }
  std::size_t quad_count() const { return segment_.size() / 2; }
  Handle_range<Quad_index> quad_indices() const { return hexcomb::quad_indices(quad_count()); }

  // The entry darts of chord c in traversal order: darts(c)[k] is the dart at
  // the left end of the side through which the chord enters its k-th quad;
  // across() of it is on the exit side, alpha_2 of that is darts(c)[k+1].
  std::span<const Dart> darts(std::size_t c) const {
    return {darts_.data() + start_[c], start_[c + 1] - start_[c]};
  }
  // Quads crossed, with multiplicity.
  std::size_t length(std::size_t c) const { return start_[c + 1] - start_[c]; }
  Quad_index quad(std::size_t c, std::size_t k) const { return Quad_surface::quad_of(darts(c)[k]); }
  // The edge (Quad_surface::edge_labels numbering) through which step k enters.
  std::uint32_t entry_edge(std::size_t c, std::size_t k) const { return entry_edge_[start_[c] + k]; }
  // The side of quad(c, k) through which step k enters (0..3).
  int entry_side(std::size_t c, std::size_t k) const { return Quad_surface::side_of(darts(c)[k]); }

  // The segment holding side s of quad q: 2q + (s mod 2).
  static std::size_t segment(Quad_index q, int side) { return 2 * q.index() + static_cast<std::size_t>(side & 1); }
  // Which chord crosses segment `seg`, and at which step.
  Chord_step at_segment(std::size_t seg) const { return segment_[seg]; }
  // The chord crossing the side of dart d.
  std::size_t chord_of(Dart d) const { return segment_[segment(Quad_surface::quad_of(d), Quad_surface::side_of(d))].chord; }
  // The chords through sides {0,2} and {1,3} of quad q.
  std::array<std::size_t, 2> chords_of_quad(Quad_index q) const {
    return {segment_[segment(q, 0)].chord, segment_[segment(q, 1)].chord};
  }
  bool is_self_intersection(Quad_index q) const {
    return segment_[segment(q, 0)].chord == segment_[segment(q, 1)].chord;
  }

  // The change of the crossing chord's winding order along a path that goes
  // over side `side` of quad q from corner `from_corner` to the other end of
  // that side: +1 when from_corner is on the chord's right, -1 when on its left
  // (points on the left of an oriented curve have the larger order).
  int crossing_sign(Quad_index q, int side, int from_corner) const;

  // The quads chord c crosses twice, in the order of their first visit.
  std::vector<Quad_index> self_intersections(std::size_t c) const;
  // The two steps of chord c in quad q (q a self-intersection of c), in order.
  std::array<std::size_t, 2> steps_in(Quad_index q) const;
  // The quads where chords a != b cross, in increasing order.
  std::vector<Quad_index> crossings(std::size_t a, std::size_t b) const;
  // Every pair of distinct chords that cross, with their quads; pairs in
  // lexicographic order.  O(F log F).
  std::vector<Chord_crossing> pairwise_crossings() const;

 private:
  std::vector<Dart> darts_;              // all chords, concatenated
  std::vector<std::size_t> start_;       // chord c is darts_[start_[c], start_[c+1])
  std::vector<std::uint32_t> entry_edge_;
  std::vector<Chord_step> segment_;      // per segment 2q + (side mod 2)
};

}  // namespace hexcomb
