// Hex_mesh as a 3-G-map and the certificate, on grids and on meshes broken
// in the ways the literature names (Verhetsel, Pellerin, Remacle 2019).
#include <doctest/doctest.h>

#include "corpus_path.hpp"
#include "handle_checks.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/strategy/construct.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/hex_mesh.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "hexcomb/volume/sheet_labels.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>

using namespace hexcomb;

namespace {

bool has_rule(const Certificate& c, Hex_rule r) {
  return std::any_of(c.violations.begin(), c.violations.end(), [&](const Hex_violation& v) { return v.rule == r; });
}
std::size_t count_rule(const Certificate& c, Hex_rule r) {
  return static_cast<std::size_t>(
      std::count_if(c.violations.begin(), c.violations.end(), [&](const Hex_violation& v) { return v.rule == r; }));
}

// The construction's mesh of a corpus surface, with the surface as a soup.
std::pair<Hex_mesh, Quad_soup> constructed(const std::string& relative) {
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus(relative)));
  construct::Construction c = construct::construct_hexes(s);
  Quad_soup b;
  b.vertex_count = s.vertex_count();
  b.quads = s.quads();
  return {Hex_mesh::from_hexes(std::move(c.hexes), c.vertex_count), std::move(b)};
}

// The stored face adjacency is the 3-G-map's alpha_3, dart for dart: each
// of a face's 8 darts goes to a dart of the glued face at the same vertex,
// or is free on a boundary face.  Returns the number of glued faces.
std::size_t check_adjacency_is_alpha3(const Hex_mesh& m) {
  const Gmap<3>& g = m.map();
  std::size_t glued = 0;
  for (Hex_index h : m.hex_indices())
    for (int f = 0; f < 6; ++f) {
      const Hex_mesh::Face_use w = m.glued_face(h, f);
      glued += w != Hex_mesh::no_face;
      for (int k = 8 * f; k < 8 * f + 8; ++k) {
        const Dart d = Hex_mesh::dart(h, k);
        const Dart e = g.alpha(d, 3);
        if (w == Hex_mesh::no_face) {
          CHECK(e == d);
        } else {
          CHECK(Hex_mesh::hex_of(e) == Hex_mesh::hex_of_use(w));
          CHECK(Hex_mesh::face_of(e) == Hex_mesh::face_of_use(w));
          CHECK(m.vertex(e) == m.vertex(d));
          CHECK(m.glued_face(Hex_mesh::hex_of_use(w), Hex_mesh::face_of_use(w)) ==
                6 * h.index() + static_cast<std::size_t>(f));
        }
      }
    }
  return glued;
}

// sheet_labels() names every (hex, direction) by the sheet sheets() puts its
// darts in, and counts the same sheets.
void check_sheet_labels(const Hex_mesh& m) {
  const Sheet_analysis sa = sheets(m);
  const Sheet_labels labels = sheet_labels(m);
  REQUIRE(labels.of_hex.size() == m.hex_count());
  CHECK(labels.count == sa.sheets.size());
  std::size_t mismatches = 0;
  for (Hex_index h : m.hex_indices())
    for (int dir = 0; dir < 3; ++dir)
      mismatches +=
          labels.of_hex[h][static_cast<std::size_t>(dir)] !=
          sa.sheet_of_dart[Hex_mesh::dart(h, reference_hex::first_dart_in_direction[static_cast<std::size_t>(dir)])];
  CHECK(mismatches == 0);
  const std::vector<std::vector<Hex_index>> hexes = labels.hexes_of_sheets();
  for (std::size_t s = 0; s < sa.sheets.size(); ++s) CHECK(hexes[s] == sa.sheets[s].hexes);
}

}  // namespace

TEST_CASE("a hex index is a handle of its own: no integer, vertex id or dart passes for one") {
  static_assert(test::is_own_handle<Hex_index, Hex_map<int>>);
  static_assert(!std::is_convertible_v<Vertex_id, Hex_index> && !std::is_constructible_v<Hex_index, Vertex_id> &&
                !std::is_constructible_v<Hex_index, Dart> && !std::is_convertible_v<Hex_index, Dart>);
  static_assert(!test::indexable_by<Hex_map<int>, Vertex_id> && !test::indexable_by<Hex_map<int>, Dart> &&
                !test::indexable_by<Vertex_map<int>, Hex_index>);
  static_assert(std::numeric_limits<Hex_index>::max() == no_hex);

  // A mesh hands out its hexes as indices; darts and face uses lead back to them.
  const Hex_mesh g = hex_grid(3, 2, 1);
  CHECK(g.hex_indices().size() == 6);
  std::size_t seen = 0;
  for (Hex_index h : g.hex_indices()) {
    CHECK(g.hexes().contains(h));
    for (int k = 0; k < reference_hex::darts; ++k) CHECK(Hex_mesh::hex_of(Hex_mesh::dart(h, k)) == h);
    for (int f = 0; f < 6; ++f) CHECK(Hex_mesh::hex_of_use(Hex_mesh::face_use(h, f)) == h);
    ++seen;
  }
  CHECK(seen == 6);
  CHECK_FALSE(g.hexes().contains(hex_at(6)));
  // The certificate names hexes by index, and a message prints one as its number.
  std::vector<Hex> hexes = g.hexes().values();
  hexes[4] = inverted(hexes[4]);
  const Certificate c = certify(Hex_mesh::from_hexes(hexes, g.vertex_count()));
  REQUIRE_FALSE(c.valid());
  CHECK(std::find(c.violations.front().hexes.begin(), c.violations.front().hexes.end(), hex_at(4)) !=
        c.violations.front().hexes.end());
  CHECK(fmt::format("hex {}", hex_at(4)) == "hex 4");
}

TEST_CASE("a single hex is a valid 3-G-map with 48 darts and 6 boundary quads") {
  const Hex_mesh m = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7})}, 8);
  CHECK(m.map().number_of_darts() == 48);
  CHECK(m.map().is_valid());
  CHECK(m.map().number_of_cells(0) == 8);
  CHECK(m.map().number_of_cells(1) == 12);
  CHECK(m.map().number_of_cells(2) == 6);
  CHECK(m.map().number_of_cells(3) == 1);
  CHECK(m.map().is_orientable());
  for (Dart d : m.map().darts()) CHECK(m.map().is_free(d, 3));
  const Quad_soup b = m.boundary();
  CHECK(b.quads.size() == 6);
  CHECK(certify(m).valid());
}

TEST_CASE("a 2x2x2 grid: 3-G-map cells, boundary of 24 quads, certified against its boundary") {
  const Hex_mesh m = hex_grid(2, 2, 2);
  CHECK(m.hex_count() == 8);
  CHECK(m.vertex_count() == 27);
  const Gmap<3>& g = m.map();
  CHECK(g.is_valid());
  CHECK(g.is_orientable());
  CHECK(g.number_of_cells(0) == 27);
  CHECK(g.number_of_cells(1) == 54);
  CHECK(g.number_of_cells(2) == 36);
  CHECK(g.number_of_cells(3) == 8);
  CHECK(g.number_of_connected_components() == 1);
  // Every dart's vertex is constant on its vertex orbit <a1, a2, a3>.
  for (Dart d : g.darts())
    for (int i = 1; i <= 3; ++i) CHECK(m.vertex(g.alpha(d, i)) == m.vertex(d));
  const Quad_soup b = m.boundary();
  CHECK(b.quads.size() == 24);
  const Certificate c = certify(m, &b);
  CHECK(c.valid());
  CHECK(c.violations.empty());
}

TEST_CASE("boundary quads run outward: the grid's bottom face is seen from below") {
  const Hex_mesh m = hex_grid(1, 1, 1);
  const Quad_soup b = m.boundary();
  // Newell normal of each boundary quad points away from the cube centre.
  for (const Quad& q : b.quads) {
    Point n{0, 0, 0}, c{0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      const Point& p = m.points()[q[static_cast<std::size_t>(i)]];
      const Point& r = m.points()[q[static_cast<std::size_t>((i + 1) % 4)]];
      n[0] += (p[1] - r[1]) * (p[2] + r[2]);
      n[1] += (p[2] - r[2]) * (p[0] + r[0]);
      n[2] += (p[0] - r[0]) * (p[1] + r[1]);
      for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] += p[static_cast<std::size_t>(k)] / 4;
    }
    double dot = 0;
    for (int k = 0; k < 3; ++k) dot += n[static_cast<std::size_t>(k)] * (c[static_cast<std::size_t>(k)] - 0.5);
    CHECK(dot > 0);
  }
}

TEST_CASE("a 10x10x10 grid is valid") {
  const Hex_mesh m = hex_grid(10, 10, 10);
  CHECK(m.map().is_valid());
  const Quad_soup b = m.boundary();
  CHECK(b.quads.size() == 600);
  CHECK(certify(m, &b).valid());
}

TEST_CASE("a hex removed: rejected against the original boundary, and a cavity is not a ball") {
  const Hex_mesh full = hex_grid(2, 2, 2);
  const Quad_soup b = full.boundary();
  std::vector<Hex> hexes = full.hexes().values();
  hexes.erase(hexes.begin());
  const Hex_mesh corner = Hex_mesh::from_hexes(hexes, full.vertex_count());
  CHECK(certify(corner).valid());  // a 2x2x2 grid minus a corner is still a ball
  const Certificate c = certify(corner, &b);
  CHECK_FALSE(c.valid());
  CHECK(has_rule(c, Hex_rule::boundary_mismatch));
  CHECK(count_rule(c, Hex_rule::boundary_mismatch) == 6);  // 3 quads missing, 3 faces extra

  const Hex_mesh g3 = hex_grid(3, 3, 3);
  std::vector<Hex> holed = g3.hexes().values();
  holed.erase(holed.begin() + 13);  // the centre hex
  const Certificate c2 = certify(Hex_mesh::from_hexes(holed, g3.vertex_count()));
  CHECK_FALSE(c2.valid());
  CHECK(has_rule(c2, Hex_rule::euler));
  CHECK(c2.violation_count == count_rule(c2, Hex_rule::euler));
}

TEST_CASE("two hexes glued twice share six vertices: intersection") {
  // B lists A's faces 0-1-5-4 and 1-2-6-5 reversed: glued along both.
  const Hex_mesh m = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({2, 1, 0, 8, 6, 5, 4, 9})}, 10);
  CHECK(m.map().is_valid());
  const Certificate c = certify(m);
  CHECK_FALSE(c.valid());
  REQUIRE(has_rule(c, Hex_rule::intersection));
  const auto& v = *std::find_if(c.violations.begin(), c.violations.end(),
                                [](const Hex_violation& x) { return x.rule == Hex_rule::intersection; });
  CHECK(v.hexes == std::vector<Hex_index>{Hex_index(0), Hex_index(1)});
  CHECK(v.vertices ==
        std::vector<Vertex_id>{Vertex_id{0}, Vertex_id{1}, Vertex_id{2}, Vertex_id{4}, Vertex_id{5}, Vertex_id{6}});
}

TEST_CASE("two hexes sharing a diagonal through a vertex in many hexes: intersection") {
  // Hexes 0 and 1 share vertices 0 and 6, a body diagonal of hex 0.  Vertex
  // 0 is also in 20 more hexes, so it is the busiest vertex of both, which
  // the pair search skips; the pair is still found through vertex 6.
  std::vector<Hex> hexes{make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({0, 8, 9, 10, 11, 12, 6, 13})};
  std::uint32_t next = 14;
  for (int k = 0; k < 20; ++k) {
    Hex h{};
    for (std::size_t c = 1; c < 8; ++c) h[c] = vertex_at(next++);
    hexes.push_back(h);
  }
  const Certificate c = certify(Hex_mesh::from_hexes(hexes, next));
  REQUIRE(has_rule(c, Hex_rule::intersection));
  const auto& v = *std::find_if(c.violations.begin(), c.violations.end(),
                                [](const Hex_violation& x) { return x.rule == Hex_rule::intersection; });
  CHECK(v.hexes == std::vector<Hex_index>{Hex_index(0), Hex_index(1)});
  CHECK(v.vertices == std::vector<Vertex_id>{Vertex_id{0}, Vertex_id{6}});
  CHECK(count_rule(c, Hex_rule::intersection) == 1);
}

TEST_CASE("a pinched vertex: two cubes sharing one corner") {
  const Hex_mesh m =
      Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({6, 8, 9, 10, 11, 12, 13, 14})}, 15);
  const Certificate c = certify(m);
  CHECK_FALSE(c.valid());
  REQUIRE(has_rule(c, Hex_rule::vertex_link));
  const auto& v = *std::find_if(c.violations.begin(), c.violations.end(),
                                [](const Hex_violation& x) { return x.rule == Hex_rule::vertex_link; });
  CHECK(v.vertices == std::vector<Vertex_id>{Vertex_id{6}});
  CHECK(count_rule(c, Hex_rule::vertex_link) == 1);
}

TEST_CASE("a twisted face: same four vertices, other edges, is not glued and is an intersection") {
  const Hex_mesh g = hex_grid(2, 1, 1);
  std::vector<Hex> hexes = g.hexes().values();
  std::swap(hexes[1][4], hexes[1][7]);  // hex 1's face towards hex 0 becomes 2-1-6-5
  const Hex_mesh m = Hex_mesh::from_hexes(hexes, g.vertex_count());
  CHECK(m.map().is_valid());
  CHECK(m.boundary().quads.size() == 12);  // nothing glued
  const Certificate c = certify(m);
  CHECK_FALSE(c.valid());
  CHECK(has_rule(c, Hex_rule::intersection));
}

TEST_CASE("an inverted hex breaks the orientation rule; a mirrored mesh is oriented inward") {
  std::vector<Hex> hexes = hex_grid(2, 1, 1).hexes().values();
  const Hex h = hexes[1];
  hexes[1] = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  const Certificate c = certify(Hex_mesh::from_hexes(hexes, 12));
  CHECK(count_rule(c, Hex_rule::orientation) == 1);
  CHECK(c.violation_count == 1);

  const Hex_mesh g = hex_grid(2, 2, 2);
  const Quad_soup b = g.boundary();
  std::vector<Hex> mirrored = g.hexes().values();
  for (Hex& x : mirrored) x = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
  const Certificate c2 = certify(Hex_mesh::from_hexes(mirrored, g.vertex_count()), &b);
  CHECK(c2.violation_count == 1);
  CHECK(has_rule(c2, Hex_rule::orientation));
}

TEST_CASE("a degenerate hex and a face in three hexes") {
  const Certificate c = certify(Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 6})}, 7));
  CHECK(has_rule(c, Hex_rule::hex_structure));
  // Three hexes on the face 4-5-6-7 of the first.
  const Hex_mesh fin = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({4, 5, 6, 7, 8, 9, 10, 11}),
                                             make_hex({4, 5, 6, 7, 12, 13, 14, 15})},
                                            16);
  CHECK(fin.map().is_valid());
  const Certificate c2 = certify(fin);
  CHECK(count_rule(c2, Hex_rule::face_multiplicity) == 1);
}

TEST_CASE("the violation list is capped, the count is not") {
  std::vector<Hex> hexes = hex_grid(4, 4, 4).hexes().values();
  for (Hex& x : hexes) x = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
  for (std::size_t k = 0; k < hexes.size(); k += 2) {
    Hex& x = hexes[k];
    x = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
  }
  const Certificate c = certify(Hex_mesh::from_hexes(hexes, 125), nullptr, 5);
  CHECK(c.violations.size() == 5);
  CHECK(c.violation_count > 5);
}

TEST_CASE("from_hexes rejects a vertex id out of range") {
  CHECK_THROWS_AS(Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 8})}, 8), std::invalid_argument);
}

TEST_CASE("the face adjacency is the 3-G-map's alpha_3 on a grid and on a constructed mesh") {
  // A 4x3x2 grid: 3*3*2 + 4*2*2 + 4*3*1 = 46 interior faces, each glued from both sides.
  const Hex_mesh grid = hex_grid(4, 3, 2);
  CHECK(check_adjacency_is_alpha3(grid) == 2 * 46);
  CHECK(grid.face_clash_count() == 0);
  CHECK(grid.boundary().quads.size() == 2 * (4 * 3 + 4 * 2 + 3 * 2));

  // The construction on the gmsh sphere of 96 quads: every face but the 96
  // boundary ones glued.
  const auto [m, surface] = constructed("gmsh/sphere_q100.obj");
  CHECK(m.hex_count() == 7680);  // 80 a quad, the pillowed templates
  CHECK(check_adjacency_is_alpha3(m) == 6 * m.hex_count() - surface.quads.size());
  CHECK(m.face_clash_count() == 0);
  CHECK(m.map().is_valid());
  CHECK(certify(m, &surface).valid());
}

TEST_CASE("face clashes: a face in three hexes, a twisted pair") {
  // The first hex's top face 4-5-6-7 in two more hexes: the first two are
  // glued, the third is free, and all three are one clash.
  const Hex_mesh fin = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({4, 5, 6, 7, 8, 9, 10, 11}),
                                             make_hex({4, 5, 6, 7, 12, 13, 14, 15})},
                                            16);
  CHECK(fin.glued_face(Hex_index(0), 1) == 6 * 1 + 0);
  CHECK(fin.glued_face(Hex_index(1), 0) == 6 * 0 + 1);
  CHECK(fin.is_boundary_face(Hex_index(2), 0));
  REQUIRE(fin.face_clash_count() == 1);
  CHECK(fin.face_clash(0) == std::vector<Hex_mesh::Face_use>{1, 6, 12});
  check_adjacency_is_alpha3(fin);

  const Hex_mesh g = hex_grid(2, 1, 1);
  std::vector<Hex> hexes = g.hexes().values();
  std::swap(hexes[1][4], hexes[1][7]);
  const Hex_mesh twisted = Hex_mesh::from_hexes(hexes, g.vertex_count());
  REQUIRE(twisted.face_clash_count() == 1);
  CHECK(twisted.face_clash(0).size() == 2);
  for (Hex_mesh::Face_use u : twisted.face_clash(0))
    CHECK(twisted.is_boundary_face(Hex_mesh::hex_of_use(u), Hex_mesh::face_of_use(u)));
}

TEST_CASE("a copy of a mesh shares its 3-G-map, built once") {
  const Hex_mesh g = hex_grid(2, 2, 2);
  const Hex_mesh copy = g;
  CHECK(&copy.map() == &g.map());
  CHECK(copy.map().number_of_darts() == 48 * 8);
  CHECK(g.memory_bytes() == 8 * (sizeof(Hex) + 6 * sizeof(Hex_mesh::Face_use)));
}

TEST_CASE("sheet labels from the face adjacency are the 3-G-map's sheets") {
  check_sheet_labels(hex_grid(3, 2, 2));
  // Constructed meshes have self-intersecting sheets (hexes crossed twice by one).
  const auto [m, surface] = constructed("gmsh/sphere_q100.obj");
  const Sheet_analysis sa = sheets(m);
  CHECK(std::any_of(sa.sheets.begin(), sa.sheets.end(), [](const Sheet& s) { return s.self_intersecting(); }));
  check_sheet_labels(m);
  check_sheet_labels(constructed("gmsh/lshape_q100.obj").first);
  // A twisted face and a face in three hexes: glued as the map is.
  std::vector<Hex> hexes = hex_grid(2, 1, 1).hexes().values();
  std::swap(hexes[1][4], hexes[1][7]);
  check_sheet_labels(Hex_mesh::from_hexes(hexes, 12));
  check_sheet_labels(Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({4, 5, 6, 7, 8, 9, 10, 11}),
                                           make_hex({4, 5, 6, 7, 12, 13, 14, 15})},
                                          16));
}
