// Long sweep: the arrangement strategy against the search on every even
// 3-connected quad sphere up to 14 quads (plantri -q), and the paper's claim
// (orientable iff identical point type) on the sheets of every mesh produced.
#include <doctest/doctest.h>

#include "arrangement_submeshes.hpp"
#include "corpus_path.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/repair/repair.hpp"
#include "hexcomb/strategy/arrangement.hpp"
#include "hexcomb/strategy/arrangement_claim.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <fmt/format.h>

using namespace hexcomb;

TEST_CASE("arrangement vs search on the even q3c corpus up to 14 quads, and the sheet claim on every mesh") {
  std::size_t surfaces = 0, by_arrangement = 0, by_search = 0, both = 0;
  std::size_t hexes_arrangement_on_both = 0, hexes_search_on_both = 0;
  std::size_t sheets = 0, in_scope = 0, two_points = 0, paired = 0;
  std::size_t paired_all_identical = 0, paired_orientable = 0, paired_orientable_with_distinct = 0;
  std::size_t identical = 0, distinct = 0;
  std::size_t cuts = 0, layers = 0, columns = 0, self_intersecting_cuts = 0, recovered = 0;
  std::vector<std::string> counterexamples;
  const auto claim = [&](const Hex_mesh& m, const std::string& what) {
    const Sheet_claim_report r = check_sheet_claim(m);
    sheets += r.sheets;
    two_points += r.one_chord_two_points;
    in_scope += r.cases.size();
    paired += r.paired.size();
    for (const Sheet_pairs_case& c : r.paired) {
      if (c.identical_pairs == c.pairs) ++paired_all_identical;
      if (c.orientable) ++paired_orientable;
      if (c.orientable && c.identical_pairs < c.pairs) ++paired_orientable_with_distinct;
    }
    for (const Sheet_claim_case& c : r.cases) {
      (c.type == Point_type::identical ? identical : distinct)++;
      if (!c.agrees())
        counterexamples.push_back(fmt::format("{}: sheet {} {} with {} points at boundary quads {} and {}", what, c.sheet,
                                              c.orientable ? "orientable" : "non-orientable", to_string(c.type),
                                              c.boundary_quads[0], c.boundary_quads[1]));
    }
  };
  for (int f = 4; f <= 14; f += 2) {
    for (const Quad_soup& soup : io::read_surfaces(test::corpus(fmt::format("quadrangulations/q3c_F{:02}.txt", f)))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      if (!hexability_problems(s).empty()) continue;
      ++surfaces;
      Arrangement_options ao;
      ao.time_limit_seconds = 2;
      const Arrangement_result a = arrange_surfaces(s, ao);
      std::optional<Hex_mesh> am;
      if (a.ok()) {
        ++by_arrangement;
        am = Hex_mesh::from_hexes(a.hexes, a.vertex_count);
        Quad_soup b;
        b.vertex_count = a.vertex_count;
        b.quads = s.quads();
        CHECK(certify(*am, &b).valid());
        for (const Surface_insertion& i : a.insertions) {
          switch (i.kind) {
            case Surface_insertion::Kind::cut: ++cuts; break;
            case Surface_insertion::Kind::layer: ++layers; break;
            case Surface_insertion::Kind::column: ++columns; break;
          }
          if (i.kind == Surface_insertion::Kind::cut && i.column_hexes > 0) ++self_intersecting_cuts;
          if (i.recovery_pillows > 0) ++recovered;
        }
        claim(*am, soup.name + " (arrangement)");
      }
      Mesh_options so;
      so.strategy = Strategy::search;
      so.place_vertices = false;
      so.search.time_limit_seconds = 3;
      try {
        const Mesh_result m = mesh_surface(s, so);
        ++by_search;
        claim(m.mesh, soup.name + " (search)");
        if (am) {
          ++both;
          hexes_arrangement_on_both += am->hex_count();
          hexes_search_on_both += m.mesh.hex_count();
        }
      } catch (const Mesh_failure&) {
      }
    }
  }
  // Valid sub-meshes of the repaired Table 1 mesh: their sheets are pieces of
  // the 24-chord's surface with fewer self-intersections.
  const io::Hex_mesh_file table1 = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Repair_result repaired = repair(table1.mesh);
  REQUIRE(repaired.ok());
  std::size_t submeshes = 0;
  test::for_each_valid_submesh(*repaired.mesh, repaired.mesh->hex_count(), [&](const Hex_mesh& m) {
    ++submeshes;
    claim(m, "Table 1 sub-mesh");
  });
  MESSAGE(fmt::format("{} even q3c surfaces up to 14 quads: arrangement meshed {}, search {}; on the {} both meshed: "
                      "{} hexes by arrangement, {} by search",
                      surfaces, by_arrangement, by_search, both, hexes_arrangement_on_both, hexes_search_on_both));
  MESSAGE(fmt::format("surfaces inserted by the arrangement: {} as cuts ({} self-intersecting), {} as layers, {} as "
                      "columns by composition ({} of all followed by recovery pillows)",
                      cuts, self_intersecting_cuts, layers, columns, recovered));
  MESSAGE(fmt::format("sheet claim: {} sheets checked, {} bounded by one chord with two self-intersecting points, {} "
                      "joined by one column (in scope); {} with 4+ points all joined in pairs by columns; {} counterexamples",
                      sheets, two_points, in_scope, paired, counterexamples.size()));
  MESSAGE(fmt::format("meshes: arrangement and search outputs on q3c, and {} valid sub-meshes of the repaired Table 1 "
                      "mesh; in scope: {} identical, {} distinct", submeshes, identical, distinct));
  MESSAGE(fmt::format("4+ points all joined in pairs by columns (not the paper's claim, recorded): {} sheets, {} with "
                      "every pair identical, {} orientable, {} orientable with a distinct pair",
                      paired, paired_all_identical, paired_orientable, paired_orientable_with_distinct));
  for (const std::string& c : counterexamples) MESSAGE(c);
  CHECK(counterexamples.empty());
}
