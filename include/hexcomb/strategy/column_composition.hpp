// Composition by a pair of base points (Suzuki, Takahashi & Shepherd §5):
// a chord's interior surface gets the self-intersection curve of one
// triple-circuit's basic surface, on top of an arrangement of the surface
// with that pair of self-crossings smoothed.
//
// The pairs: the base points P and Q of the chord's triple-circuits first
// (identical type first, the paper's orientable choice), then any other two
// of its self-intersecting points, which a self-intersection curve may join
// as well.  The quads P and Q collapse along a diagonal each
// (diagonal_collapse.hpp): the chord's crossings there are smoothed, leaving
// a smaller sphere S'.  A mesh of S' is found (the search), wrapped in one or
// two closed cylinders (pillows of all its hexes, which give the glued
// corners of P and Q interior room), and a column of hexes is opened from P
// to Q along a ladder (complex_columns.hpp).  The column is the
// self-intersection curve: the two smoothed sheets cross along it again.
// Convexity lost on the way is recovered by cylinders (repair.hpp), and only
// certified meshes bounded by the surface come out.
#pragma once

#include "hexcomb/repair/repair.hpp"
#include "hexcomb/strategy/search.hpp"
#include "hexcomb/surface/point_type.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

struct Composition_options {
  double time_limit_seconds = 10.0;
  std::size_t max_quads = 200;         // larger surfaces are not tried (chord analysis, ladders)
  std::size_t max_ladder_length = 8;   // column hexes
  std::size_t max_ladders = 64;        // per smoothing, cylinder count and side
  std::size_t cylinders = 2;           // tried with 1 up to this many cylinders
  Search_options inner;                // the mesh of the smoothed surface
  // Then the smoothings that gave the smallest meshes (at most `polished`)
  // again, the search improving its first mesh for this many more nodes
  // (a node budget, so that the result is the same on every machine; 0: not
  // again).
  std::uint64_t polish_nodes = 20000;
  std::size_t polished = 1;
  // When no column opened at all: the search of each smoothed sphere run
  // again for this long, going through its meshes until a column opens in
  // one (most have no room: the ladder needs a wall at each glued corner).
  // 0: not run.  It reaches a few more surfaces, at a cost of seconds each.
  double column_search_seconds = 0;
  Repair_options recovery;             // after the column
  Composition_options() {
    inner.time_limit_seconds = 2.0;
    recovery.time_limit_seconds = 5.0;
  }
};

// The pair that gave the mesh, and the hexes of each stage.
struct Composition_step {
  std::size_t chord = 0;
  Quad_index p{}, q{};  // base point quads
  Point_type type = Point_type::identical;
  bool triple_circuit = true;  // the base points of a triple-circuit, or another pair of the chord's points
  std::size_t chord_length = 0;
  std::size_t chord_self_intersections = 0;
  std::size_t inner_quads = 0;   // of the smoothed surface
  std::size_t inner_hexes = 0;   // its mesh
  std::size_t cylinders = 0;     // closed cylinders around it
  std::size_t cylinder_hexes = 0;
  std::size_t column_hexes = 0;
  std::size_t recovery_pillows = 0;
  std::size_t recovery_hexes = 0;
  // The chord's sheet in the result: the one meeting itself along the
  // column from P to Q.
  bool orientable = true;
  long euler_characteristic = 0;
  std::size_t self_intersection_columns = 0;
};

struct Composition_result {
  std::optional<Hex_mesh> mesh;  // certified, bounded by the surface exactly
  std::optional<Composition_step> step;
  // What was tried: smoothings whose surface bounds a mesh, ladders found,
  // columns whose complex was a mesh bounded by the surface.
  std::size_t smoothings = 0, ladders = 0, columns = 0;
  std::string reason;  // why there is no mesh
  bool ok() const { return mesh.has_value(); }
};

// The smallest certified mesh over the pairs of base points of every chord
// (its triple-circuits first, then any two of its self-intersecting points),
// both diagonals at each, one and two cylinders, and the ladders found,
// within the limits; then the smoothings that gave one polished.
Composition_result compose_by_base_points(const Quad_surface& surface, const Composition_options& options = {});

}  // namespace hexcomb
