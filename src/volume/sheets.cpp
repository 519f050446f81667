#include "hexcomb/volume/sheets.hpp"

#include "hexcomb/kernel/orbit.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "orbit_labels.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

int direction(Dart d) { return ref::direction_of(Hex_mesh::local_dart(d)); }

}  // namespace

Sheet_analysis sheets(const Gmap<3>& g) {
  const std::size_t hex_count = g.number_of_darts() / ref::darts;
  const std::size_t darts = g.number_of_darts();
  Sheet_analysis out;
  std::size_t count = 0;
  std::tie(out.sheet_of_dart, count) = orbit_labels(darts, [&](Dart d, auto&& emit) {
    emit(g.alpha(d, 0));
    emit(g.alpha(d, 2));
    emit(g.alpha(d, 3));
    emit(g.alpha(d, 1, 0, 1));
  });
  out.sheets.resize(count);
  const auto& sheet_of = out.sheet_of_dart;

  // Boundary chords on the alpha_3-free darts; beta_2 turns around the edge
  // inside the mesh to the next boundary dart.
  auto beta2 = [&](Dart d) {
    Dart e = g.alpha(d, 2);
    while (!g.is_free(e, 3)) e = g.alpha(e, 3, 2);
    return e;
  };
  constexpr std::uint32_t interior = std::numeric_limits<std::uint32_t>::max();
  out.boundary_chord_of_dart.assign(darts, interior);
  {
    std::uint32_t next = 0;
    Orbit_walk chord(
        [&](Dart d, auto&& emit) {
          emit(g.alpha(d, 0));
          emit(g.alpha(d, 1, 0, 1));
          emit(beta2(d));
        },
        [&](Dart e) {
          if (out.boundary_chord_of_dart[e] != interior) return false;
          out.boundary_chord_of_dart[e] = next;
          return true;
        });
    for (Dart d : g.darts())
      if (g.is_free(d, 3) && out.boundary_chord_of_dart[d] == interior) {
        chord.restart(d);
        chord.run();
        ++next;
      }
    out.boundary_chord_count = next;
  }

  // The sheet's cells as a surface: quads = (hex, direction), vertices = mesh
  // edges <a0, a2, a3>, edges = <a0, a1 a0 a1, a3>.
  const auto [edge_of, edge_count] = g.orbit_labels(cell_alphas<3>(1));
  const auto [side_of, side_count] = orbit_labels(darts, [&](Dart d, auto&& emit) {
    emit(g.alpha(d, 0));
    emit(g.alpha(d, 3));
    emit(g.alpha(d, 1, 0, 1));
  });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> vertices, sides, chords;
  vertices.reserve(darts / 4);
  sides.reserve(darts / 4);
  for (Hex_index h : hex_indices(darts / reference_hex::darts))
    for (int k = 0; k < reference_hex::darts; k += 2) {  // every orbit here holds an even dart (a0 pairs 2i with 2i+1)
      const Dart d = Hex_mesh::dart(h, k);
      vertices.emplace_back(sheet_of[d], edge_of[d]);
      sides.emplace_back(sheet_of[d], side_of[d]);
      if (out.boundary_chord_of_dart[d] != interior) chords.emplace_back(sheet_of[d], out.boundary_chord_of_dart[d]);
    }
  const auto v_count = detail::count_distinct(std::move(vertices), count);
  const auto e_count = detail::count_distinct(std::move(sides), count);
  std::sort(chords.begin(), chords.end());
  chords.erase(std::unique(chords.begin(), chords.end()), chords.end());
  for (const auto& [s, c] : chords) out.sheets[s].boundary_chords.push_back(c);

  // Quads, hexes and self-intersections, one representative dart per (hex, direction).
  const auto& representative = ref::first_dart_in_direction;
  const Hex_chord_analysis columns = hex_chords(g);
  for (Hex_index h : hex_indices(hex_count)) {
    std::array<std::uint32_t, 3> s{};
    for (int dir = 0; dir < 3; ++dir) s[static_cast<std::size_t>(dir)] = sheet_of[Hex_mesh::dart(h, representative[static_cast<std::size_t>(dir)])];
    for (int dir = 0; dir < 3; ++dir) {
      Sheet& sheet = out.sheets[s[static_cast<std::size_t>(dir)]];
      ++sheet.quads;
      if (sheet.hexes.empty() || sheet.hexes.back() != h) sheet.hexes.push_back(h);
    }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        if (s[static_cast<std::size_t>(a)] != s[static_cast<std::size_t>(b)]) continue;
        Sheet& sheet = out.sheets[s[static_cast<std::size_t>(a)]];
        if (sheet.self_intersection_hexes.empty() || sheet.self_intersection_hexes.back() != h)
          sheet.self_intersection_hexes.push_back(h);
        // Directions a and b meet along the column of the third direction c,
        // which crosses the faces having no edge of direction c.
        const int c = 3 - a - b;
        for (int f = 0; f < 6; ++f) {
          const Dart d = Hex_mesh::dart(h, 8 * f);
          if (direction(d) != c && direction(g.alpha(d, 1)) != c) {
            sheet.self_intersection_chords.push_back(columns.chord_of_dart[d]);
            break;
          }
        }
      }
  }

  // Orientability: a0 keeps a sheet dart's side, the other steps flip it.
  two_colouring(
      darts,
      [&](Dart d, auto&& emit) {
        const auto step = [&](Dart e, bool flip) {
          if (e != d) emit(e, flip);  // not alpha_3-free
        };
        step(g.alpha(d, 0), false);
        step(g.alpha(d, 1, 0, 1), true);
        step(g.alpha(d, 2), true);
        step(g.alpha(d, 3), true);
      },
      [&](Dart d) { out.sheets[sheet_of[d]].orientable = false; });

  for (std::size_t s = 0; s < count; ++s) {
    Sheet& sheet = out.sheets[s];
    sheet.edges = v_count[s];
    sheet.closed = sheet.boundary_chords.empty();
    sheet.euler_characteristic =
        static_cast<long>(v_count[s]) - static_cast<long>(e_count[s]) + static_cast<long>(sheet.quads);
    std::sort(sheet.self_intersection_chords.begin(), sheet.self_intersection_chords.end());
    sheet.self_intersection_chords.erase(
        std::unique(sheet.self_intersection_chords.begin(), sheet.self_intersection_chords.end()),
        sheet.self_intersection_chords.end());
  }
  return out;
}

Sheet_analysis sheets(const Hex_mesh& mesh) {
  Sheet_analysis out = sheets(mesh.map());
  // Each boundary chord's smallest edge (u, v), u < v, among the edges of
  // its darts; ranking the chords by it gives Chords' numbering.
  constexpr std::uint32_t interior = std::numeric_limits<std::uint32_t>::max();
  using Edge_key = std::pair<Vertex_id, Vertex_id>;
  std::vector<Edge_key> smallest(out.boundary_chord_count, {no_vertex, no_vertex});
  const Gmap<3>& g = mesh.map();
  for (Dart d : g.darts()) {
    const std::uint32_t c = out.boundary_chord_of_dart[d];
    if (c == interior) continue;
    const Vertex_id u = mesh.vertex(d), v = mesh.vertex(g.alpha(d, 0));
    smallest[c] = std::min(smallest[c], Edge_key{std::min(u, v), std::max(u, v)});
  }
  std::vector<std::uint32_t> order(out.boundary_chord_count);
  for (std::uint32_t c = 0; c < order.size(); ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return smallest[a] < smallest[b]; });
  std::vector<std::uint32_t> rank(order.size());
  for (std::uint32_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
  for (std::uint32_t& c : out.boundary_chord_of_dart)
    if (c != interior) c = rank[c];
  for (Sheet& sheet : out.sheets) {
    for (std::size_t& c : sheet.boundary_chords) c = rank[c];
    std::sort(sheet.boundary_chords.begin(), sheet.boundary_chords.end());
  }
  return out;
}

}  // namespace hexcomb
