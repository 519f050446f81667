// Pillowing (Mitchell & Tautges 1995) and repair by cylinder insertion
// (Suzuki, Takahashi & Shepherd 2005, section 6).
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/repair/repair.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <algorithm>
#include <set>

using namespace hexcomb;

namespace {

std::multiset<std::set<Vertex_id>> quad_sets(const Quad_soup& soup) {
  std::multiset<std::set<Vertex_id>> out;
  for (const Quad& q : soup.quads) out.insert(std::set<Vertex_id>(q.begin(), q.end()));
  return out;
}

// A shrink set from hex numbers written in a test.
std::vector<Hex_index> hexes(std::initializer_list<std::uint32_t> ids) {
  std::vector<Hex_index> s;
  for (std::uint32_t h : ids) s.push_back(Hex_index(h));
  return s;
}

}  // namespace

TEST_CASE("pillowing one cube gives the 7-hex pillowed cube, valid, with the same 6 boundary quads") {
  const Hex_mesh cube = hex_grid(1, 1, 1);
  const std::vector<Hex_index> s = hexes({0});
  CHECK(is_pillowable(cube, s));
  CHECK(shrink_boundary(cube, s).size() == 6);
  const Hex_mesh p = pillow(cube, s);
  CHECK(p.hex_count() == 7);
  CHECK(p.vertex_count() == 16);
  const Quad_soup b = cube.boundary();
  const Certificate c = certify(p, &b);
  CHECK(c.valid());
  CHECK(quad_sets(p.boundary()) == quad_sets(b));
  // The shrunk cube uses only the 8 copies; the input vertices stay on the boundary.
  for (Vertex_id v : p.hexes()[Hex_index(0)]) CHECK(v.index() >= 8);
  REQUIRE(p.has_points());
  for (std::uint32_t i = 8; i < 16; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      CHECK((p.points()[Vertex_id(i)][k] == 0.25 || p.points()[Vertex_id(i)][k] == 0.75));
}

TEST_CASE("a pillow adds one hex per quad of the shrink set's boundary and keeps the domain boundary") {
  const Hex_mesh grid = hex_grid(3, 3, 3);
  const Quad_soup b = grid.boundary();
  SUBCASE("the centre hex: 6 interior quads") {
    const std::vector<Hex_index> s = hexes({13});
    CHECK(shrink_boundary(grid, s).size() == 6);
    const Hex_mesh p = pillow(grid, s);
    CHECK(p.hex_count() == 27 + 6);
    CHECK(certify(p, &b).valid());
  }
  SUBCASE("a 1x1x3 column through the grid: 14 quads, 2 of them on the domain boundary") {
    const std::vector<Hex_index> s = hexes({4, 13, 22});
    CHECK(shrink_boundary(grid, s).size() == 14);
    const Hex_mesh p = pillow(grid, s);
    CHECK(p.hex_count() == 27 + 14);
    CHECK(certify(p, &b).valid());
    CHECK(quad_sets(p.boundary()) == quad_sets(b));
  }
  SUBCASE("the whole mesh: a boundary layer of 54 hexes") {
    const Hex_mesh p = pillow(grid, grid.hex_indices().to_vector());
    CHECK(p.hex_count() == 27 + 54);
    CHECK(certify(p, &b).valid());
    CHECK(quad_sets(p.boundary()) == quad_sets(b));
  }
}

TEST_CASE("pillow_problem names shrink sets whose boundary surface is not a 2-manifold") {
  const Hex_mesh grid = hex_grid(2, 2, 2);
  SUBCASE("two hexes meeting in an edge: the edge is in 4 quads of dS") {
    const std::vector<Hex_index> s = hexes({0, 3});
    const auto p = pillow_problem(grid, s);
    REQUIRE(p);
    CHECK(p->find("in 4 of its quads") != std::string::npos);
    CHECK_THROWS_AS(pillow(grid, s), std::invalid_argument);
  }
  SUBCASE("two hexes meeting in a vertex: dS is pinched there") {
    const std::vector<Hex_index> s = hexes({0, 7});
    const auto p = pillow_problem(grid, s);
    REQUIRE(p);
    CHECK(p->find("pinched at vertex 13") != std::string::npos);  // the grid centre (1,1,1)
  }
  SUBCASE("empty, repeated and out-of-range shrink sets") {
    CHECK(pillow_problem(grid, hexes({})));
    CHECK(pillow_problem(grid, hexes({1, 1})));
    CHECK(pillow_problem(grid, hexes({8})));
  }
  SUBCASE("a face-connected L of three hexes is pillowable") { CHECK(is_pillowable(grid, hexes({0, 1, 3}))); }
}

TEST_CASE("a malformed hex cannot be pillowed, and repair says so") {
  // A hex with a repeated vertex next to a good one.
  const Hex_mesh m =
      Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({1, 8, 9, 2, 5, 10, 10, 6})}, 11);
  const auto p = pillow_problem(m, hexes({1}));
  REQUIRE(p);
  CHECK(p->find("8 distinct vertices") != std::string::npos);
  const Repair_result r = repair(m);
  CHECK(r.status != Repair_status::valid);
  CHECK_FALSE(r.mesh.has_value());
  CHECK_FALSE(r.reason.empty());
}

TEST_CASE("repair leaves a valid mesh as it is") {
  const Hex_mesh grid = hex_grid(2, 1, 1);
  const Repair_result r = repair(grid);
  REQUIRE(r.ok());
  CHECK(r.steps.empty());
  CHECK(r.mesh->hexes() == grid.hexes());
}

TEST_CASE("the paper's Table 1 mesh (20 hexes, convexity lost) is pillowed to a certified mesh with its 16 boundary quads") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  const Hex_mesh& table1 = file.mesh;
  REQUIRE(table1.hex_count() == 20);
  // The boundary file uses the paper's node ids.
  Quad_soup boundary = io::read_surface(test::corpus("arrangement/suzuki2005_table1_boundary.txt"));
  for (Quad& q : boundary.quads)
    for (Vertex_id& v : q) {
      const auto it = std::find(file.node_ids.begin(), file.node_ids.end(), static_cast<std::int64_t>(v.index()));
      REQUIRE(it != file.node_ids.end());
      v = vertex_at(it - file.node_ids.begin());
    }
  boundary.vertex_count = table1.vertex_count();
  const Certificate before = certify(table1, &boundary);
  CHECK(before.violation_count == 34);  // hex pairs meeting in something other than a vertex, edge or face

  const Repair_result r = repair(table1, &boundary);
  REQUIRE(r.ok());
  REQUIRE(r.mesh.has_value());
  CHECK(certify(*r.mesh, &boundary).valid());
  CHECK(quad_sets(r.mesh->boundary()) == quad_sets(boundary));
  CHECK(r.mesh->boundary().quads.size() == 16);
  // Input vertex ids are kept; new vertices come after them.
  CHECK(r.mesh->vertex_count() > table1.vertex_count());
  for (Hex_index h : table1.hex_indices())
    for (Vertex_id v : r.mesh->hexes()[h]) CHECK(v.index() < r.mesh->vertex_count());
  // Each pillow adds one hex per quad of its shrink set's boundary and removes violations.
  std::size_t hexes = table1.hex_count();
  for (const Pillow_step& s : r.steps) {
    CHECK(s.violations_after < s.violations_before);
    CHECK(s.hexes_added >= 6);
    hexes += s.hexes_added;
  }
  CHECK(hexes == r.mesh->hex_count());
  CHECK(r.steps.front().violations_before == 34);
  CHECK(r.steps.back().violations_after == 0);
  MESSAGE("Table 1: 20 hexes -> " << r.mesh->hex_count() << " certified hexes in " << r.steps.size()
                                  << " pillows (the paper's recovery: 146)");
  CHECK(r.mesh->hex_count() == 74);
}

TEST_CASE("repair stops at the pillow limit with the reason") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/suzuki2005_table1_20hex.nas"));
  Repair_options o;
  o.max_pillows = 1;
  const Repair_result r = repair(file.mesh, nullptr, o);
  CHECK(r.status == Repair_status::limit);
  CHECK_FALSE(r.mesh.has_value());
  CHECK(r.steps.size() == 1);
  CHECK(r.reason.find("limit") != std::string::npos);
}
