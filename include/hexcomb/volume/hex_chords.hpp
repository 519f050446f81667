// Hex chords: the columns of hexes dual to the mesh edges' classes, going
// through opposite faces of each hex.  As orbits of the 3-G-map: the darts
// of the faces crossed, under a0, a1, the opposite-face step
// a2 a1 a0 a1 a2 and a3.  An open chord ends on two boundary faces.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace hexcomb {

struct Hex_chord {
  std::vector<Hex_index> hexes;                     // hexes it goes through, increasing
  std::size_t length = 0;                           // hex crossings (a hex crossed twice counts twice)
  bool closed = true;                               // a cycle of hexes, no end on the boundary
  std::vector<std::pair<Hex_index, int>> ends;      // (hex, reference face) of its boundary faces
  std::vector<Hex_index> self_intersection_hexes;   // hexes it crosses in two or three directions
};

struct Hex_chord_analysis {
  std::vector<Hex_chord> chords;
  Dart_map<std::uint32_t> chord_of_dart;
};

// Any map of 48-dart hexes: a Hex_mesh's, or a Hex_complex's.
Hex_chord_analysis hex_chords(const Gmap<3>& hexes);
inline Hex_chord_analysis hex_chords(const Hex_mesh& mesh) { return hex_chords(mesh.map()); }

}  // namespace hexcomb
