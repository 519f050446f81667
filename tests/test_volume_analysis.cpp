// Sheets, hex chords and defects: the structured grid's textbook numbers and
// the facts of the paper's Table 1 mesh (corpus/volume, named/README.md).
#include <doctest/doctest.h>

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/strategy/cavity_canonical.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/defects.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <algorithm>
#include <map>
#include <set>

using namespace hexcomb;

namespace {

std::string corpus(const std::string& name) { return std::string(HEXCOMB_CORPUS_DIR) + "/volume/" + name; }

void check_grid(std::size_t n) {
  CAPTURE(n);
  const Hex_mesh m = hex_grid(n, n, n);
  const Sheet_analysis sa = sheets(m);
  CHECK(sa.sheets.size() == 3 * n);
  CHECK(sa.boundary_chord_count == 3 * n);  // each sheet is bounded by one ring of boundary quads
  for (const Sheet& s : sa.sheets) {
    CHECK(s.hexes.size() == n * n);
    CHECK(s.quads == n * n);
    CHECK(s.edges == (n + 1) * (n + 1));
    CHECK(s.euler_characteristic == 1);
    CHECK(s.orientable);
    CHECK_FALSE(s.closed);
    CHECK_FALSE(s.self_intersecting());
    CHECK(s.is_disk());
  }
  const Hex_chord_analysis ca = hex_chords(m);
  CHECK(ca.chords.size() == 3 * n * n);
  for (const Hex_chord& c : ca.chords) {
    CHECK(c.length == n);
    CHECK(c.hexes.size() == n);
    CHECK_FALSE(c.closed);
    CHECK(c.ends.size() == 2);
    CHECK(c.self_intersection_hexes.empty());
  }
  const Defects d = defects(m);
  CHECK(d.dual_graph_simple());
  CHECK(d.faces_sharing_two_edges.empty());
  // Interior edges of a grid have valence 4; on the boundary, 2 inside a
  // face of the cube and 1 on its 12 edges.
  CHECK(d.interior_valence.size() == 1);
  CHECK(d.interior_valence.at(4) == 3 * n * (n - 1) * (n - 1));
  CHECK(d.boundary_valence.at(1) == 12 * n);
  CHECK(d.boundary_valence.at(2) == 12 * n * (n - 1));
  CHECK(d.singular_interior_edges.empty());
  CHECK(d.singular_boundary_edges.size() == 12 * n);
}

}  // namespace

TEST_CASE("NxNxN grids: 3N disk sheets of N^2 hexes, 3N^2 hex chords of length N") {
  check_grid(2);
  check_grid(3);
  check_grid(10);
}

TEST_CASE("two cubes glued twice: one hex pair sharing two faces, the dual graph is not simple") {
  const Hex_mesh m = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7}), make_hex({2, 1, 0, 8, 6, 5, 4, 9})}, 10);
  const Defects d = defects(m);
  REQUIRE(d.hexes_sharing_faces.size() == 1);
  CHECK(d.hexes_sharing_faces[0].shared_faces == 2);
  CHECK_FALSE(d.dual_graph_simple());
  // The edge 1-5 between the two shared faces is interior with valence 2: singular.
  CHECK(d.interior_valence == std::map<std::size_t, std::size_t>{{2, 1}});
  CHECK(d.singular_interior_edges == std::vector<std::array<Vertex_id, 2>>{{Vertex_id{1}, Vertex_id{5}}});
  CHECK(d.boundary_valence.at(2) == 6);
}

TEST_CASE("Table 1 of Suzuki, Takahashi and Shepherd: the 20-hex mesh whose convexity is lost") {
  const io::Hex_mesh_file f = io::read_hex_mesh(corpus("suzuki2005_table1_20hex.nas"));
  const Hex_mesh& m = f.mesh;
  CHECK(m.hex_count() == 20);
  CHECK(m.map().is_valid());

  // Its boundary: 16 quads, 18 vertices, equal to the given boundary (node
  // ids of the paper, node k = vertex k - 1) and isomorphic to Schneiders' pyramid.
  const Quad_soup b = m.boundary();
  CHECK(b.quads.size() == 16);
  std::set<Vertex_id> on_boundary;
  for (const Quad& q : b.quads) on_boundary.insert(q.begin(), q.end());
  CHECK(on_boundary.size() == 18);
  Quad_soup given = io::read_surface(corpus("suzuki2005_table1_boundary.txt"));
  for (Quad& q : given.quads)
    for (Vertex_id& v : q) v = Vertex_id(v.index() - 1);
  const Quad_soup pyramid = io::read_surface(corpus("schneiders_pyramid.txt"));
  CHECK(canonical_form(b.quads, false).code == canonical_form(pyramid.quads, false).code);

  const Certificate c = certify(m, &given, 1000);
  CHECK_FALSE(c.valid());
  std::size_t intersections = 0;
  for (const Hex_violation& v : c.violations) {
    CHECK(v.rule != Hex_rule::boundary_mismatch);
    CHECK(v.rule != Hex_rule::face_multiplicity);
    CHECK(v.rule != Hex_rule::hex_structure);
    CHECK(v.rule != Hex_rule::orientation);  // all hexes consistently oriented
    intersections += v.rule == Hex_rule::intersection;
  }
  CHECK(intersections == 34);

  // Exactly 8 hex pairs share two faces, by element id.
  const Defects d = defects(m);
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  for (const Hex_pair_defect& p : d.hexes_sharing_faces) {
    CHECK(p.shared_faces == 2);
    pairs.emplace_back(f.element_ids[p.first.index()], f.element_ids[p.second.index()]);
  }
  CHECK(pairs == std::vector<std::pair<std::int64_t, std::int64_t>>{
                     {23, 25}, {24, 26}, {25, 26}, {27, 28}, {29, 30}, {31, 32}, {31, 35}, {32, 36}});
  CHECK(d.self_adjacent_hexes.empty());
  CHECK(d.faces_sharing_two_edges.empty());

  // 80 edges with the valence histogram {1: 14, 2: 14, 3: 14, 4: 37, 8: 1}.
  CHECK(d.edge_count == 80);
  std::map<std::size_t, std::size_t> all = d.interior_valence;
  for (auto [k, n] : d.boundary_valence) all[k] += n;
  CHECK(all == std::map<std::size_t, std::size_t>{{1, 14}, {2, 14}, {3, 14}, {4, 37}, {8, 1}});
  // Its interior surfaces: the two boundary chords of Schneiders' pyramid
  // (one self-intersecting, one simple) each bound a sheet, and one sheet is
  // closed; the sheet of the self-intersecting chord meets itself.
  const Sheet_analysis sa = sheets(m);
  CHECK(sa.boundary_chord_count == 2);
  REQUIRE(sa.sheets.size() == 3);
  std::size_t closed = 0, crossing = 0;
  for (const Sheet& s : sa.sheets) {
    closed += s.closed;
    crossing += s.self_intersecting();
    CHECK(s.boundary_chords.size() == (s.closed ? 0u : 1u));
  }
  CHECK(closed == 1);
  CHECK(crossing == 1);
  // 32 boundary edges on 16 quads; the rest interior.
  std::size_t boundary_edges = 0;
  for (auto [k, n] : d.boundary_valence) boundary_edges += n;
  CHECK(boundary_edges == 32);
}

TEST_CASE("one chord numbering: a surface in any quad order and the boundary chords of its mesh") {
  // Chords are numbered by their smallest edge in vertex ids (chords.hpp),
  // so reordering the quads and their corners changes no chord's number,
  // and the sheets of a mesh of the surface, which keeps its vertex ids,
  // name the same chords.
  const Quad_soup soup = io::read_surface(std::string(HEXCOMB_CORPUS_DIR) + "/named/cube_3x3x3.txt");
  Quad_soup shuffled = soup;
  std::reverse(shuffled.quads.begin(), shuffled.quads.end());
  for (Quad_index q : shuffled.quads.keys())
    std::rotate(shuffled.quads[q].begin(), shuffled.quads[q].begin() + static_cast<long>(q.index() % 4),
                shuffled.quads[q].end());
  using Edge = std::pair<Vertex_id, Vertex_id>;
  const auto chord_of_edge = [](const Quad_surface& s) {
    const Chords chords(s);
    std::map<Edge, std::size_t> out;
    for (Quad_index q : s.quad_indices())
      for (int side = 0; side < 4; ++side) {
        const Dart d = Quad_surface::dart(q, 2 * side);
        const Vertex_id u = s.vertex(d), v = s.vertex(s.map().alpha(d, 0));
        out[{std::min(u, v), std::max(u, v)}] = chords.chord_of(d);
      }
    return out;
  };
  const Quad_surface surface = Quad_surface::from_soup(soup);
  const std::map<Edge, std::size_t> expected = chord_of_edge(surface);
  CHECK(expected.size() == 108);  // the 54 quads' edges
  CHECK(chord_of_edge(Quad_surface::from_soup(shuffled)) == expected);

  Mesh_options options;
  options.strategy = Strategy::arrangement;
  options.place_vertices = false;
  const Mesh_result r = mesh_surface(surface, options);
  REQUIRE(r.mesh.hex_count() == 27);
  const Sheet_analysis sa = sheets(r.mesh);
  CHECK(sa.boundary_chord_count == 9);
  std::size_t boundary_darts = 0, agreeing = 0;
  for (Dart d : r.mesh.map().darts()) {
    if (!r.mesh.map().is_free(d, 3)) continue;
    ++boundary_darts;
    const Vertex_id u = r.mesh.vertex(d), v = r.mesh.vertex(r.mesh.map().alpha(d, 0));
    agreeing += sa.boundary_chord_of_dart[d] == expected.at({std::min(u, v), std::max(u, v)});
  }
  CHECK(boundary_darts == 54 * 8);
  CHECK(agreeing == boundary_darts);
}
