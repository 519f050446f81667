// Hex complexes (hexes glued in any way, no vertex ids) and sheet surgery on
// them: collapse, sheet and pillow layers, face surfaces; and what they show
// about the stages of the paper's Schneiders' pyramid arrangement (Table 1).
#include <doctest/doctest.h>

#include "pyramid_stages.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/repair/complex_repair.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/surface/chord_collapse.hpp"
#include "hexcomb/volume/complex_sheets.hpp"
#include "hexcomb/strategy/cavity_canonical.hpp"
#include "hexcomb/strategy/mesh_database.hpp"
#include "hexcomb/strategy/spanning_surfaces.hpp"
#include "hexcomb/volume/face_surfaces.hpp"
#include "hexcomb/volume/hex_complex.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <algorithm>
#include <map>

using namespace hexcomb;

using test::boundary_is;
using test::sheet_with_quads;
using test::table1;

TEST_CASE("a mesh read as a complex: a ball, manifold, its boundary and the mesh back") {
  const Hex_mesh grid = hex_grid(2, 3, 2);
  const Hex_complex k(grid);
  CHECK(k.hex_count() == 12);
  CHECK(k.euler_characteristic() == 1);
  CHECK_FALSE(k.manifold_problem());
  // Its boundary: the grid's boundary quads, renumbered compactly.
  Quad_soup b = grid.boundary();
  std::map<Vertex_id, Vertex_id> id;
  for (Quad& q : b.quads)
    for (Vertex_id& v : q) v = id.emplace(v, vertex_at(id.size())).first->second;
  b.vertex_count = id.size();
  CHECK(boundary_is(k, Quad_surface::from_soup(b)));
  const auto back = k.to_hex_mesh();
  REQUIRE(back);
  CHECK(back->map().number_of_darts() == grid.map().number_of_darts());
  for (Dart d : grid.map().darts()) CHECK(back->map().alpha(d, 3) == grid.map().alpha(d, 3));
  CHECK(isomorphic(k, Hex_complex(hex_grid(3, 2, 2))));  // the same grid turned
  CHECK_FALSE(isomorphic(k, Hex_complex(hex_grid(1, 1, 12))));
}

TEST_CASE("collapsing any sheet of the 3x3x3 grid gives the 3x3x2 grid; a layer puts it back") {
  const Hex_complex g(hex_grid(3, 3, 3));
  const Sheet_analysis sa = sheets(g.map());
  REQUIRE(sa.sheets.size() == 9);
  const Hex_complex smaller(hex_grid(3, 3, 2));
  for (std::uint32_t s = 0; s < 9; ++s) {
    const auto c = collapse_sheet(g, sa, s);
    REQUIRE(c);
    CHECK(isomorphic(*c, smaller));
  }
  // The 9 faces between the two levels of the 3x3x2 grid, as a sheet: 9 new hexes.
  std::vector<Dart> faces;
  for (Hex_index h : smaller.hex_indices()) {
    const Dart d = Hex_complex::dart(h, 8);  // top face
    if (!smaller.map().is_free(d, 3)) faces.push_back(d);
  }
  REQUIRE(faces.size() == 9);
  const Layer_insertion layer = insert_layer(smaller, faces);
  REQUIRE(layer.complex);
  CHECK(layer.new_hexes.size() == 9);
  CHECK(isomorphic(*layer.complex, g));
  // Half of them end inside the grid: refused with the rule.
  const std::vector<Dart> half(faces.begin(), faces.begin() + 4);
  const Layer_insertion bad = insert_layer(smaller, half);
  CHECK_FALSE(bad.complex);
  CHECK(bad.reason.find("interior edge") != std::string::npos);
}

TEST_CASE("pillowing hexes of a complex is the mesh pillow") {
  const Hex_mesh g = hex_grid(3, 3, 2);
  using Set = std::vector<Hex_index>;
  for (const Set& set :
       {Set{Hex_index(4)}, Set{Hex_index(0), Hex_index(1), Hex_index(2)}, Set{Hex_index(4), Hex_index(13)}}) {
    const Layer_insertion p = pillow_hexes(Hex_complex(g), set);
    REQUIRE(p.complex);
    const Hex_mesh m = pillow(g, set);
    CHECK(p.complex->hex_count() == m.hex_count());
    CHECK(isomorphic(*p.complex, Hex_complex(m)));
  }
}

TEST_CASE("a pillow around one interior face: two hexes crossing its curve segment, removable again") {
  const Hex_complex g(hex_grid(3, 3, 3));
  const Dart face = Hex_complex::dart(Hex_index(13), 8);  // the centre hex's top face
  const Layer_insertion p = insert_layer(g, std::vector<Dart>{face}, Layer::pillow);
  REQUIRE(p.complex);
  const Hex_complex& k = *p.complex;
  CHECK(k.hex_count() == 29);
  CHECK(p.new_hexes.size() == 2);
  CHECK(k.euler_characteristic() == 1);
  CHECK_FALSE(k.manifold_problem());
  // The two new hexes share their stacked face and the four side faces where
  // the pillow folds: a pillow pair, which a mesh (vertex ids) cannot hold.
  CHECK_FALSE(k.to_hex_mesh());
  const Sheet_analysis sa = sheets(k.map());
  // The pillow crosses its new hexes between bottom and top: along their
  // vertical edges (direction 2).
  constexpr int vertical = reference_hex::first_dart_in_direction[2];
  const std::uint32_t pillow_sheet = sa.sheet_of_dart[Hex_complex::dart(p.new_hexes[0], vertical)];
  CHECK(sa.sheets[pillow_sheet].closed);
  CHECK(sa.sheets[pillow_sheet].quads == 2);
  CHECK(sa.sheets[pillow_sheet].euler_characteristic == 2);
  const auto back = collapse_sheet(k, sa, pillow_sheet);
  REQUIRE(back);
  CHECK(isomorphic(*back, g));
  // A pillow may not touch the boundary.
  CHECK_FALSE(insert_layer(g, std::vector<Dart>{Hex_complex::dart(Hex_index(0), 0)}, Layer::pillow).complex);
}

TEST_CASE("the paper's Table 1 taken apart surface by surface") {
  const Hex_complex t1 = table1();
  CHECK(t1.hex_count() == 20);
  CHECK(t1.euler_characteristic() == 1);
  CHECK_FALSE(t1.manifold_problem());
  const Sheet_analysis sa = sheets(t1.map());
  REQUIRE(sa.sheets.size() == 3);
  // The 24-chord's surface, the 8-chord's disk and the first cylinder.
  const std::uint32_t s24 = sheet_with_quads(sa, 34), s8 = sheet_with_quads(sa, 12), cylinder = sheet_with_quads(sa, 14);
  CHECK(sa.sheets[s24].orientable);
  CHECK(sa.sheets[s24].euler_characteristic == 1);
  CHECK(sa.sheets[s8].is_disk());
  CHECK(sa.sheets[cylinder].closed);
  CHECK(sa.sheets[cylinder].euler_characteristic == 2);
  // Triple points by surfaces: 2 of the 24-chord's surface alone (the
  // paper's "two triple points"), 4 where the disk crosses its
  // self-intersection curves, 6 where the cylinder does, 8 of all three.
  std::map<std::vector<std::uint32_t>, int> kinds;
  for (Hex_index h : t1.hex_indices()) {
    std::vector<std::uint32_t> k;
    for (int d : reference_hex::first_dart_in_direction) k.push_back(sa.sheet_of_dart[Hex_complex::dart(h, d)]);
    std::sort(k.begin(), k.end());
    ++kinds[k];
  }
  CHECK(kinds[{s24, s24, s24}] == 2);
  int with_disk = 0, with_cylinder = 0, all_three = 0;
  for (const auto& [k, n] : kinds) {
    const bool disk = std::count(k.begin(), k.end(), s8) > 0, cyl = std::count(k.begin(), k.end(), cylinder) > 0;
    if (disk && cyl) all_three += n;
    else if (disk) with_disk += n;
    else if (cyl) with_cylinder += n;
  }
  CHECK(with_disk == 4);
  CHECK(with_cylinder == 6);
  CHECK(all_three == 8);

  // Without the disk: 8 hexes bounded by the 24-chord alone on the sphere
  // (the pyramid with the 8-chord collapsed) -- the sweep and the cylinder.
  const auto sweep_and_cylinder = collapse_sheet(t1, sa, s8);
  REQUIRE(sweep_and_cylinder);
  CHECK(sweep_and_cylinder->hex_count() == 8);
  CHECK(sweep_and_cylinder->euler_characteristic() == 1);
  CHECK_FALSE(sweep_and_cylinder->manifold_problem());
  CHECK(boundary_is(*sweep_and_cylinder, test::pyramid_without_8_chord().surface));

  // Without the cylinder too, the sweep alone has its 2 triple points, but
  // one of its self-intersection curves joins two boundary quads with no
  // triple point on it: flattening the cylinder's hexes there leaves no
  // hex, and those two quads are lost (6 boundary quads, not 8).  The sweep
  // alone is not dual to any hex complex, which is why the paper's 20-hex
  // stage already holds the cylinder.
  const Sheet_analysis sa2 = sheets(sweep_and_cylinder->map());
  std::uint32_t closed = 0;
  for (std::uint32_t i = 0; i < sa2.sheets.size(); ++i)
    if (sa2.sheets[i].closed) closed = i;
  const auto sweep = collapse_sheet(*sweep_and_cylinder, sa2, closed);
  REQUIRE(sweep);
  CHECK(sweep->hex_count() == 2);
  CHECK(sweep->boundary().map.number_of_darts() == 6 * 8);
}

TEST_CASE("the cylinder and the disk of Table 1 each cross curve segments twice in a row") {
  // A sheet crossing a hex and, across that hex's faces in the sheet's
  // direction, a neighbour in the same direction, crosses the curve segment
  // between them twice: insert_layer (each face once) cannot put it back;
  // insert_folded, with two copies on that face, can (the folded-layer test).
  const Hex_complex t1 = table1();
  const Sheet_analysis sa = sheets(t1.map());
  auto stacked = [&](std::uint32_t s) {
    std::size_t n = 0;
    for (Hex_index h : sa.sheets[s].hexes)
      for (int f = 0; f < 6; ++f) {
        const Dart d = Hex_complex::dart(h, 8 * f);
        // A face across the sheet's direction holds no edge of the sheet.
        if (sa.sheet_of_dart[d] == s || sa.sheet_of_dart[t1.map().alpha(d, 1)] == s) continue;
        const Dart e = t1.map().alpha(d, 3);
        if (e != d && (sa.sheet_of_dart[e] != s && sa.sheet_of_dart[t1.map().alpha(e, 1)] != s) &&
            std::binary_search(sa.sheets[s].hexes.begin(), sa.sheets[s].hexes.end(), Hex_mesh::hex_of(e)))
          ++n;
      }
    return n / 2;  // each stacked pair seen from both hexes
  };
  CHECK(stacked(sheet_with_quads(sa, 14)) == 7);  // all 14 cylinder hexes, in 7 pairs
  CHECK(stacked(sheet_with_quads(sa, 12)) == 4);  // 8 of the disk's 12 hexes

  // So the 8-chord disks that do go back into the sweep-and-cylinder stage
  // as surfaces of faces are other disks: 25, of 4 to 10 faces, each giving
  // a complex bounded by the pyramid, none of 20 hexes.
  const auto stage = collapse_sheet(t1, sa, sheet_with_quads(sa, 12));
  REQUIRE(stage);
  const test::Without_8_chord w = test::pyramid_without_8_chord();
  const Quad_surface pyr = test::pyramid();
  CHECK(w.loop.size() == 8);
  const Face_surface_rules rules = test::eight_chord_disk_rules(*stage, w);
  CHECK(rules.border.size() == 8);
  const Hex_complex::Cells faces = stage->faces();
  std::map<std::size_t, int> by_size;
  const Hex_complex t1_again = table1();
  std::size_t found = for_each_face_surface(*stage, rules, [&](std::span<const std::uint32_t> fs) {
    std::vector<Dart> darts;
    for (std::uint32_t f : fs) darts.push_back(faces.dart[f]);
    const Layer_insertion r = insert_layer(*stage, darts);
    REQUIRE(r.complex);
    CHECK(boundary_is(*r.complex, pyr));
    CHECK_FALSE(r.complex->manifold_problem());
    CHECK_FALSE(isomorphic(*r.complex, t1_again));
    ++by_size[r.complex->hex_count()];
    return true;
  });
  CHECK(found == 25);
  CHECK(by_size[12] == 2);
  CHECK(by_size[20] == 0);
}

TEST_CASE("the collar of a surface, and a mesh's boundary layer removed again") {
  const Quad_surface cube = Quad_surface::from_soup(io::read_surface(test::corpus("named/cube.txt")));
  const Hex_complex c = collar(cube);
  CHECK(c.hex_count() == 6);
  CHECK_FALSE(c.manifold_problem());
  // Two boundary components, the cube outside and its copy inside: a
  // thickened sphere.
  CHECK(c.boundary().map.number_of_connected_components() == 2);
  CHECK(c.euler_characteristic() == 2);
  // A layer along the whole boundary of a grid is a collar; taking it off
  // gives the grid back.
  const Hex_mesh g = hex_grid(2, 2, 1);
  const Layer_insertion layer = pillow_hexes(Hex_complex(g), g.hex_indices().to_vector());
  REQUIRE(layer.complex);
  CHECK(layer.complex->hex_count() == 4 + 16);
  // remove_collar() expects the collar first; the grid's hexes come first
  // here, so it refuses.
  CHECK_FALSE(remove_collar(*layer.complex, 16));
}

TEST_CASE("recovery of complexes: Table 1 and a pillow pair become certified meshes with the same boundary") {
  const Complex_repair_result t1 = repair_complex(table1());
  REQUIRE(t1.ok());
  CHECK(t1.complex_pillows == 0);  // Table 1 is a mesh already (with doublets)
  CHECK(t1.hexes_as_mesh == 20);
  CHECK(t1.repair.mesh->hex_count() == 74);
  CHECK(boundary_is(Hex_complex(*t1.repair.mesh), test::pyramid()));

  const Hex_complex g(hex_grid(3, 3, 3));
  const Layer_insertion p = insert_layer(g, std::vector<Dart>{Hex_complex::dart(Hex_index(13), 8)}, Layer::pillow);
  REQUIRE(p.complex);
  REQUIRE_FALSE(p.complex->to_hex_mesh());
  const Complex_repair_result r = repair_complex(*p.complex);
  CHECK(r.complex_pillows > 0);
  REQUIRE(r.ok());
  CHECK(certify(*r.repair.mesh).valid());
  CHECK(isomorphism(Hex_complex(*r.repair.mesh).boundary().map, g.boundary().map).has_value());
}

TEST_CASE("folded layers: Table 1's disk put back from its trace, and the grid's layers") {
  // The disk crosses 4 curve segments of the smaller complex twice: its trace
  // is 8 faces with 1,1,2,2,2,2,1,1 copies, and insert_folded (continuing
  // across hexes where it can) gives Table 1 back.
  const Hex_complex t1 = table1();
  const Sheet_analysis sa = sheets(t1.map());
  Folded_layer trace;
  const auto without = collapse_sheet(t1, sa, sheet_with_quads(sa, 12), &trace);
  REQUIRE(without);
  CHECK(trace.faces.size() == 8);
  std::vector<std::uint8_t> copies = trace.copies;
  std::sort(copies.begin(), copies.end());
  CHECK(copies == std::vector<std::uint8_t>{1, 1, 1, 1, 2, 2, 2, 2});
  const Layer_insertion back = insert_folded(*without, trace);
  REQUIRE(back.complex);
  CHECK(back.new_hexes.size() == 12);
  CHECK(isomorphic(*back.complex, t1));
  // A sheet of the grid collapsed and put back the same way.
  const Hex_complex g(hex_grid(3, 2, 2));
  const Sheet_analysis sg = sheets(g.map());
  for (std::uint32_t s = 0; s < sg.sheets.size(); ++s) {
    Folded_layer t;
    const auto smaller = collapse_sheet(g, sg, s, &t);
    REQUIRE(smaller);
    const Layer_insertion again = insert_folded(*smaller, t);
    REQUIRE(again.complex);
    CHECK(isomorphic(*again.complex, g));
  }
  // An odd number of copies around an interior edge cannot be paired.
  const Hex_complex big(hex_grid(3, 3, 3));
  Folded_layer odd{{Hex_complex::dart(Hex_index(13), 8)}, {1}};
  const Layer_insertion refused = insert_folded(big, odd);
  CHECK_FALSE(refused.complex);
  CHECK(refused.reason.find("cannot be paired") != std::string::npos);
}

TEST_CASE("the recipe's 38-hex mesh of Schneiders' pyramid: certified with the pyramid's vertex ids, not in the database") {
  const io::Hex_mesh_file file = io::read_hex_mesh(test::corpus("arrangement/schneiders_pyramid_recipe_38.vtk"));
  CHECK(file.mesh.hex_count() == 38);
  const Quad_soup pyramid = io::read_surface(test::corpus("arrangement/schneiders_pyramid.txt"));
  Quad_soup boundary = pyramid;
  boundary.vertex_count = file.mesh.vertex_count();
  CHECK(certify(file.mesh, &boundary).valid());
  // The built-in database holds only what its generator grows, and that
  // never reaches the pyramid's boundary: the search must build on it.
  const Quad_surface s = Quad_surface::from_soup(pyramid);
  CHECK(Mesh_database::builtin().find(canonical_form(s.quads(), false).code) == nullptr);
}
