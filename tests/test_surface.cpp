// Quad surfaces: the 2-G-map, validation with precise reasons, and the
// hexability verdicts on the external corpus (plantri, named, gmsh).
#include "corpus_path.hpp"
#include "handle_checks.hpp"

#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/surface/surface_summary.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numeric>
#include <set>
#include <type_traits>

using namespace hexcomb;
using test::corpus;

namespace {

Surface_rule failure_of(const std::string& file) {
  try {
    Quad_surface::from_soup(io::read_surface(corpus(file)));
  } catch (const Surface_error& e) {
    return e.problem().rule;
  }
  FAIL("no Surface_error for " << file);
  return Surface_rule::parse;
}

std::string message_of(const std::string& file) {
  try {
    Quad_surface::from_soup(io::read_surface(corpus(file)));
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// 3-connectivity by definition: removing any one or two vertices leaves the
// graph connected (for graphs with more than 3 vertices).
bool brute_force_three_connected(const Quad_surface& s) {
  const std::size_t n = s.vertex_count();
  Vertex_map<std::vector<Vertex_id>> adj(n);
  for (const Quad& q : s.quads())
    for (int i = 0; i < 4; ++i) {
      adj[q[i]].push_back(q[(i + 1) % 4]);
      adj[q[(i + 1) % 4]].push_back(q[i]);
    }
  auto connected_without = [&](Vertex_id a, Vertex_id b) {
    Vertex_map<char> seen(n, 0);
    seen[a] = seen[b] = 1;
    Vertex_id start{0};
    while (seen[start]) start = shifted(start, 1);
    std::vector<Vertex_id> stack{start};
    seen[start] = 1;
    std::size_t count = 1;
    while (!stack.empty()) {
      const Vertex_id v = stack.back();
      stack.pop_back();
      for (Vertex_id w : adj[v])
        if (!seen[w]) seen[w] = 1, ++count, stack.push_back(w);
    }
    return count == n - (a == b ? 1 : 2);
  };
  for (Vertex_id a : vertices(n))
    for (Vertex_id b : Handle_range<Vertex_id>(a, vertex_at(n)))
      if (!connected_without(a, b)) return false;
  return true;
}

}  // namespace

TEST_CASE("a vertex id is a handle of its own: no integer or dart passes for one") {
  static_assert(test::is_own_handle<Vertex_id, Vertex_map<int>>);
  // Vertex ids and darts are two kinds: neither converts to the other, nor
  // indexes the other's maps.
  static_assert(!std::is_convertible_v<Dart, Vertex_id> && !std::is_convertible_v<Vertex_id, Dart> &&
                !std::is_constructible_v<Vertex_id, Dart>);
  static_assert(!test::indexable_by<Vertex_map<int>, Dart> && !test::indexable_by<Dart_map<int>, Vertex_id>);
  static_assert(sizeof(Quad) == 16);  // four ids, as four integers were
  // The largest id is the "no vertex" sentinel, as the integer's max() was.
  static_assert(std::numeric_limits<Vertex_id>::max() == no_vertex && std::numeric_limits<Vertex_id>::min() == Vertex_id{0});

  CHECK(vertex_at(12).index() == 12);
  CHECK(shifted(Vertex_id{5}, 3) == Vertex_id{8});
  CHECK(undirected_key(Vertex_id{2}, Vertex_id{9}) == undirected_key(Vertex_id{9}, Vertex_id{2}));
  CHECK(directed_key(Vertex_id{2}, Vertex_id{9}) != directed_key(Vertex_id{9}, Vertex_id{2}));
  CHECK(make_quad({0, 3, 2, 1})[1] == Vertex_id{3});
  const Vertex_map<int> degree{3, 4, 5};
  CHECK(degree.contains(Vertex_id{2}));
  CHECK_FALSE(degree.contains(Vertex_id{3}));
  std::vector<Vertex_id> keys(degree.keys().begin(), degree.keys().end());
  CHECK(keys == std::vector<Vertex_id>{Vertex_id{0}, Vertex_id{1}, Vertex_id{2}});
  CHECK(identity_map<Vertex_id>(3)[Vertex_id{2}] == Vertex_id{2});
  // A surface hands out its vertices as ids, and a message prints one as its number.
  const Quad_surface cube = Quad_surface::from_soup(io::read_surface(test::corpus("named/cube.txt")));
  std::size_t count = 0;
  for (Vertex_id v : cube.vertices()) count += cube.degree(v) == 3;
  CHECK(count == 8);
  CHECK(fmt::format("vertex {}", Vertex_id{7}) == "vertex 7");
}

TEST_CASE("a quad index is a handle of its own: no integer, vertex id, hex or dart passes for one") {
  static_assert(test::is_own_handle<Quad_index, Quad_map<int>>);
  static_assert(!std::is_constructible_v<Quad_index, Vertex_id> && !std::is_constructible_v<Quad_index, Dart> &&
                !std::is_convertible_v<Quad_index, Vertex_id> && !std::is_convertible_v<Quad_index, Dart>);
  static_assert(!test::indexable_by<Quad_map<int>, Vertex_id> && !test::indexable_by<Quad_map<int>, Dart> &&
                !test::indexable_by<Vertex_map<int>, Quad_index>);
  static_assert(std::numeric_limits<Quad_index>::max() == no_quad);

  // A surface hands out its quads as indices; darts lead back to them, and
  // the quads around a vertex are indices too.
  const Quad_surface cube = Quad_surface::from_soup(io::read_surface(test::corpus("named/cube.txt")));
  CHECK(cube.quad_indices().size() == 6);
  for (Quad_index q : cube.quad_indices())
    for (int k = 0; k < 8; ++k) CHECK(Quad_surface::quad_of(Quad_surface::dart(q, k)) == q);
  for (Quad_index q : cube.quads_around(Vertex_id{0})) CHECK(cube.quads().contains(q));
  CHECK(cube.quads_around(Vertex_id{0}).size() == 3);
  CHECK_FALSE(cube.quads().contains(quad_at(6)));
  // A message names a quad by its number.
  CHECK(fmt::format("quad {}", quad_at(5)) == "quad 5");
}

TEST_CASE("the cube as a 2-G-map: 48 darts, V=8 E=12 F=6, chi=2") {
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(corpus("named/cube.txt")));
  const auto& g = s.map();
  CHECK(g.number_of_darts() == 48);
  CHECK(g.is_valid());
  CHECK(g.number_of_cells(0) == 8);
  CHECK(g.number_of_cells(1) == 12);
  CHECK(g.number_of_cells(2) == 6);
  CHECK(s.euler_characteristic() == 2);
  CHECK(g.is_orientable());
  for (Dart d : g.darts()) {
    CHECK_FALSE(g.is_free(d, 2));
    CHECK(s.vertex(g.alpha(d, 1)) == s.vertex(d));   // alpha_1 keeps the vertex
    CHECK(s.vertex(g.alpha(d, 2)) == s.vertex(d));   // alpha_2 keeps the vertex
    CHECK(s.vertex(g.alpha(d, 0)) != s.vertex(d));   // alpha_0 changes it
  }
  for (Vertex_id v : vertices(8)) CHECK(s.quads_around(v).size() == 3);
}

TEST_CASE("Schneiders' pyramid: 18 vertices, 32 edges, 16 quads, degrees 8x3 + 10x4, hexable") {
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(corpus("named/schneiders_pyramid.txt")));
  const Surface_summary sum = summarize(s);
  CHECK(sum.vertices == 18);
  CHECK(sum.edges == 32);
  CHECK(sum.quads == 16);
  CHECK(sum.degree_histogram.at(3) == 8);
  CHECK(sum.degree_histogram.at(4) == 10);
  CHECK(sum.three_connected == true);
  CHECK(sum.hexable());
  // OBJ and corpus text describe the same mesh with the same vertex order.
  const Quad_soup obj = io::read_surface(corpus("named/schneiders_pyramid.obj"));
  CHECK(obj.quads == s.quads());
  CHECK(obj.points.size() == 18);
}

TEST_CASE("every malformed surface is rejected with its own rule") {
  CHECK(failure_of("invalid/index_out_of_range.txt") == Surface_rule::index_out_of_range);
  CHECK(failure_of("invalid/repeated_vertex.txt") == Surface_rule::repeated_vertex);
  CHECK(failure_of("invalid/duplicated_quad.txt") == Surface_rule::duplicated_quad);
  CHECK(failure_of("invalid/non_manifold_edge.txt") == Surface_rule::non_manifold_edge);
  CHECK(failure_of("invalid/open_boundary.txt") == Surface_rule::open_boundary);
  CHECK(failure_of("invalid/inconsistent_orientation.txt") == Surface_rule::inconsistent_orientation);
  CHECK(failure_of("invalid/non_orientable.txt") == Surface_rule::non_orientable);
  CHECK(failure_of("invalid/non_manifold_vertex.txt") == Surface_rule::non_manifold_vertex);
  CHECK(failure_of("invalid/several_components.txt") == Surface_rule::several_components);
  CHECK(failure_of("invalid/unused_vertex.txt") == Surface_rule::unused_vertex);
  // A header announcing more vertices than the quads can use is refused
  // before anything is sized by it.
  CHECK(failure_of("invalid/announced_vertex_count.txt") == Surface_rule::unused_vertex);
  CHECK(message_of("invalid/announced_vertex_count.txt").find("4777777777773 vertices announced") != std::string::npos);
  // Messages name the file, the line of the offending quad and the rule.
  CHECK(message_of("invalid/index_out_of_range.txt").find("index_out_of_range.txt:7: index out of range") !=
        std::string::npos);
  CHECK(message_of("invalid/non_manifold_edge.txt").find("edge (0,1) is in 4 quads") != std::string::npos);
  CHECK(message_of("invalid/inconsistent_orientation.txt").find("in the same direction") != std::string::npos);
}

TEST_CASE("parse errors name file, line and rule") {
  auto parse_error = [](const std::string& file) -> std::string {
    try {
      io::read_surface(corpus(file));
    } catch (const io::Input_error& e) {
      return std::to_string(e.line()) + " " + e.rule();
    }
    return "none";
  };
  CHECK(parse_error("invalid/not_a_quad.txt") == "7 not a quad");
  CHECK(parse_error("invalid/parse_error.txt") == "5 expected an integer");
  CHECK(parse_error("invalid/wrong_quad_count.txt") == "7 wrong quad count");
  CHECK(parse_error("invalid/empty.txt") == "0 empty");
  CHECK(parse_error("invalid/no_such_file.txt") == "0 cannot open");
}

TEST_CASE("corpus verdicts: q3c even -> hexable, odd -> odd, md3not3c and md2 -> not 3-connected") {
  std::size_t hexable = 0, odd = 0, not3c = 0;
  for (int f = 4; f <= 14; ++f) {
    const auto name = [&](const char* cls) { return corpus(std::string("quadrangulations/") + cls + "_F" + (f < 10 ? "0" : "") + std::to_string(f) + ".txt"); };
    for (const Quad_soup& soup : io::read_surfaces(name("q3c"))) {
      const auto problems = hexability_problems(Quad_surface::from_soup(soup));
      if (f % 2 == 0) {
        CHECK(problems.empty());
        hexable += problems.empty();
      } else {
        REQUIRE(problems.size() == 1);
        CHECK(problems[0].rule == Surface_rule::odd);
        ++odd;
      }
    }
    for (const char* cls : {"md3not3c", "md2"}) {
      if (std::string(cls) == "md2" && f > 9) continue;  // larger md2 files are only in the external corpus
      for (const Quad_soup& soup : io::read_surfaces(name(cls))) {
        const Quad_surface s = Quad_surface::from_soup(soup);
        const auto problems = hexability_problems(s);
        const bool has = std::any_of(problems.begin(), problems.end(),
                                     [](const Surface_problem& p) { return p.rule == Surface_rule::not_three_connected; });
        CHECK(has);
        not3c += has;
        CHECK((f % 2 == 1) == std::any_of(problems.begin(), problems.end(),
                                          [](const Surface_problem& p) { return p.rule == Surface_rule::odd; }));
      }
    }
  }
  // plantri counts (corpus README): even q3c 1+1+3+11+58, odd q3c 1+3+18.
  CHECK(hexable == 74);
  CHECK(odd == 22);
  CHECK(not3c == 8 + 2 + 3 + 8 + 18 + 61 + 197);
}

TEST_CASE("the quad-diagonal test agrees with brute-force 3-connectivity") {
  std::size_t checked = 0;
  for (const char* file : {"quadrangulations/q3c_F10.txt", "quadrangulations/q3c_F11.txt", "quadrangulations/md3not3c_F12.txt",
                           "quadrangulations/md3not3c_F14.txt", "quadrangulations/md2_F08.txt", "quadrangulations/md2_F09.txt",
                           "named/smallest_mindeg3_not3conn_F12.txt", "named/pillow_F2.txt"}) {
    for (const Quad_soup& soup : io::read_surfaces(corpus(file))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      const bool min3 = *std::min_element(s.degrees().begin(), s.degrees().end()) >= 3;
      CHECK_MESSAGE((is_three_connected(s) && min3) == brute_force_three_connected(s), soup.name);
      ++checked;
    }
  }
  CHECK(checked > 250);
}

TEST_CASE("named meshes: the expected verdict for each") {
  struct Case {
    const char* file;
    bool hexable;
    Surface_rule first;
  };
  const Case cases[] = {
      {"named/cube.txt", true, {}},
      {"named/cube_2x2x2.txt", true, {}},
      {"named/cube_3x3x3.txt", true, {}},
      {"named/tetragonal_trapezohedron.txt", true, {}},
      {"named/schneiders_pyramid.txt", true, {}},
      {"named/cube_split_face_odd7.txt", false, Surface_rule::odd},
      {"named/k23_beachball_odd3.txt", false, Surface_rule::odd},
      {"named/k25_beachball_odd5.txt", false, Surface_rule::odd},
      {"named/smallest_odd_3conn_F09.txt", false, Surface_rule::odd},
      {"named/k24_beachball.txt", false, Surface_rule::not_three_connected},
      {"named/pillow_F2.txt", false, Surface_rule::not_three_connected},
      {"named/smallest_mindeg3_not3conn_F12.txt", false, Surface_rule::not_three_connected},
  };
  for (const Case& c : cases) {
    const auto problems = hexability_problems(Quad_surface::from_soup(io::read_surface(corpus(c.file))));
    CHECK_MESSAGE(problems.empty() == c.hexable, c.file);
    if (!c.hexable && !problems.empty()) CHECK_MESSAGE(problems.front().rule == c.first, c.file);
  }
  const auto diag = hexability_problems(
      Quad_surface::from_soup(io::read_surface(corpus("named/smallest_mindeg3_not3conn_F12.txt"))));
  REQUIRE(!diag.empty());
  CHECK(diag[0].detail.find("share opposite corners 1 and 2") != std::string::npos);
}

TEST_CASE("gmsh meshes: even balls are hexable, the torus is genus 1, odd Blossom meshes are odd") {
  for (const auto& entry : std::filesystem::directory_iterator(corpus("gmsh"))) {
    if (entry.path().extension() != ".txt") continue;
    const std::string stem = entry.path().stem().string();
    const Quad_surface s = Quad_surface::from_soup(io::read_surface(entry.path().string()));
    const auto problems = hexability_problems(s);
    if (stem.rfind("torus", 0) == 0) {
      REQUIRE(!problems.empty());
      CHECK(problems[0].rule == Surface_rule::not_a_sphere);
      CHECK(problems[0].message().find("not a sphere (genus 1)") == 0);
    } else if (s.quad_count() % 2 == 1) {
      REQUIRE(problems.size() == 1);
      CHECK(problems[0].rule == Surface_rule::odd);
    } else {
      CHECK_MESSAGE(problems.empty(), stem);
    }
  }
}

TEST_CASE("the OBJ files of the gmsh meshes match their corpus text, with coordinates") {
  for (const char* stem : {"sphere_q100", "box_q100", "cylinder_q100", "lshape_q100", "torus_q100"}) {
    const Quad_soup obj = io::read_surface(corpus(std::string("gmsh/") + stem + ".obj"));
    const Quad_soup txt = io::read_surface(corpus(std::string("gmsh/") + stem + ".txt"));
    CHECK(obj.quads == txt.quads);
    CHECK(obj.points.size() == txt.vertex_count);
  }
}
