// Sheet inflation: a two-sided cut of the hexes inflated into a new sheet,
// with its self-intersection columns and triple points.  Grids give exact
// answers: inflating the planes x = 1, y = 1, z = 1 of a grid adds a layer of
// hexes in each, so the 2x2x2 grid cut by its three mid-planes (the parity of
// the three coordinates, a surface with one triple point) becomes the 3x3x3
// grid.
#include <doctest/doctest.h>

#include "hexcomb/strategy/cavity_canonical.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <algorithm>
#include <functional>

using namespace hexcomb;

namespace {

// The side of each hex of an n x n x n grid as a function of its cell (i, j, k);
// hex_grid numbers cells with i fastest.
std::vector<std::int8_t> sides(std::size_t n, const std::function<int(std::size_t, std::size_t, std::size_t)>& f) {
  std::vector<std::int8_t> s;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<std::int8_t>(f(i, j, k)));
  return s;
}

bool same_boundary(const Hex_mesh& a, const Hex_mesh& b) {
  return canonical_form(a.boundary().quads, false).code == canonical_form(b.boundary().quads, false).code;
}

// The 2x2x2 grid inflated along the cut f: the hexes added along the
// surface, in its columns and at its triple points, and a valid result
// bounded like the grid `like`.
Inflated_sheet grid_inflation(const std::function<int(std::size_t, std::size_t, std::size_t)>& f, std::size_t sheet,
                              std::size_t column, std::size_t triple, const Hex_mesh& like) {
  const Sheet_inflation r = inflate_sheet(Sheet_cut(hex_grid(2, 2, 2)), sides(2, f));
  REQUIRE(r.sheet);
  CHECK(r.sheet->sheet_hexes == sheet);
  CHECK(r.sheet->column_hexes == column);
  CHECK(r.sheet->triple_hexes == triple);
  CHECK(r.sheet->hexes.size() == 8 + sheet + column + triple);
  const Hex_mesh m = Hex_mesh::from_hexes(r.sheet->hexes, r.sheet->vertex_count);
  CHECK(certify(m).valid());
  CHECK(same_boundary(m, like));
  return *r.sheet;
}

}  // namespace

TEST_CASE("one mid-plane of the 2x2x2 grid inflates to the 2x2x3 grid: one sheet hex per quad of the plane") {
  const Inflated_sheet r = grid_inflation([](auto i, auto, auto) { return int(i); }, 4, 0, 0, hex_grid(3, 2, 2));
  CHECK(r.hexes.size() == 12);
  // The old hexes come first, on copies of their vertices.
  const Hex_mesh g = hex_grid(2, 2, 2);
  for (Hex_index h : g.hex_indices())
    for (std::size_t k = 0; k < 8; ++k) CHECK(r.original[r.hexes[h.index()][k]] == g.hexes()[h][k]);
}

TEST_CASE("two crossing mid-planes: the surface crosses itself along a column of two hexes, giving the 3x3x2 grid") {
  // The column is the two edges of the vertical line through the centre.
  const Inflated_sheet r = grid_inflation([](auto i, auto j, auto) { return int(i ^ j); }, 8, 2, 0, hex_grid(3, 3, 2));
  // Read back as sheets, the cut's surface is two disks (the middle layers
  // in x and in y of the 3x3x2 grid) crossing along the column: a cut says where
  // the surface runs, sheets() says how it splits into sheets.
  const Sheet_analysis a = sheets(Hex_mesh::from_hexes(r.hexes, r.vertex_count));
  CHECK(a.sheets.size() == 8);  // 3 + 3 + 2 layers of the 3x3x2 grid
  for (const Sheet& s : a.sheets) {
    CHECK(s.is_disk());
    CHECK_FALSE(s.self_intersecting());
  }
}

TEST_CASE("the three mid-planes of the 2x2x2 grid: 12 sheet hexes, 6 column hexes, 1 triple point, the 3x3x3 grid") {
  const Inflated_sheet r =
      grid_inflation([](auto i, auto j, auto k) { return int(i ^ j ^ k); }, 12, 6, 1, hex_grid(3, 3, 3));
  CHECK(r.hexes.size() == 27);
  // The centre vertex of the 2x2x2 grid is split into the 8 corners of the triple-point hex.
  std::size_t centre_copies = 0;
  for (Vertex_id v : r.original) centre_copies += v == Vertex_id{13};  // (1,1,1) in a 3x3x3 vertex lattice
  CHECK(centre_copies == 8);
}

TEST_CASE("a self-intersection that ends inside the ball breaks the local rules and does not inflate") {
  // The two mid-planes only in the bottom layer: the crossing line stops at
  // the centre vertex, where one crossing edge arrives.
  const Hex_mesh g = hex_grid(2, 2, 2);
  const Sheet_cut cut(g);
  const auto s = sides(2, [](auto i, auto j, auto k) { return k == 0 ? int(i ^ j) : 0; });
  const Sheet_inflation r = inflate_sheet(cut, s);
  CHECK_FALSE(r.sheet);
  CHECK(r.reason.find("not an immersion at vertex 13") != std::string::npos);
  CHECK(cut.vertex_problem(Vertex_id{13}, s));
  // Sides that do not fit the mesh are refused, not read past.
  CHECK(inflate_sheet(cut, std::vector<std::int8_t>(5, 0)).reason == "5 sides for 8 hexes and 24 boundary quads");
  CHECK(inflate_sheet(cut, std::vector<std::int8_t>(8, 2)).reason == "a side is 2, not 0 or 1");
  // All hexes on one side: no surface, nothing added.
  const Sheet_inflation none = inflate_sheet(cut, std::vector<std::int8_t>(8, 1));
  REQUIRE(none.sheet);
  CHECK(none.sheet->hexes.size() == 8);
  CHECK(none.sheet->vertex_count == g.vertex_count());
}

TEST_CASE("rings around edges: cyclic inside, from boundary quad to boundary quad on the boundary") {
  const Hex_mesh g = hex_grid(2, 2, 2);
  const Sheet_cut cut(g);
  std::size_t interior = 0, boundary = 0;
  for (std::size_t e = 0; e < cut.edge_count(); ++e) {
    if (cut.is_boundary_edge(e)) {
      ++boundary;
      CHECK(cut.ring(e).size() <= 2);
    } else {
      ++interior;
      CHECK(cut.ring(e).size() == 4);
    }
  }
  CHECK(interior == 6);
  CHECK(boundary == 48);  // the 2x2x2 surface: 24 quads, 48 edges
}

TEST_CASE("collapsing the inflated sheet gives the mesh back, hex for hex") {
  // Each copy of a vertex is joined back to the smallest id of its class,
  // which is the original vertex: the old hexes come back exactly.
  const Hex_mesh g = hex_grid(2, 2, 2);
  const Sheet_cut cut(g);
  for (const auto& f : std::vector<std::function<int(std::size_t, std::size_t, std::size_t)>>{
           [](auto i, auto, auto) { return int(i); }, [](auto i, auto j, auto) { return int(i ^ j); }}) {
    const Sheet_inflation r = inflate_sheet(cut, sides(2, f));
    REQUIRE(r.sheet);
    const Hex_mesh m = Hex_mesh::from_hexes(r.sheet->hexes, r.sheet->vertex_count);
    // The old hexes stay first through every collapse, so the hexes after
    // them always start with sheet hexes of an added sheet.
    Hex_mesh current = Hex_mesh::from_hexes(r.sheet->hexes, r.sheet->vertex_count);
    std::size_t collapses = 0;
    while (current.hex_count() > g.hex_count()) {
      const std::optional<Collapsed_sheet> c = collapse_sheet(current, inflated_sheets(sheets(current), g.hex_count(), 1).front());
      REQUIRE(c);
      current = Hex_mesh::from_hexes(c->hexes, c->vertex_count);
      ++collapses;
    }
    CHECK(collapses == r.sheet->sheet_hexes / 4);  // one per plane of 4 quads
    CHECK(current.hexes() == g.hexes());
  }
  // A sheet index out of range collapses nothing.
  CHECK_FALSE(collapse_sheet(g, 99));
}
