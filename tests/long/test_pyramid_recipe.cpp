// Schneiders' pyramid by the paper's recipe, surface by surface, on hex
// complexes (convexity may be lost on the way):
//  1. the 24-chord's surface alone: every surface spanning the 24-chord
//     (the pyramid with its 8-chord collapsed) with 2 triple points and one
//     self-intersection curve without triple point, enumerated with a
//     collar -- exactly one is orientable, the paper's sweep, and its bare
//     curve joins two self-intersecting points of identical type;
//  2. the cylinder: the smallest pillows around faces of that complex that
//     cross the bare curve and leave no face glued to its own hex -- one,
//     which gives the paper's Table 1 without the 8-chord's disk;
//  3. the 8-chord's disk: Table 1's disk folds (crosses curve segments
//     twice), so the disks that go in crossing each face once are others:
//     25, none of 20 hexes;
//  4. recovery of those complexes by cylinders (repair_complex) into
//     certified meshes bounded by the pyramid;
//  3b/4b. disks that may cross a face twice (insert_folded): Table 1 is
//     among them exactly once, and the best of them recovers to 38 hexes.
#include <doctest/doctest.h>

#include "../pyramid_stages.hpp"

#include "hexcomb/repair/complex_repair.hpp"
#include "hexcomb/strategy/spanning_surfaces.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/complex_sheets.hpp"
#include "hexcomb/volume/face_surfaces.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <map>

using namespace hexcomb;

TEST_CASE("Schneiders' pyramid by the paper's recipe: sweep, cylinder, disk") {
  const Hex_complex t1 = test::table1();
  const Sheet_analysis sa1 = sheets(t1.map());
  const auto t1_without_disk = collapse_sheet(t1, sa1, test::sheet_with_quads(sa1, 12));
  REQUIRE(t1_without_disk);
  const test::Without_8_chord w = test::pyramid_without_8_chord();

  // 1. The sweep.
  const auto spanning = spanning_surfaces(w.surface, {2, 1});
  REQUIRE(spanning);
  fmt::print("stage 1: {} gluings of 2 triple points tried, {} complexes, {} up to isomorphism\n",
             spanning->gluings_tried, spanning->complexes_found, spanning->surfaces.size());
  CHECK(spanning->surfaces.size() == 13);
  const auto orientable = std::count_if(spanning->surfaces.begin(), spanning->surfaces.end(),
                                        [](const Spanning_surface& s) { return s.orientable; });
  CHECK(orientable == 1);
  const Spanning_surface& sweep = spanning->surfaces.front();  // orientable first
  REQUIRE(sweep.orientable);
  CHECK(sweep.euler_characteristic == 1);
  CHECK(sweep.complex.hex_count() == 8 + 2);
  for (const Spanning_surface& s : spanning->surfaces)
    if (!s.orientable) CHECK(s.euler_characteristic < 0);
  // Its bare curve joins two of the 24-chord's self-intersecting points of
  // identical type (window minimum orders), as the paper chooses P and Q.
  REQUIRE(sweep.bare_curves.size() == 1);
  const Quad_surface pyr = test::pyramid();
  const Chord_analysis ca = analyze_chords(pyr);
  const std::size_t c24 = ca.chords.length(0) == 24 ? 0 : 1;
  auto minimum_order = [&](Quad_index quad) {
    for (const Self_intersection_point& p : ca.reports[c24].points)
      if (p.quad == quad) return p.minimum_order;
    FAIL("quad ", quad, " is no self-intersecting point of the 24-chord");
    return 0;
  };
  const Quad_index p = w.pyramid_quad[sweep.bare_curves[0][0]], q = w.pyramid_quad[sweep.bare_curves[0][1]];
  CHECK(point_type(minimum_order(p), minimum_order(q)) == Point_type::identical);

  // 2. The cylinder.
  Face_surface_rules pillow_rules;
  pillow_rules.folds = true;
  pillow_rules.max_faces = 4;
  const Hex_complex::Cells faces = sweep.complex.faces();
  constexpr int vertical = reference_hex::first_dart_in_direction[2];  // across a new layer
  std::size_t tried = 0;
  std::vector<Hex_complex> cylinders;
  for_each_face_surface(sweep.complex, pillow_rules, [&](std::span<const std::uint32_t> fs) {
    ++tried;
    std::vector<Dart> darts;
    for (std::uint32_t f : fs) darts.push_back(faces.dart[f]);
    const Layer_insertion r = insert_layer(sweep.complex, darts, Layer::pillow);
    if (!r.complex) return true;
    const Sheet_analysis sa = sheets(r.complex->map());
    const Sheet& pillow = sa.sheets[sa.sheet_of_dart[Hex_complex::dart(r.new_hexes[0], vertical)]];
    if (!pillow.closed || pillow.euler_characteristic != 2) return true;
    const auto k = remove_collar(*r.complex, 8);
    if (!k || k->manifold_problem() || !test::boundary_is(*k, w.surface)) return true;
    if (k->face_glued_to_own_hex()) return true;
    cylinders.push_back(*k);
    return true;
  });
  fmt::print("stage 2: {} pillows of at most 4 faces, {} leave a complex bounded by the 24-chord without self-loops\n",
             tried, cylinders.size());
  REQUIRE(cylinders.size() == 1);
  CHECK(cylinders[0].hex_count() == 2 + 6);
  CHECK(isomorphic(cylinders[0], *t1_without_disk));

  // 3. The disk: the surfaces of faces bounded by the 8-chord's loop.
  const Face_surface_rules disk_rules = test::eight_chord_disk_rules(cylinders[0], w);
  const Hex_complex::Cells stage_faces = cylinders[0].faces();
  std::map<std::size_t, int> by_hexes;
  std::size_t recovered = 0, fewest = 0;
  std::size_t disks = for_each_face_surface(cylinders[0], disk_rules, [&](std::span<const std::uint32_t> fs) {
    std::vector<Dart> darts;
    for (std::uint32_t f : fs) darts.push_back(stage_faces.dart[f]);
    const Layer_insertion r = insert_layer(cylinders[0], darts);
    REQUIRE(r.complex);
    CHECK(test::boundary_is(*r.complex, pyr));
    CHECK_FALSE(isomorphic(*r.complex, t1));
    ++by_hexes[r.complex->hex_count()];
    // 4. Recovery: cylinders (pillows) until a certified mesh.
    const Complex_repair_result rec = repair_complex(*r.complex);
    if (rec.ok()) {
      const Hex_mesh& m = *rec.repair.mesh;
      CHECK(certify(m).valid());
      CHECK(test::boundary_is(Hex_complex(m), pyr));
      ++recovered;
      if (fewest == 0 || m.hex_count() < fewest) fewest = m.hex_count();
    }
    return true;
  });
  fmt::print("stage 3: {} disks for the 8-chord without folds:", disks);
  for (const auto& [h, n] : by_hexes) fmt::print(" {} of {} hexes", n, h);
  fmt::print("\n");
  CHECK(disks == 25);
  CHECK(by_hexes.count(20) == 0);
  fmt::print("stage 4: {} of the {} recovered to certified meshes bounded by the pyramid, the smallest {} hexes\n",
             recovered, disks, fewest);
  CHECK(recovered >= 4);
  // 3b. Disks that may cross a face twice (folds, insert_folded), up to 12
  // copies: the paper's disk is one of them, found once.
  Face_surface_rules folded_rules = disk_rules;
  folded_rules.max_copies = 2;
  folded_rules.max_faces = 12;
  std::size_t folded = 0, twenty = 0, table1_found = 0, tried_recovery = 0, certified_recovery = 0, best = 0;
  for_each_face_surface(cylinders[0], folded_rules, [&](std::span<const std::uint32_t> fs, std::span<const std::uint8_t> cp) {
    ++folded;
    Folded_layer layer;
    for (std::size_t i = 0; i < fs.size(); ++i) {
      layer.faces.push_back(stage_faces.dart[fs[i]]);
      layer.copies.push_back(cp[i]);
    }
    const Layer_insertion r = insert_folded(cylinders[0], layer);
    if (!r.complex || r.complex->manifold_problem() || !test::boundary_is(*r.complex, pyr)) return true;
    const Sheet_analysis sa = sheets(r.complex->map());
    if (sa.sheets.size() != 3 || !sa.sheets[sa.sheet_of_dart[Hex_complex::dart(r.new_hexes.back(), vertical)]].is_disk())
      return true;
    if (r.complex->hex_count() == 20) {
      ++twenty;
      if (isomorphic(*r.complex, t1)) ++table1_found;
    }
    // 4b. Recovery where the complex is a mesh already.
    if (r.complex->to_hex_mesh()) {
      Repair_options options;
      options.max_pillows = 8;
      options.time_limit_seconds = 60;  // never reached here: the figures do not depend on the machine
      const Complex_repair_result rec = repair_complex(*r.complex, options);
      ++tried_recovery;
      if (rec.ok()) {
        ++certified_recovery;
        CHECK(certify(*rec.repair.mesh).valid());
        CHECK(test::boundary_is(Hex_complex(*rec.repair.mesh), pyr));
        if (best == 0 || rec.repair.mesh->hex_count() < best) best = rec.repair.mesh->hex_count();
      }
    }
    return true;
  });
  fmt::print("stage 3b: {} disks with folds (at most 12 copies), {} of 20 hexes, Table 1 among them {} time(s)\n",
             folded, twenty, table1_found);
  fmt::print("stage 4b: {} of them are meshes, {} recovered to certified meshes, the smallest {} hexes\n",
             tried_recovery, certified_recovery, best);
  CHECK(table1_found == 1);
  CHECK(best == 38);

  // Table 1 itself, recovered the same way: 74 hexes (the paper: 146).
  const Complex_repair_result t1_rec = repair_complex(t1);
  REQUIRE(t1_rec.ok());
  CHECK(t1_rec.repair.mesh->hex_count() == 74);
}
