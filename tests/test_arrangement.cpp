// The arrangement strategy: disks of simple chords inserted one after another,
// then cylinders (pillows) where convexity is lost; and the paper's claim on
// the sheets of hex meshes.
#include <doctest/doctest.h>

#include "arrangement_submeshes.hpp"
#include "corpus_path.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/repair/repair.hpp"
#include "hexcomb/strategy/arrangement.hpp"
#include "hexcomb/strategy/arrangement_claim.hpp"
#include "hexcomb/strategy/surface_insertion.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/volume/boundary_first.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"
#include "hexcomb/volume/sheets.hpp"
#include "strategy/arrangement_complex.hpp"

using namespace hexcomb;

namespace {

Quad_surface named(const std::string& name) {
  return Quad_surface::from_soup(io::read_surface(test::corpus("named/" + name + ".txt")));
}

bool certified_on(const Quad_surface& s, const Arrangement_result& r) {
  Quad_soup b;
  b.vertex_count = r.vertex_count;
  b.quads = s.quads();
  return certify(Hex_mesh::from_hexes(r.hexes, r.vertex_count), &b).valid();
}

}  // namespace

TEST_CASE("the cube is the arrangement of three disks with one triple point: one hex") {
  const Quad_surface cube = named("cube");
  const Arrangement_result r = arrange_surfaces(cube);
  REQUIRE(r.ok());
  CHECK(r.hexes.size() == 1);
  CHECK(r.insertions.empty());
  CHECK(certified_on(cube, r));
}

TEST_CASE("the 2x2x2 cube surface: its 6 simple chords bound disks; inserting 3 of them gives the 8-cube grid") {
  const Quad_surface s = named("cube_2x2x2");
  const Chords chords(s);
  CHECK(chords.size() == 6);
  for (std::size_t c = 0; c < chords.size(); ++c) CHECK(chords.self_intersections(c).empty());
  const Arrangement_result r = arrange_surfaces(s);
  REQUIRE(r.ok());
  CHECK(certified_on(s, r));
  CHECK(r.insertions.size() == 3);
  CHECK(r.hexes.size() == 8);
  for (const Surface_insertion& i : r.insertions) CHECK(i.recovery_pillows == 0);
}

TEST_CASE("Schneiders' pyramid: no order of surface insertions reaches it from the cube; composition does") {
  const Quad_surface s = named("schneiders_pyramid");
  const Chords chords(s);
  REQUIRE(chords.size() == 2);
  std::vector<std::size_t> lengths{chords.length(0), chords.length(1)};
  std::sort(lengths.begin(), lengths.end());
  CHECK(lengths == std::vector<std::size_t>{8, 24});
  Arrangement_options collapses_only;
  collapses_only.compose = false;
  const Arrangement_result r = arrange_surfaces(s, collapses_only);
  CHECK(r.status == Arrangement_result::Status::not_handled);
  CHECK(r.hexes.empty());
  // Collapsing the 24-chord leaves no quad.  Collapsing the 8-chord leaves
  // 8 quads crossed twice each by one 16-chord, whose collapse leaves none.
  CHECK(r.reason == "no chord of a 8-quad surface collapses to a smaller closed surface (1 chords, 1 of them self-intersecting)");
  // The fallback: a column between base points of the 24-chord.
  const Arrangement_result c = arrange_surfaces(s);
  REQUIRE(c.ok());
  REQUIRE(c.insertions.size() == 1);
  CHECK(c.insertions[0].kind == Surface_insertion::Kind::column);
  CHECK(c.insertions[0].chord_length == 24);
  CHECK(c.insertions[0].orientable);
}

TEST_CASE("mesh_surface with the arrangement strategy returns only certified meshes") {
  Mesh_options o;
  o.strategy = Strategy::arrangement;
  o.place_vertices = false;
  const Mesh_result m = mesh_surface(named("cube_3x3x3"), o);
  CHECK(m.certificate.valid());
  CHECK(m.strategy == "arrangement");
  CHECK(m.mesh.hex_count() == 27);
  const Mesh_result pyramid = mesh_surface(named("schneiders_pyramid"), o);
  CHECK(pyramid.certificate.valid());
  o.arrangement.compose = false;
  CHECK_THROWS_AS(mesh_surface(named("schneiders_pyramid"), o), Mesh_failure);
}

TEST_CASE("the paper's claim on the sheets of the repaired Table 1 mesh and of grids") {
  // Every sheet of a grid is a disk bounded by a simple chord: outside the
  // claim's scope, which needs exactly two self-intersecting points.
  const io::Hex_mesh_file table1 = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Repair_result r = repair(table1.mesh);
  REQUIRE(r.ok());
  const Sheet_claim_report report = check_sheet_claim(*r.mesh);
  CHECK(report.sheets == sheets(*r.mesh).sheets.size());
  CHECK(report.counterexamples() == 0);
  // The pillows leave the 24-chord's surface and its 4 columns as they were.
  REQUIRE(report.paired.size() == 1);
  CHECK(report.paired.front().identical_pairs == 4);
  CHECK(report.paired.front().orientable);
  MESSAGE("repaired Table 1: " << report.sheets << " sheets, " << report.one_chord_two_points
                               << " bounded by one chord with two self-intersecting points, " << report.cases.size()
                               << " in the claim's scope");
}

TEST_CASE("the arrangement complex of the paper's Table 1 mesh: 20 triple points, 33 chambers; dualizing back gives the mesh") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Arrangement_complex a = Arrangement_complex::from_hex_mesh(file.mesh);
  CHECK(a.map().is_valid());
  CHECK(a.triple_points() == 20);     // hexes
  CHECK(a.chambers() == 33);          // vertices
  CHECK(a.patches() == 80);           // edges
  CHECK(a.curve_segments() == 68);    // faces: 52 interior, 16 on the boundary
  CHECK(a.boundary_crossings() == 16);
  const Hex_mesh back = a.to_hex_mesh();
  CHECK(back.hexes() == file.mesh.hexes());
  CHECK(back.vertex_count() == file.mesh.vertex_count());
}

TEST_CASE("arrangement complex round trip on a certified mesh: the 8-cube grid") {
  const Arrangement_result r = arrange_surfaces(named("cube_2x2x2"));
  REQUIRE(r.ok());
  const Hex_mesh m = Hex_mesh::from_hexes(r.hexes, r.vertex_count);
  const Arrangement_complex a = Arrangement_complex::from_hex_mesh(m);
  CHECK(a.triple_points() == 8);
  CHECK(a.chambers() == 27);
  CHECK(a.patches() == 54);
  CHECK(a.curve_segments() == 36);
  CHECK(a.boundary_crossings() == 24);
  const Hex_mesh back = a.to_hex_mesh();
  CHECK(back.hexes() == m.hexes());
  // The complex of the dual is the complex again, dart for dart.
  const Arrangement_complex again = Arrangement_complex::from_hex_mesh(back);
  for (Dart d : a.map().darts())
    for (int i = 0; i <= 3; ++i) CHECK(again.map().alpha(d, i) == a.map().alpha(d, i));
}

TEST_CASE("the paper's Table 1 arrangement: the 24-chord's orientable surface, the 8-chord's disk and one closed cylinder") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Sheet_analysis sa = sheets(file.mesh);
  REQUIRE(sa.sheets.size() == 3);
  CHECK(sa.boundary_chord_count == 2);
  std::size_t open_self_intersecting = 0, disks = 0, closed = 0;
  for (const Sheet& s : sa.sheets) {
    CHECK(s.orientable);
    if (s.closed) {
      ++closed;
      CHECK(s.euler_characteristic == 2);
      CHECK_FALSE(s.self_intersecting());
    } else if (s.self_intersecting()) {
      ++open_self_intersecting;
      CHECK(s.self_intersection_chords.size() == 4);  // one column per pair of the 24-chord's 8 points
    } else {
      ++disks;
      CHECK(s.is_disk());
    }
  }
  CHECK(open_self_intersecting == 1);
  CHECK(disks == 1);
  CHECK(closed == 1);
  // Its 4 columns join the 24-chord's 8 self-intersecting points in pairs of identical type.
  const Sheet_claim_report report = check_sheet_claim(file.mesh);
  REQUIRE(report.paired.size() == 1);
  CHECK(report.paired.front().pairs == 4);
  CHECK(report.paired.front().identical_pairs == 4);
  CHECK(report.paired.front().orientable);
}

TEST_CASE("the paper's claim on valid sub-meshes of the repaired Table 1 mesh: orientable iff identical type") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Repair_result r = repair(file.mesh);
  REQUIRE(r.ok());
  std::size_t meshes = 0, sheets_checked = 0, in_scope = 0, identical = 0;
  test::for_each_valid_submesh(*r.mesh, 12, [&](const Hex_mesh& m) {
    ++meshes;
    const Sheet_claim_report report = check_sheet_claim(m);
    sheets_checked += report.sheets;
    in_scope += report.cases.size();
    for (const Sheet_claim_case& c : report.cases) {
      CHECK(c.agrees());
      if (c.type == Point_type::identical) ++identical;
    }
  });
  MESSAGE(meshes << " valid sub-meshes, " << sheets_checked << " sheets, " << in_scope << " in the claim's scope ("
                 << identical << " of identical type)");
  CHECK(in_scope > 0);
}

TEST_CASE("convexity on the dual graphs: Table 1 has 8 double dual edges (doublets) and 12 quad pairs sharing two edges; the repaired mesh none") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Convexity_report c = convexity(Arrangement_complex::from_hex_mesh(file.mesh));
  // By element id (hex index + 17), as the corpus README lists them.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> doublets{{23, 25}, {24, 26}, {25, 26}, {27, 28},
                                                                        {29, 30}, {31, 32}, {31, 35}, {32, 36}};
  REQUIRE(c.double_edges.size() == doublets.size());
  for (std::size_t k = 0; k < doublets.size(); ++k) {
    CHECK(c.double_edges[k].first + 17 == doublets[k].first);
    CHECK(c.double_edges[k].second + 17 == doublets[k].second);
  }
  CHECK(c.segments_sharing_patches.size() == 12);
  CHECK_FALSE(c.convex());
  const Repair_result r = repair(file.mesh);
  REQUIRE(r.ok());
  CHECK(convexity(Arrangement_complex::from_hex_mesh(*r.mesh)).convex());
  CHECK(convexity(Arrangement_complex::from_hex_mesh(Hex_mesh::from_hexes(arrange_surfaces(named("cube_3x3x3")).hexes, 64))).convex());
}

namespace {

// A cut of a grid (sides as a string of 0/1, hexes in hex_grid order) and
// the mesh it inflates to.
struct Grid_cut {
  Hex_mesh grid;
  std::vector<std::int8_t> side;
  Inflated_sheet inflated;
  Hex_mesh mesh() const { return Hex_mesh::from_hexes(inflated.hexes, inflated.vertex_count); }
};

Grid_cut inflated_grid_cut(std::size_t nx, std::size_t ny, std::size_t nz, const std::string& sides) {
  Hex_mesh grid = hex_grid(nx, ny, nz);
  REQUIRE(sides.size() == grid.hex_count());
  std::vector<std::int8_t> side;
  for (char c : sides) side.push_back(static_cast<std::int8_t>(c - '0'));
  const Sheet_inflation r = inflate_sheet(Sheet_cut(grid), side);
  REQUIRE(r.sheet);
  return {std::move(grid), std::move(side), *r.sheet};
}

// Builds a target surface by inflating a cut of a grid (a side per hex, as
// a string of 0/1), then puts the cut's surface back by insert_surface into
// the grid and checks it against the chord analysis of the target: the
// paper's surface class of the self-intersecting chord and the
// orientability of the sheet built for it.
void check_insertion(std::size_t nx, std::size_t ny, std::size_t nz, const std::string& sides, Surface_class expected) {
  const Grid_cut gc = inflated_grid_cut(nx, ny, nz, sides);
  const Hex_mesh& grid = gc.grid;
  const std::vector<std::int8_t>& side = gc.side;
  const Quad_surface s = Quad_surface::from_soup(boundary_first(gc.mesh()).boundary);
  REQUIRE(hexability_problems(s).empty());

  // One chord of the target self-intersects, in two points.
  const Chord_analysis analysis = analyze_chords(s);
  std::size_t self_intersecting = 0;
  for (const Chord_report& r : analysis.reports)
    if (!r.points.empty()) {
      ++self_intersecting;
      CHECK(r.points.size() == 2);
      CHECK(r.surface_class == expected);
    }
  CHECK(self_intersecting == 1);

  // Inserting that chord's surface into the grid: the search finds a cut on
  // the grid's boundary two-coloured as the collapse leaves it.
  const Boundary_first inner = boundary_first(grid);
  const Quad_surface inner_boundary = Quad_surface::from_soup(inner.boundary);
  std::vector<std::int8_t> quad_side;
  for (Quad_index q : inner_boundary.quad_indices()) {
    Quad k = inner_boundary.quads()[q];
    std::sort(k.begin(), k.end());
    for (Hex_index h : inner.mesh.hex_indices())
      for (int f = 0; f < 6; ++f) {
        Quad g = inner.mesh.face(h, f);
        std::sort(g.begin(), g.end());
        if (g == k && inner.mesh.map().is_free(Hex_mesh::dart(h, 8 * f), 3))
          quad_side.push_back(Sheet_cut::side_of(side, h));
      }
  }
  REQUIRE(quad_side.size() == inner_boundary.quad_count());
  // Bounded by its node and candidate budgets, not by the clock: the same
  // search must succeed in a sanitizer build, which runs it 20 times slower.
  Surface_insertion_options options;
  options.time_limit_seconds = 600;
  const std::optional<Inserted_surface> ins = insert_surface(inner.mesh, inner_boundary, quad_side, s, options);
  REQUIRE(ins);
  CHECK(ins->certified);
  CHECK(ins->column_hexes >= 1);
  CHECK(ins->hexes.size() <= gc.inflated.hexes.size());
  // The paper's claim on what was built: orientable iff identical type.
  const Hex_mesh built = Hex_mesh::from_hexes(ins->hexes, ins->vertex_count);
  const Sheet_analysis a = sheets(built);
  std::size_t bordered_self_intersecting = 0;
  for (const Sheet& sh : a.sheets)
    if (!sh.closed && sh.self_intersecting()) {
      ++bordered_self_intersecting;
      CHECK(sh.orientable == (expected == Surface_class::orientable_sweep));
      CHECK(sh.boundary_chords.size() == 1);
    }
  CHECK(bordered_self_intersecting == 1);
  const Sheet_claim_report claim = check_sheet_claim(built);
  CHECK(claim.counterexamples() == 0);
  MESSAGE(std::string(to_string(expected)) << " insertion into the " << nx << "x" << ny << "x" << nz << " grid: " << ins->hexes.size()
                              << " hexes (" << ins->sheet_hexes << " along the surface, " << ins->column_hexes
                              << " in its columns, " << ins->triple_hexes << " triple points), claim cases "
                              << claim.cases.size());
}

}  // namespace

// The cuts below were found by enumerating or sampling the cuts of small
// grids that pass the local rules and reading their sheets.
TEST_CASE("case (b): a sweep, self-intersecting and orientable, inserted for a chord of identical type") {
  check_insertion(3, 3, 2, "011101111110000000", Surface_class::orientable_sweep);
}

TEST_CASE("case (c): a Möbius band (Euler characteristic 0, one column) inserted for a chord of distinct type") {
  check_insertion(4, 4, 3, "001110100100110111000100010011110100001101010001", Surface_class::non_orientable);
}

TEST_CASE("a counterexample to orientable iff identical: a non-orientable sheet (Klein bottle less a disk) of identical type") {
  // Found by sampling cuts of the 4x4x3 grid that pass the local rules:
  // inflated, the cut is a certified mesh whose new sheet is bounded by one
  // chord with two self-intersecting points of identical type, joined by one
  // column, yet is non-orientable with Euler characteristic -1.  The paper's
  // claim holds for the surfaces it builds (a disk with one curve, a Möbius
  // band); what the type decides in general is the parity of the Euler
  // characteristic plus the triple points.
  const Hex_mesh m = inflated_grid_cut(4, 4, 3, "101100010010100010111000001110001110111001101110").mesh();
  CHECK(m.hex_count() == 93);
  CHECK(certify(m).valid());
  const Sheet_claim_report report = check_sheet_claim(m);
  REQUIRE(report.cases.size() == 1);
  const Sheet_claim_case& c = report.cases.front();
  CHECK(c.type == Point_type::identical);
  CHECK_FALSE(c.orientable);
  CHECK(c.euler_characteristic == -1);
  CHECK(c.triple_points == 0);
  CHECK_FALSE(c.agrees());
  CHECK(c.parity_agrees());
  CHECK(report.counterexamples() == 1);
}

TEST_CASE("the arrangement strategy inserts a self-intersecting chord's surface as a cut (a sweep)") {
  // The 36-hex target of case (b): after 3 disks (layers) the strategy
  // collapses the self-intersecting 24-chord, meshes what is left, and puts
  // its surface back as a cut with a self-intersection column.
  const Quad_surface s = Quad_surface::from_soup(boundary_first(inflated_grid_cut(3, 3, 2, "011101111110000000").mesh()).boundary);
  const Arrangement_result r = arrange_surfaces(s);
  REQUIRE(r.ok());
  CHECK(certified_on(s, r));
  CHECK(r.hexes.size() == 36);
  std::size_t swept = 0;
  for (const Surface_insertion& i : r.insertions) {
    if (i.chord_self_intersections == 0) continue;
    ++swept;
    CHECK(i.kind == Surface_insertion::Kind::cut);
    CHECK(i.chord_self_intersections == 2);
    CHECK(i.column_hexes >= 1);
    CHECK(i.orientable);
    CHECK(i.self_intersection_columns == 1);
  }
  CHECK(swept == 1);
  // Grids stay exact: each slice is peeled as the layer under the thin side of its chord.
  const Arrangement_result g = arrange_surfaces(named("cube_3x3x3"));
  REQUIRE(g.ok());
  CHECK(g.hexes.size() == 27);
  for (const Surface_insertion& i : g.insertions) CHECK(i.kind == Surface_insertion::Kind::peel);
}
