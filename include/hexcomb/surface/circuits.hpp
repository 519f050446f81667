// Circuits, triple-circuits and the decomposition of a chord with many
// self-intersections into basic interior surfaces (Suzuki, Takahashi &
// Shepherd §5.1), on the closed curve's sequence of visits alone.
//
// Definitions as used here (the paper's, made exact):
//  - a closed curve is the cyclic sequence of quads it visits; its
//    self-intersecting points are the quads it visits twice;
//  - a circuit is the part of the curve from one visit of a self-intersecting
//    point P to the other (either way round) that visits no other quad twice;
//    P is its base point.  Other points may be visited once: those are
//    crossings between this circuit and the rest of the curve;
//  - two circuits are coincident when they share a base point, adjacent when
//    both are coincident with a third;
//  - a triple-circuit (L, M, R) has base points P != Q: L is a circuit at P,
//    R a circuit at Q, the two loops do not overlap (P's visits do not
//    interleave Q's), and the middle M is the rest of the curve, through P and
//    Q once each.  L, M coincide at P, M, R at Q; L and R are adjacent.  Its
//    basic interior surface carries the basic self-intersection curve from P
//    to Q and is orientable exactly when P and Q are of identical type;
//  - recursively, M is decomposed in turn once L and R are cut off; when M
//    visits no quad twice it is itself a circuit and the decomposition ends.
//    Self-intersecting points never used as base points are left as crossings
//    between circuits (joined by the other self-intersection curves of §5.2).
// The choices are not unique; decompositions() enumerates them (bounded),
// orientable ones first.
#pragma once

#include "hexcomb/surface/point_type.hpp"

#include <cstddef>
#include <map>
#include <vector>

namespace hexcomb {

// A closed curve to decompose: a chord, or two chords connected into one
// (connected_cycle.hpp).
struct Closed_curve {
  std::vector<Quad_index> quads;            // cyclic sequence of visits
  std::map<Quad_index, int> minimum_order;  // per self-intersecting point (quad visited twice)
};

// Chord c as a closed curve, its steps as positions, minimum orders from the window.
Closed_curve chord_curve(const Chords& chords, const Window_orders& window, std::size_t c);

struct Circuit {
  Quad_index base{};                // quad of the base point
  std::vector<std::size_t> visits;  // positions in the curve, from one visit of the base to the other, both included
  std::vector<Quad_index> crossings;  // self-intersecting points the circuit visits once
};

// Every circuit of the curve: for each self-intersecting point, each of its
// two arcs that visits no other quad twice.
std::vector<Circuit> circuits(const Closed_curve& curve);

struct Triple_circuit {
  Quad_index p{}, q{};       // base points (quads)
  Circuit left, right;       // at p and at q
  std::vector<std::size_t> middle;  // positions of M: from p to q and from q back to p, each once
  bool middle_is_circuit = false;   // M visits no quad twice
  Point_type type = Point_type::identical;
  bool orientable() const { return type == Point_type::identical; }
  // Self-intersecting points with their two visits in different circuits.
  std::vector<Quad_index> crossings;
};

// The triple-circuits of the whole curve (the first step of a decomposition).
std::vector<Triple_circuit> triple_circuits(const Closed_curve& curve);

struct Decomposition {
  std::vector<Triple_circuit> triples;   // in order; each on the middle left by the previous one
  std::vector<Quad_index> unpaired;      // self-intersecting points never used as base points
  std::size_t orientable_count() const;
};

struct Decomposition_options {
  std::size_t max_decompositions = 8;   // distinct results kept
  std::size_t max_steps = 20000;        // triple-circuits tried in all
};

// Decompositions of the curve, distinct as sets of base-point pairs, best
// first: fewer unpaired points, then more orientable basic surfaces.
std::vector<Decomposition> decompositions(const Closed_curve& curve, const Decomposition_options& options = {});

}  // namespace hexcomb
