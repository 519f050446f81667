// Sheets (interior surfaces, the dual surfaces of a hex mesh) as orbits of
// the 3-G-map: the darts on a class of edges connected by "opposite edge in
// a face" (a1 a0 a1), "other face at the edge" (a2), "other vertex" (a0) and
// "neighbouring hex" (a3).  A sheet is an abstract surface with one quad per
// (hex, direction) it crosses, one vertex per mesh edge, one edge per (face,
// pair of opposite edges); its border lies on the boundary and is made of
// boundary chords.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <vector>

namespace hexcomb {

struct Sheet {
  std::vector<Hex_index> hexes;                // hexes it crosses, increasing
  std::size_t quads = 0;                       // (hex, direction) crossings; > hexes when self-intersecting
  std::size_t edges = 0;                       // mesh edges of the sheet (its vertices as a surface)
  long euler_characteristic = 0;
  bool orientable = true;
  bool closed = true;                          // no border on the mesh boundary
  std::vector<std::size_t> boundary_chords;    // ids of the boundary chords bounding it
  // Hexes crossed in two or three directions, and the hex chords (columns)
  // along which the sheet meets itself there.
  std::vector<Hex_index> self_intersection_hexes;
  std::vector<std::size_t> self_intersection_chords;
  bool self_intersecting() const { return !self_intersection_hexes.empty(); }
  // A disk: orientable, Euler characteristic 1, bounded by one chord.
  bool is_disk() const { return orientable && euler_characteristic == 1 && boundary_chords.size() == 1; }
};

struct Sheet_analysis {
  std::vector<Sheet> sheets;
  Dart_map<std::uint32_t> sheet_of_dart;  // per dart of the mesh
  // Boundary chords: orbits of the alpha_3-free darts under a0, a1 a0 a1 and
  // the boundary alpha_2; -1 (max) for interior darts.  On a Hex_mesh they
  // are numbered as chords.hpp numbers the chords of the boundary surface
  // (by their smallest edge in vertex ids); on a bare map, by first dart.
  std::size_t boundary_chord_count = 0;
  Dart_map<std::uint32_t> boundary_chord_of_dart;
};

// Any map of 48-dart hexes: a Hex_mesh's, or a Hex_complex's.
Sheet_analysis sheets(const Gmap<3>& hexes);
Sheet_analysis sheets(const Hex_mesh& mesh);

}  // namespace hexcomb
