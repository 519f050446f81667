// Layer peeling: a box's boundary comes apart slice by slice into its grid,
// at any size and in any proportions; where only self-intersecting chords
// are left, peeling stops and says so; the arrangement strategy and `auto`
// keep a peeled mesh only when it certifies.
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/strategy/arrangement.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/volume/boundary_first.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheets.hpp"
#include "strategy/layer_peeling.hpp"

#include <algorithm>
#include <array>

using namespace hexcomb;

namespace {

Quad_surface box_boundary(std::size_t nx, std::size_t ny, std::size_t nz) {
  Quad_soup soup = boundary_first(hex_grid(nx, ny, nz)).boundary;
  soup.name = "box";
  return Quad_surface::from_soup(soup);
}

bool certified_on(const Quad_surface& s, const std::vector<Hex>& hexes, std::size_t vertex_count) {
  Quad_soup b;
  b.vertex_count = vertex_count;
  b.quads = s.quads();
  return certify(Hex_mesh::from_hexes(hexes, vertex_count), &b).valid();
}

}  // namespace

TEST_CASE("peeling a box's boundary gives its grid, one slice per chord but the cube's three") {
  for (const std::array<std::size_t, 3> n :
       {std::array<std::size_t, 3>{1, 1, 1}, {2, 3, 4}, {1, 5, 2}, {7, 2, 3}, {6, 6, 6}}) {
    CAPTURE(n[0]);
    CAPTURE(n[1]);
    CAPTURE(n[2]);
    const Quad_surface s = box_boundary(n[0], n[1], n[2]);
    const Layer_peeling p = peel_layers(s);
    REQUIRE(p.reached_cube());
    CHECK(p.hexes.size() == n[0] * n[1] * n[2]);
    CHECK(p.vertex_count == (n[0] + 1) * (n[1] + 1) * (n[2] + 1));
    CHECK(p.layers.size() == n[0] + n[1] + n[2] - 3);
    CHECK(certified_on(s, p.hexes, p.vertex_count));
    // Each layer is a face of the box that is left, the smallest one: its
    // quads are what the chord's collapse removes from the surface next.
    std::array<std::size_t, 3> box = n;
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
      const Peeled_layer& l = p.layers[i];
      CHECK(l.quads == 2 * (box[0] * box[1] + box[1] * box[2] + box[0] * box[2]));
      if (i + 1 < p.layers.size()) CHECK(p.layers[i + 1].quads == l.quads - l.chord_length);
      // The slice comes off the longest side (the smallest face).
      const std::size_t longest = static_cast<std::size_t>(std::max_element(box.begin(), box.end()) - box.begin());
      CHECK(l.hexes == box[0] * box[1] * box[2] / box[longest]);
      CHECK(l.chord_length == 2 * (box[0] + box[1] + box[2] - box[longest]));
      --box[longest];
    }
    CHECK(box == std::array<std::size_t, 3>{1, 1, 1});
    // The grid's sheets: one flat disk per slice plane.
    const Sheet_analysis a = sheets(Hex_mesh::from_hexes(p.hexes, p.vertex_count));
    CHECK(a.sheets.size() == n[0] + n[1] + n[2]);
    for (const Sheet& sheet : a.sheets) CHECK(sheet.euler_characteristic == 1);
  }
}

TEST_CASE("peeling gives the structured mesh of an L-shaped prism and of a box with an octant cut away") {
  // The grid's hexes off a corner block (i >= cx, j >= cy, k >= cz), ids compacted.
  const auto block_removed = [](std::size_t n, std::size_t cx, std::size_t cy, std::size_t cz) {
    const Hex_mesh g = hex_grid(n, n, n);
    std::vector<Hex> kept;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i)
          if (i < cx || j < cy || k < cz) kept.push_back(g.hexes()[hex_at(i + n * (j + n * k))]);
    Vertex_map<Vertex_id> id(g.vertex_count(), no_vertex);
    std::uint32_t next = 0;
    for (Hex& h : kept)
      for (Vertex_id& v : h) {
        if (id[v] == no_vertex) id[v] = vertex_at(next++);
        v = id[v];
      }
    return Hex_mesh::from_hexes(std::move(kept), next);
  };
  for (const std::array<std::size_t, 4> shape : {std::array<std::size_t, 4>{6, 3, 3, 0}, {8, 4, 4, 4}, {5, 1, 1, 1}}) {
    CAPTURE(shape[0]);
    const Hex_mesh m = block_removed(shape[0], shape[1], shape[2], shape[3]);
    const Quad_surface s = Quad_surface::from_soup(boundary_first(m).boundary);
    const Layer_peeling p = peel_layers(s);
    REQUIRE(p.reached_cube());
    CHECK(p.hexes.size() == m.hex_count());
    CHECK(p.vertex_count == m.vertex_count());
    CHECK(certified_on(s, p.hexes, p.vertex_count));
  }
}

TEST_CASE("peeling stops where only self-intersecting chords are left, with the layers it peeled") {
  // Schneiders' pyramid: its 8-chord is simple; what it leaves has only the
  // self-intersecting 24-chord.
  const Quad_surface pyramid = Quad_surface::from_soup(io::read_surface(test::corpus("named/schneiders_pyramid.txt")));
  const Layer_peeling p = peel_layers(pyramid);
  CHECK_FALSE(p.reached_cube());
  REQUIRE(p.layers.size() == 1);
  CHECK(p.layers[0].chord_length == 8);
  CHECK(p.hexes.size() == p.layers[0].hexes);
  CHECK(p.reason.find("no simple chord of the 8-quad surface") != std::string::npos);
  // The same for the sweep input of case (b): the arrangement then meshes it
  // by its elimination, as a cut through the self-crossing chord.
  const Quad_surface sweep = Quad_surface::from_soup(io::read_surface(test::corpus("arrangement/sweep_3x3x2.txt")));
  CHECK_FALSE(peel_layers(sweep).reached_cube());
  const Arrangement_result r = arrange_surfaces(sweep);
  REQUIRE(r.ok());
  CHECK(std::none_of(r.insertions.begin(), r.insertions.end(),
                     [](const Surface_insertion& i) { return i.kind == Surface_insertion::Kind::peel; }));
}

TEST_CASE("the peeling's bookkeeping holds on random spheres, and the arrangement keeps only certified peels") {
  // On random spheres peeling mostly stops early (their long chords cross
  // themselves).  Where it reaches the cube its layers were not checked, so
  // arrange_surfaces certifies and falls back otherwise (before peeling kept
  // every vertex in three quads, most of them failed there).
  std::size_t reached = 0, kept = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(20, seed));
    if (!hexability_problems(s).empty()) continue;
    const Layer_peeling p = peel_layers(s);
    std::size_t hexes = p.reached_cube() ? 1 : 0;
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
      hexes += p.layers[i].hexes;
      CHECK(p.layers[i].quads == (i == 0 ? s.quad_count() : p.layers[i - 1].quads - p.layers[i - 1].chord_length));
      CHECK(p.layers[i].hexes >= 1);
    }
    CHECK(p.hexes.size() == hexes);
    if (!p.reached_cube()) continue;
    ++reached;
    Arrangement_options peel_only;
    peel_only.eliminate = false;
    const Arrangement_result r = arrange_surfaces(s, peel_only);
    CHECK(r.ok() == certified_on(s, p.hexes, p.vertex_count));
    if (r.ok()) {
      ++kept;
      CHECK(r.hexes == p.hexes);
    }
  }
  // Some reach the cube, and on these the layers all certify.
  CHECK(reached >= 1);
  CHECK(kept == reached);
}

TEST_CASE("auto meshes a box of more quads than the elimination takes by peeling, as its exact grid") {
  const Quad_surface s = box_boundary(20, 20, 20);
  REQUIRE(s.quad_count() == 2400);
  Mesh_options o;
  o.place_vertices = false;
  // Its stages come as progress lines to the caller (the library prints nothing).
  std::vector<std::string> lines;
  o.progress = [&lines](const std::string& line) { lines.push_back(line); };
  REQUIRE(s.quad_count() > o.automatic_arrangement_max_quads);
  const Mesh_result r = mesh_surface(s, o);
  CHECK(std::find(lines.begin(), lines.end(), "box: arrangement (peeling)") != lines.end());
  CHECK(r.strategy == "arrangement");
  CHECK(r.mesh.hex_count() == 8000);
  CHECK(r.certificate.valid());
  CHECK(r.insertions.size() == 57);
  CHECK(std::all_of(r.insertions.begin(), r.insertions.end(),
                    [](const Surface_insertion& i) { return i.kind == Surface_insertion::Kind::peel; }));
}

TEST_CASE("auto peels what it can off a gmsh surface and constructs only the core left") {
  // box_q100 (124 quads): two simple chords of 18 quads each come off as
  // layers; the two long chords (3 and 53 self-intersections) are left.
  // Untangling then closes lenses of the long chords (test_untangling.cpp),
  // and the construction meshes the core inside that shell.  The
  // elimination is left out (its clock would make the path depend on the
  // machine), and so is the quad reduction (test_quad_reduction.cpp), which
  // would leave a core the search meshes.
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus("gmsh/box_q100.txt")));
  const Layer_peeling p = peel_layers(s);
  CHECK_FALSE(p.reached_cube());
  REQUIRE(p.layers.size() == 2);
  CHECK(p.left.quads.size() == 88);
  Mesh_options o;
  o.place_vertices = false;
  o.automatic_arrangement_max_quads = 0;
  o.reduce_quads = false;
  const Mesh_result r = mesh_surface(s, o);
  CHECK(r.certificate.valid());
  CHECK(r.strategy == "construct");
  CHECK(source_of(r) == "shell and construct");
  // Innermost first: the construction of the core (more than the search's
  // 30 quads), the untangling, the two layers.  The core's mesh is tried
  // without a pillow between it and the flips first, and fits here.
  REQUIRE(r.insertions.size() >= 4);
  const Surface_insertion& core = r.insertions.front();
  CHECK(core.kind == Surface_insertion::Kind::construct);
  CHECK(r.insertions[1].kind == Surface_insertion::Kind::untangle);
  CHECK(r.insertions.back().kind == Surface_insertion::Kind::peel);
  CHECK(std::none_of(r.insertions.begin(), r.insertions.end(),
                     [](const Surface_insertion& i) { return i.kind == Surface_insertion::Kind::pillow; }));
  CHECK(core.quads > o.dead_end_search_max_quads);
  std::size_t peeled = 0;
  for (const Surface_insertion& i : r.insertions)
    if (i.kind == Surface_insertion::Kind::peel) peeled += i.layer_hexes;
  CHECK(peeled == p.hexes.size());
  // The core is smaller than the 88 quads peeling leaves; its fitted
  // construction has at most 65 hexes a quad, and the whole is the shell
  // and that.
  CHECK(core.quads < 88);
  CHECK(r.mesh.hex_count() == peeled + r.insertions[1].layer_hexes + core.layer_hexes);
  CHECK(core.layer_hexes <= 65 * core.quads);
  CHECK(r.mesh.hex_count() < 80 * s.quad_count());
}
