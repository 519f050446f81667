// auto's core: the elimination of the arrangement goes on where peeling and
// untangling stopped, down to dead ends that a local mesher fills (the
// search on small hexable surfaces, else the construction).  The clocks of
// the elimination and its recovery are set out of reach, so that the path
// depends on node budgets only, as on every machine.
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/random_surface.hpp"

#include <algorithm>
#include <cstddef>

using namespace hexcomb;

namespace {

Mesh_options unclocked() {
  Mesh_options o;
  o.place_vertices = false;
  o.automatic_arrangement_seconds = 1e6;
  o.arrangement.time_limit_seconds = 1e6;
  return o;
}

const Surface_insertion* find_kind(const Mesh_result& r, Surface_insertion::Kind kind) {
  const auto it = std::find_if(r.insertions.begin(), r.insertions.end(),
                               [&](const Surface_insertion& i) { return i.kind == kind; });
  return it == r.insertions.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("the elimination shrinks box_q100's core before the construction meshes what is left") {
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus("gmsh/box_q100.txt")));
  // Without the quad reduction (test_quad_reduction.cpp), which leaves a
  // core the search meshes and so no elimination.
  Mesh_options o = unclocked();
  o.reduce_quads = false;
  const Mesh_result r = mesh_surface(s, o);
  CHECK(r.certificate.valid());
  CHECK(r.strategy == "construct");
  CHECK(source_of(r) == "shell, arrangement and construct");
  // Innermost first: the dead end's construction, the elimination's layers,
  // then the pillow on the core the shell left: tried without it first,
  // this mesh of the core fits the shell only inside it.
  REQUIRE(r.insertions.size() >= 3);
  const Surface_insertion& dead_end = r.insertions.front();
  CHECK(dead_end.kind == Surface_insertion::Kind::construct);
  const Surface_insertion* pillow = find_kind(r, Surface_insertion::Kind::pillow);
  REQUIRE(pillow != nullptr);
  REQUIRE(find_kind(r, Surface_insertion::Kind::layer) != nullptr);
  // The dead end has fewer quads than the core, and its construction (at
  // most 80 hexes a quad) is most of the mesh.
  CHECK(dead_end.quads < pillow->quads);
  CHECK(dead_end.layer_hexes <= 80 * dead_end.quads);
  CHECK(r.mesh.hex_count() > dead_end.layer_hexes);
  // Fewer hexes than constructing the core itself, shell and all.
  std::size_t shell = 0;
  for (const Surface_insertion& i : r.insertions)
    if (i.kind == Surface_insertion::Kind::peel || i.kind == Surface_insertion::Kind::untangle ||
        i.kind == Surface_insertion::Kind::pillow)
      shell += i.layer_hexes;
  CHECK(r.mesh.hex_count() < shell + 64 * pillow->quads);
}

TEST_CASE("the search meshes small cores left inside a shell, and the output says it") {
  // Random 40-quad spheres are past the search's 20 quads in auto, and most
  // keep self-crossing chords: their cores inside the shell have 20 to 30
  // quads, which the search meshes within its node budget.
  const Mesh_options o = unclocked();
  std::size_t searched = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(40, seed));
    const Mesh_result r = mesh_surface(s, o);
    CHECK(r.certificate.valid());
    const Surface_insertion* search = find_kind(r, Surface_insertion::Kind::search);
    if (search == nullptr) continue;
    ++searched;
    CHECK(search->quads <= o.dead_end_search_max_quads);
    CHECK(search->stored_hexes <= search->layer_hexes);
    CHECK(r.strategy == "arrangement");
    // A part from the grown database is named.
    CHECK((source_of(r).find("grown database") != std::string::npos) == (search->stored_hexes > 0));
    CHECK(r.mesh.hex_count() < 200);
  }
  CHECK(searched >= 2);
}

TEST_CASE("where the shell's own hexes stop flips or layers, they go on over a pillow, for fewer hexes") {
  // Untangling checks every flip against the hexes the shell has on the
  // surface it leaves (its own earlier flips, peeled layers), and peeling's
  // layers must fit them too; on a pillow (one hex per quad, on a copy of
  // the surface) what comes next meets only the pillow's hexes.
  // cylinder_q100's flips go on over a pillow, box_blossom_q100's layers.
  using Kind = Surface_insertion::Kind;
  struct Case {
    std::string name;
    Kind kind;
  };
  for (const Case& c :
       {Case{"gmsh/cylinder_q100.txt", Kind::untangle}, Case{"gmsh/box_blossom_q100.txt", Kind::peel}}) {
    const std::string& name = c.name;
    const Kind kind = c.kind;
    CAPTURE(name);
    const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus(name)));
    // No elimination on the core: its clock would make the path depend
    // on the machine, and the shell is what is under test.
    Mesh_options o;
    o.place_vertices = false;
    o.automatic_arrangement_max_quads = 0;
    const Mesh_result with = mesh_surface(s, o);
    o.shell_pillows = false;
    const Mesh_result without = mesh_surface(s, o);
    CHECK(with.certificate.valid());
    CHECK(without.certificate.valid());
    CHECK(with.mesh.hex_count() < without.mesh.hex_count());
    // Innermost first: a pillow with a stage of this kind laid on its copy
    // just inside it (on as many quads) and flips outside it.
    const auto pillows_under = [](const Mesh_result& r, Kind k) {
      std::size_t n = 0;
      const auto& in = r.insertions;
      for (std::size_t i = 1; i < in.size(); ++i)
        if (in[i].kind == Kind::pillow && in[i - 1].kind == k && in[i - 1].quads == in[i].quads &&
            std::any_of(in.begin() + static_cast<std::ptrdiff_t>(i), in.end(),
                        [](const Surface_insertion& x) { return x.kind == Kind::untangle; }))
          ++n;
      return n;
    };
    CHECK(pillows_under(with, kind) >= 1);
    CHECK(pillows_under(without, Kind::untangle) + pillows_under(without, Kind::peel) == 0);
  }
}
