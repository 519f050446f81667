// Quad reduction: short sequences of hexes glued onto a surface that take
// quads off it.  What it reports is what the surfaces have, the surface it
// leaves is a hexable sphere, its hexes with a mesh of that surface are a
// certified mesh of the input, and in auto it leaves cores the search
// meshes where the shell alone left them to the construction.
#include <doctest/doctest.h>

#include "corpus_path.hpp"
#include "glued_stage_mesh.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "strategy/quad_reduction.hpp"
#include "strategy/untangling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

using namespace hexcomb;

namespace {

void check_reduction(const Quad_soup& input, const Reduction_options& options, const Quad_reduction& r) {
  CHECK(r.quads_before == input.quads.size());
  CHECK(r.quads_after < r.quads_before);
  // Every hex changes the face count by an even number, and a cap, the
  // most a hex takes off, takes four.
  CHECK((r.quads_before - r.quads_after) % 2 == 0);
  CHECK(4 * r.hexes.size() >= r.quads_before - r.quads_after);
  // Each applied sequence takes two quads off or more, and has at most
  // depth hexes.
  CHECK(r.sequences >= 1);
  CHECK(2 * r.sequences <= r.quads_before - r.quads_after);
  CHECK(r.hexes.size() <= static_cast<std::size_t>(options.depth) * r.sequences);
  CHECK(hexability_problems(Quad_surface::from_soup(r.left)).empty());
}

// A stage on the surface a first stage leaves, on the first's numbering:
// the two as one stage of the input.
Glued_stage composed(const Glued_stage& first, const Glued_stage& second) {
  const std::size_t n = first.left.vertex_count;
  const auto id = [&](Vertex_id v) {
    return v.index() < n ? first.left_ids[v] : vertex_at(first.vertex_count + (v.index() - n));
  };
  Glued_stage out = first;
  for (Hex h : second.hexes) {
    for (Vertex_id& v : h) v = id(v);
    out.hexes.push_back(h);
  }
  out.vertex_count = first.vertex_count + (second.vertex_count - n);
  out.left = second.left;
  out.left_ids.clear();
  for (Vertex_id v : second.left_ids) out.left_ids.push_back(id(v));
  return out;
}

}  // namespace

TEST_CASE("quad reduction takes quads off gmsh surfaces and random spheres, and what it leaves meshes") {
  std::vector<Quad_soup> inputs;
  for (const char* name : {"box_q100", "lshape_blossom_q100"})
    inputs.push_back(io::read_surface(test::corpus(std::string("gmsh/") + name + ".txt")));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) inputs.push_back(random_quad_sphere(100, seed));
  for (const Quad_soup& input : inputs) {
    CAPTURE(input.name);
    const Reduction_options options;
    const Quad_reduction r = reduce_quads(input, {}, options);
    check_reduction(input, options, r);
    CHECK(test::stage_and_constructed(input, r).valid());
  }
}

TEST_CASE(
    "quad reduction after untangling: checked against the flips' hexes, it takes more quads off, and all certifies") {
  // Untangling stops where no lens shrinks: on cylinder_q100 with quads
  // left that sequences of a few hexes take off.  The flips' hexes are
  // placed hexes for the reduction, on the surface's ids.
  const Quad_soup input = io::read_surface(test::corpus("gmsh/cylinder_q100.txt"));
  const Untangling u = untangle_chords(input);
  REQUIRE(u.left.quads.size() < input.quads.size());
  Vertex_map<Vertex_id> local(u.vertex_count, no_vertex);
  for (Vertex_id v : u.left_ids.keys()) local[u.left_ids[v]] = v;
  auto next = static_cast<std::uint32_t>(u.left.vertex_count);
  std::vector<Hex> placed;
  for (Hex h : u.hexes) {
    if (std::none_of(h.begin(), h.end(), [&](Vertex_id v) { return local[v] != no_vertex; })) continue;
    for (Vertex_id& v : h) {
      if (local[v] == no_vertex) local[v] = vertex_at(next++);
      v = local[v];
    }
    placed.push_back(h);
  }
  const Reduction_options options;
  const Quad_reduction r = reduce_quads(u.left, placed, options);
  check_reduction(u.left, options, r);
  // The flips, the reduction's hexes on their ids, a pillow and the
  // construction: a certified mesh of the input.
  CHECK(test::stage_and_constructed(input, composed(u, r)).valid());
  // Untangling leaves 84 quads; the reduction's sequences of up to four
  // hexes take 38 of them off.
  CHECK(u.left.quads.size() == 84);
  CHECK(r.quads_after == 46);
}

TEST_CASE("auto takes quads off the core inside the shell, and the search meshes what is left") {
  // Without the reduction cylinder_q100's core (40-odd quads) goes to the
  // construction; with it, the core left is small enough for the search.
  // The elimination is left out (its clock would make the path depend on
  // the machine).
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus("gmsh/cylinder_q100.txt")));
  Mesh_options o;
  o.place_vertices = false;
  o.automatic_arrangement_max_quads = 0;
  const Mesh_result with = mesh_surface(s, o);
  o.reduce_quads = false;
  const Mesh_result without = mesh_surface(s, o);
  CHECK(with.certificate.valid());
  CHECK(without.certificate.valid());
  using Kind = Surface_insertion::Kind;
  REQUIRE_FALSE(with.insertions.empty());
  CHECK(with.insertions.front().kind == Kind::search);
  CHECK(with.insertions.front().quads <= o.dead_end_search_max_quads);
  CHECK(std::any_of(with.insertions.begin(), with.insertions.end(),
                    [](const Surface_insertion& i) { return i.kind == Kind::reduce; }));
  CHECK(source_of(with) == "shell, search and grown database");
  CHECK(without.insertions.front().kind == Kind::construct);
  // The bound for F quads, 4 (F/6)^1.5 + 4 F (1,453 here), met with
  // the reduction and not without.
  const double f = static_cast<double>(s.quad_count());
  const double bound = 4 * std::pow(f / 6, 1.5) + 4 * f;
  CHECK(static_cast<double>(with.mesh.hex_count()) < bound);
  CHECK(static_cast<double>(without.mesh.hex_count()) > bound);
}

TEST_CASE("a random sphere whose longest chord crosses itself 50 times and more gets no construction") {
  // The case for real surfaces: a few hundred quads, one chord of
  // at least 50 self-crossings.  Peeling, untangling and the reduction
  // leave a core the search meshes; nothing of the mesh is constructed, so
  // auto names it an arrangement (of the shell's surfaces).
  const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(200, 3));
  const Chords c(s);
  std::size_t most = 0;
  for (std::size_t k = 0; k < c.size(); ++k) most = std::max(most, c.self_intersections(k).size());
  CHECK(most >= 50);
  Mesh_options o;
  o.place_vertices = false;
  o.automatic_arrangement_max_quads = 0;
  const Mesh_result r = mesh_surface(s, o);
  CHECK(r.certificate.valid());
  CHECK(r.strategy == "arrangement");
  CHECK(std::none_of(r.insertions.begin(), r.insertions.end(),
                     [](const Surface_insertion& i) { return i.kind == Surface_insertion::Kind::construct; }));
  REQUIRE_FALSE(r.insertions.empty());
  CHECK(r.insertions.front().kind == Surface_insertion::Kind::search);
}
