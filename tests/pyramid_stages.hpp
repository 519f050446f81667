// Test inputs for the paper's Schneiders' pyramid arrangement: the pyramid,
// its Table 1 complex, the pyramid with its 8-chord collapsed (the 24-chord
// alone on the sphere) and the loop along which the 8-chord's disk meets the
// boundary of a complex bounded by that smaller surface.
#pragma once

#include "corpus_path.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/surface/chord_collapse.hpp"
#include "hexcomb/volume/face_surfaces.hpp"
#include "hexcomb/volume/hex_complex.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace hexcomb::test {

inline Hex_complex table1() {
  return Hex_complex(io::read_hex_mesh(corpus("arrangement/suzuki2005_table1_20hex.nas")).mesh);
}

inline Quad_surface pyramid() {
  return Quad_surface::from_soup(io::read_surface(corpus("arrangement/schneiders_pyramid.txt")));
}

// The pyramid's 8-chord collapsed, with the rails of its strip: the loop of
// edges (compact ids, smaller first) where the disk meets the boundary.
struct Without_8_chord {
  Quad_surface surface;
  Quad_map<Quad_index> pyramid_quad;                     // per quad of surface
  std::vector<std::pair<Vertex_id, Vertex_id>> loop;     // sorted
};
inline Without_8_chord pyramid_without_8_chord() {
  const Quad_surface pyr = pyramid();
  const Chords chords(pyr);
  const std::size_t c = chords.length(0) == 8 ? 0 : 1;
  const auto col = collapse_chord(pyr, chords, c);
  REQUIRE(col);
  const Compact_collapse small = compact(*col, pyr.vertex_count(), "pyramid without its 8-chord");
  Vertex_map<Vertex_id> id(pyr.vertex_count(), no_vertex);
  for (Vertex_id v : small.original.keys()) id[small.original[v]] = v;
  std::vector<std::pair<Vertex_id, Vertex_id>> loop;
  for (std::size_t k = 0; k < chords.length(c); ++k) {
    const Quad& q = pyr.quads()[chords.quad(c, k)];
    const int s = chords.entry_side(c, k);
    for (int r : {s + 1, s + 3}) {  // the two sides the chord does not cross
      const Vertex_id a = id[col->rep[q[static_cast<std::size_t>(r % 4)]]];
      const Vertex_id b = id[col->rep[q[static_cast<std::size_t>((r + 1) % 4)]]];
      loop.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(loop.begin(), loop.end());
  loop.erase(std::unique(loop.begin(), loop.end()), loop.end());
  return {Quad_surface::from_soup(small.soup), Quad_map<Quad_index>(col->kept), loop};
}

// The border for the 8-chord's disk in a complex bounded by the smaller
// surface: the complex's edges over the loop, through an isomorphism of
// boundaries (any one: they all map the loop alike on this surface).
inline Face_surface_rules eight_chord_disk_rules(const Hex_complex& k, const Without_8_chord& w) {
  const Hex_complex::Boundary b = k.boundary();
  const auto iso = isomorphism(b.map, w.surface.map());
  REQUIRE(iso);
  const Hex_complex::Cells edges = k.edges();
  Face_surface_rules rules;
  rules.boundary_faces = true;
  for (Dart d : b.map.darts()) {
    const Dart m = (*iso)[d];
    const Vertex_id u = w.surface.vertex(m), v = w.surface.vertex(w.surface.map().alpha(m, 0));
    if (std::binary_search(w.loop.begin(), w.loop.end(), std::make_pair(std::min(u, v), std::max(u, v))))
      rules.border.push_back(edges.of_dart[b.of_dart[d]]);
  }
  std::sort(rules.border.begin(), rules.border.end());
  rules.border.erase(std::unique(rules.border.begin(), rules.border.end()), rules.border.end());
  return rules;
}

inline std::uint32_t sheet_with_quads(const Sheet_analysis& sa, std::size_t quads) {
  for (std::uint32_t i = 0; i < sa.sheets.size(); ++i)
    if (sa.sheets[i].quads == quads) return i;
  FAIL("no sheet with ", quads, " quads");
  return 0;
}

inline bool boundary_is(const Hex_complex& k, const Quad_surface& s) {
  return isomorphism(k.boundary().map, s.map()).has_value();
}

}  // namespace hexcomb::test
