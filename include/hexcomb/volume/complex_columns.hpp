// Column surgery on hex complexes: taking a column of hexes out along a
// diagonal of its cross-sections, and putting one in along a ladder.  It is
// how an interior surface loses or gains a self-intersection curve between
// two boundary points, so it is the step by which the paper's general
// surfaces are composed from basic ones, one pair of base points after
// another (§5), read on the dual side.
//
// Collapsing a column glues corners a and c of every cross-section: its a-
// and c-lines become one path of edges, and on either side faces ab and cb
// (resp. ad and cd) of each column hex become one face, a fin, their outer
// neighbours glued to each other.  The two sheets crossing along the column
// are smoothed into each other there.  On the boundary the column's end
// quads collapse along their diagonals (diagonal_collapse.hpp).
//
// Putting a column back needs that path and the two fins: a ladder.  Along a
// path of edges e1 ... em between two boundary vertices, fin k has one
// interior face at each path edge, consecutive faces sharing an edge at the
// path vertex between them (a rung), the first and last rungs on the
// boundary.  Each fin face is split into two and column hex i goes in
// between.  Complexes may be anything glued face to face, so the
// operations are plain regluing of darts; whether the result is a mesh is for
// Hex_complex::to_hex_mesh() to say.
#pragma once

#include "hexcomb/volume/hex_complex.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

// Per column hex i, the dart of fin 0's face and of fin 1's face in the hex
// on side 0 (the a side), at the path's vertex before edge i, on that edge.
struct Ladder {
  std::vector<Dart> fin0, fin1;
  std::size_t length() const { return fin0.size(); }
};

// The column starting at boundary dart `start` (alpha_3-free): its first hex
// is start's, entered through start's face; corner a is start's vertex, b
// the other end of its edge.  The column goes through opposite faces until it
// reaches the boundary again.  Nothing, and the reason in `why` when given,
// when it passes a hex twice, when a side face of a column hex is on the
// boundary or glued to the column, or when a fin would be glued to itself.
struct Column_collapse {
  Hex_complex complex;  // the other hexes, in their order
  Ladder ladder;        // where insert_column() puts the column back
};
std::optional<Column_collapse> collapse_column(const Hex_complex& complex, Dart start, std::string* why = nullptr);

// The column along the ladder, hex i between the two halves of fin 0's and
// fin 1's face i; the new hexes come last, in the ladder's order.  Nothing
// when a fin dart is on the boundary.
std::optional<Hex_complex> insert_column(const Hex_complex& complex, const Ladder& ladder);

// A surface's self-intersection curves taken out one after another (§5's
// composition read backwards): while some sheet meets itself along an open
// column that collapses (from the darts of its first end face in order),
// that column is collapsed.  stages[0] is the input, stages[i + 1] the
// complex after collapsing ladders[i]'s column.
struct Column_decomposition {
  std::vector<Hex_complex> stages;
  std::vector<Ladder> ladders;
};
Column_decomposition decompose_columns(const Hex_complex& complex);

// The columns put back, last collapsed first, each ladder's darts carried
// over to the complex rebuilt so far through its isomorphism with the stage
// the ladder was taken from.  Gives a complex isomorphic to stages[0];
// nothing when a stage does not come back.
std::optional<Hex_complex> recompose_columns(const Column_decomposition& d);

// Where ladders start and end.  start: the boundary darts at the start
// vertex on its two first rungs, on boundary quads of side 0.  end_rungs:
// the two boundary edges (Hex_complex::edges() labels) the last rungs must
// be, in either order.
struct Ladder_ends {
  std::array<Dart, 2> start{};
  std::array<std::uint32_t, 2> end_rungs{};
};

struct Ladder_options {
  std::size_t max_length = 6;  // column hexes
  std::size_t max_ladders = 64;
};

// The ladders between the ends, shortest first.  The path may touch the
// boundary on its way, pass a vertex twice or end where it began (the
// column's end quads then share the glued corner).
std::vector<Ladder> ladders(const Hex_complex& complex, const Ladder_ends& ends, const Ladder_options& options = {});

}  // namespace hexcomb
