// The self-intersecting points of a chord paired into the curves of its
// interior surface, at any number of points (docs/PAIRING.md).
//
// The decomposition of circuits.hpp enumerates triple-circuits and stops at
// a few dozen points; real surfaces have chords with hundreds.  Here one
// decomposition is built greedily, in rounds over the curve:
//  - a round finds the curve's innermost loops (a loop at P: the arc between
//    P's two visits; innermost: no other point has both visits inside it),
//    keeps a largest set of pairwise disjoint ones, and pairs them in curve
//    order.  A pair (P, Q) is a triple-circuit with L and R its loops: P and
//    Q are the ends of one self-intersection curve, of the orientable
//    (identical type) or Möbius (distinct type) kind.  Both loops are cut
//    off, so P and Q become single visits of what is left;
//  - when no two disjoint loops are left, the points still visited twice
//    are interleaved (P Q P Q ...); they are paired in order of their first
//    visit, each pair one self-intersection curve of the surface of what is
//    left, with the same type rule; an odd count leaves one point for a
//    partner chord (the parity rule of §4.2);
//  - every other point has its two visits on two different pieces (loops
//    cut off, or the rest); two closed curves on a sphere cross an even
//    number of times, so the crossings of two pieces pair up, in order along
//    the earlier piece: each pair is an intersection curve of the two
//    pieces' surfaces.
// Every point is thereby paired exactly once, or left alone when the count
// is odd.  A round costs O(n) for a curve of n visits and cuts at least two
// points off, so the whole is O(n k) for k points at worst and near O(n)
// when loops are nested shallowly, as on the gmsh surfaces.
#pragma once

#include "hexcomb/surface/circuits.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace hexcomb {

struct Point_pair {
  enum class Kind {
    triple_circuit,  // base points of two disjoint loops cut off together
    interleaved,     // two points of what is left when no loops are disjoint
    crossing,        // two crossings of the same two pieces
  };
  Kind kind = Kind::triple_circuit;
  Quad_index p{}, q{};
  Point_type type = Point_type::identical;  // from the minimum orders of p and q
  // The pieces the curve joining p and q lies between: for a crossing pair
  // the two pieces, otherwise the piece the pair's points were on.
  std::size_t piece_a = 0, piece_b = 0;
};

const char* to_string(Point_pair::Kind kind);

struct Self_intersection_pairing {
  std::vector<Point_pair> pairs;
  std::optional<Quad_index> unpaired;  // the one point left when the count is odd
  // Per position of the curve, the piece that visit belongs to: 0 is what is
  // left at the end; loops cut off are numbered from 1 in the order cut.
  std::vector<std::size_t> piece;
  std::size_t pieces = 1;
  std::size_t rounds = 0;
};

Self_intersection_pairing pair_self_intersections(const Closed_curve& curve);

}  // namespace hexcomb
