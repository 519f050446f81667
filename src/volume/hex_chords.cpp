#include "hexcomb/volume/hex_chords.hpp"

#include "hexcomb/kernel/orbit.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <tuple>

namespace hexcomb {

Hex_chord_analysis hex_chords(const Gmap<3>& g) {
  const std::size_t hex_count = g.number_of_darts() / reference_hex::darts;
  Hex_chord_analysis out;
  std::size_t count = 0;
  std::tie(out.chord_of_dart, count) = orbit_labels(g.number_of_darts(), [&](Dart d, auto&& emit) {
    emit(g.alpha(d, 0));
    emit(g.alpha(d, 1));
    emit(g.alpha(d, 3));
    emit(g.alpha(d, 2, 1, 0, 1, 2));  // the opposite face of the hex
  });
  out.chords.resize(count);
  // Reference faces 0-1, 2-4 and 3-5 are opposite: one axis each.
  constexpr std::array<int, 3> axis_face{0, 2, 3};
  for (Hex_index h : hex_indices(hex_count)) {
    std::array<std::uint32_t, 3> c{};
    for (std::size_t a = 0; a < 3; ++a) {
      c[a] = out.chord_of_dart[Hex_mesh::dart(h, 8 * axis_face[a])];
      Hex_chord& chord = out.chords[c[a]];
      ++chord.length;
      if (chord.hexes.empty() || chord.hexes.back() != h) chord.hexes.push_back(h);
      else if (chord.self_intersection_hexes.empty() || chord.self_intersection_hexes.back() != h)
        chord.self_intersection_hexes.push_back(h);
    }
    for (int f = 0; f < 6; ++f) {
      const Dart d = Hex_mesh::dart(h, 8 * f);
      if (g.is_free(d, 3)) {
        Hex_chord& chord = out.chords[out.chord_of_dart[d]];
        chord.ends.emplace_back(h, f);
        chord.closed = false;
      }
    }
  }
  return out;
}

}  // namespace hexcomb
