#include "hexcomb/strategy/arrangement_claim.hpp"

#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/window.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <algorithm>

namespace hexcomb {

std::size_t Sheet_claim_report::counterexamples() const {
  return static_cast<std::size_t>(std::count_if(cases.begin(), cases.end(), [](const Sheet_claim_case& c) { return !c.agrees(); }));
}

Sheet_claim_report check_sheet_claim(const Hex_mesh& mesh) { return check_sheet_claim(mesh, sheets(mesh), hex_chords(mesh)); }

Sheet_claim_report check_sheet_claim(const Hex_mesh& mesh, const Sheet_analysis& sa, const Hex_chord_analysis& columns) {
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  // Boundary quad of each free hex face, numbered as Hex_mesh::boundary() lists them.
  std::vector<Quad_index> boundary_quad(reference_hex::faces.size() * mesh.hex_count(), no_quad);
  std::size_t next = 0;
  for (Hex_index h : mesh.hex_indices())
    for (int f = 0; f < 6; ++f)
      if (mesh.map().is_free(Hex_mesh::dart(h, 8 * f), 3)) boundary_quad[Hex_mesh::face_use(h, f)] = quad_at(next++);
  const Quad_soup soup = compacted(mesh.boundary());
  const Quad_surface surface = Quad_surface::from_soup(soup);
  const Chords chords(surface);
  const Window_orders window(surface, chords, default_window_quad(chords));

  // The surface chord of each sheet's boundary, read off one boundary dart
  // on an edge of the sheet (the chord crosses the sheet's edges).
  std::vector<std::size_t> chord_of_sheet(sa.sheets.size(), none);
  for (Dart d : mesh.map().darts()) {
    if (!mesh.map().is_free(d, 3)) continue;
    const std::size_t s = sa.sheet_of_dart[d];
    if (chord_of_sheet[s] != none) continue;
    const Quad_index q = boundary_quad[Hex_mesh::face_use(Hex_mesh::hex_of(d), Hex_mesh::face_of(d))];
    const int side = (Hex_mesh::local_dart(d) % 8) / 2;
    chord_of_sheet[s] = chords.chord_of(Quad_surface::dart(q, 2 * side));
  }

  Sheet_claim_report report;
  report.sheets = sa.sheets.size();
  for (std::size_t s = 0; s < sa.sheets.size(); ++s) {
    const Sheet& sheet = sa.sheets[s];
    if (sheet.boundary_chords.size() != 1 || chord_of_sheet[s] == none) continue;
    const auto points = self_intersection_points(chords, window, chord_of_sheet[s]);
    if (points.size() >= 4 && points.size() % 2 == 0 && sheet.self_intersection_chords.size() == points.size() / 2) {
      // Every point the end of exactly one open column, pairing them all.
      Quad_map<std::size_t> point_at(chords.quad_count(), none);
      for (std::size_t i = 0; i < points.size(); ++i) point_at[points[i].quad] = i;
      std::vector<int> used(points.size(), 0);
      Sheet_pairs_case pc{s, 0, 0, sheet.orientable};
      for (std::size_t col : sheet.self_intersection_chords) {
        const Hex_chord& column = columns.chords[col];
        if (column.closed || column.ends.size() != 2) break;
        std::array<std::size_t, 2> at{};
        for (std::size_t k = 0; k < 2; ++k)
          at[k] = point_at[boundary_quad[Hex_mesh::face_use(column.ends[k].first, column.ends[k].second)]];
        if (at[0] == none || at[1] == none || at[0] == at[1]) break;
        ++used[at[0]];
        ++used[at[1]];
        ++pc.pairs;
        if (point_type(points[at[0]], points[at[1]]) == Point_type::identical) ++pc.identical_pairs;
      }
      if (pc.pairs == points.size() / 2 && std::all_of(used.begin(), used.end(), [](int u) { return u == 1; }))
        report.paired.push_back(pc);
    }
    if (points.size() != 2) continue;
    ++report.one_chord_two_points;
    if (sheet.self_intersection_chords.size() != 1) continue;
    const Hex_chord& column = columns.chords[sheet.self_intersection_chords.front()];
    if (column.closed || column.ends.size() != 2) continue;
    std::array<Quad_index, 2> ends{};
    for (std::size_t k = 0; k < 2; ++k)
      ends[k] = boundary_quad[Hex_mesh::face_use(column.ends[k].first, column.ends[k].second)];
    std::sort(ends.begin(), ends.end());
    std::array<Quad_index, 2> at{points[0].quad, points[1].quad};
    std::sort(at.begin(), at.end());
    if (ends != at) continue;  // the column does not join the two points
    Sheet_claim_case c;
    c.sheet = s;
    c.boundary_quads[0] = at[0];
    c.boundary_quads[1] = at[1];
    c.type = point_type(points[0], points[1]);
    c.orientable = sheet.orientable;
    c.euler_characteristic = sheet.euler_characteristic;
    // Crossings with multiplicity minus hexes counts a hex crossed twice
    // once and one crossed three times twice.
    c.triple_points = sheet.quads - sheet.hexes.size() - sheet.self_intersection_hexes.size();
    report.cases.push_back(c);
  }
  return report;
}

}  // namespace hexcomb
