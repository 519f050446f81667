// Chords (dual cycles), window orders and self-intersecting point types:
// the facts of Suzuki, Takahashi & Shepherd §2-3 on the corpus.
#include "corpus_path.hpp"
#include "window_sweep.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/point_type.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/surface/window.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <set>

using namespace hexcomb;
using hexcomb::test::corpus;

namespace {

Quad_surface load(const std::string& relative) { return Quad_surface::from_soup(io::read_surface(corpus(relative))); }

std::vector<std::size_t> sorted_lengths(const Chords& chords) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < chords.size(); ++c) out.push_back(chords.length(c));
  std::sort(out.begin(), out.end());
  return out;
}

// The chord's dart sequence is a closed walk of the map: across, then alpha_2.
void check_chord_walks(const Quad_surface& s, const Chords& chords) {
  std::size_t total = 0;
  for (std::size_t c = 0; c < chords.size(); ++c) {
    const auto d = chords.darts(c);
    total += d.size();
    for (std::size_t k = 0; k < d.size(); ++k) {
      REQUIRE(s.map().alpha(s.across(d[k]), 2) == d[(k + 1) % d.size()]);
      const Chord_step at = chords.at_segment(Chords::segment(chords.quad(c, k), chords.entry_side(c, k)));
      REQUIRE(at.chord == c);
      REQUIRE(at.step == k);
    }
  }
  // Every segment of every quad is crossed once: the lengths sum to 2F.
  CHECK(total == 2 * s.quad_count());
}

}  // namespace

TEST_CASE("the cube has 3 chords of length 4, none self-intersecting, each pair crossing twice") {
  const Quad_surface s = load("named/cube.txt");
  const Chords chords(s);
  check_chord_walks(s, chords);
  REQUIRE(chords.size() == 3);
  for (std::size_t c = 0; c < 3; ++c) {
    CHECK(chords.length(c) == 4);
    CHECK(chords.self_intersections(c).empty());
  }
  const auto pairs = chords.pairwise_crossings();
  REQUIRE(pairs.size() == 3);
  for (const auto& p : pairs) CHECK(p.quads.size() == 2);
  CHECK(chords.crossings(0, 1).size() == 2);
}

TEST_CASE("Schneiders' pyramid has chords of lengths 24 and 8, with 8 and 0 self-intersections, crossing in 8 quads") {
  const Quad_surface s = load("named/schneiders_pyramid.txt");
  const Chords chords(s);
  check_chord_walks(s, chords);
  REQUIRE(chords.size() == 2);
  const std::size_t big = chords.length(0) == 24 ? 0 : 1, small = 1 - big;
  CHECK(chords.length(big) == 24);
  CHECK(chords.length(small) == 8);
  CHECK(chords.self_intersections(big).size() == 8);
  CHECK(chords.self_intersections(small).empty());
  CHECK(chords.crossings(0, 1).size() == 8);
  const auto pairs = chords.pairwise_crossings();
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].quads == chords.crossings(0, 1));
}

TEST_CASE("the octagonal spindle has a single chord of length 16 with 8 self-intersections") {
  const Quad_surface s = load("named/tetragonal_trapezohedron.txt");
  const Chords chords(s);
  check_chord_walks(s, chords);
  REQUIRE(chords.size() == 1);
  CHECK(chords.length(0) == 16);
  CHECK(chords.self_intersections(0).size() == 8);
  CHECK(chords.pairwise_crossings().empty());
}

TEST_CASE("the k x k x k cube surfaces have 3k chords of length 4k") {
  for (int k : {2, 3}) {
    const Quad_surface s = load(fmt::format("named/cube_{0}x{0}x{0}.txt", k));
    const Chords chords(s);
    check_chord_walks(s, chords);
    CHECK(chords.size() == static_cast<std::size_t>(3 * k));
    CHECK(sorted_lengths(chords) == std::vector<std::size_t>(static_cast<std::size_t>(3 * k), static_cast<std::size_t>(4 * k)));
  }
}

TEST_CASE("on every surface the chord lengths sum to twice the number of quads") {
  std::size_t surfaces = 0;
  for (const char* file : {"quadrangulations/q3c_F12.txt", "quadrangulations/q3c_F13.txt", "quadrangulations/md2_F08.txt",
                           "named/k24_beachball.txt", "gmsh/torus_q100.txt", "gmsh/sphere_q1k.txt"})
    for (const Quad_soup& soup : io::read_surfaces(corpus(file))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      const Chords chords(s);
      check_chord_walks(s, chords);
      // Self-intersections and pairwise crossings together are the quads, once each.
      std::size_t meetings = 0;
      for (std::size_t c = 0; c < chords.size(); ++c) meetings += chords.self_intersections(c).size();
      for (const auto& p : chords.pairwise_crossings()) meetings += p.quads.size();
      CHECK(meetings == s.quad_count());
      // On a sphere two closed curves cross an even number of times, so the
      // self-intersections have the parity of F (the paper's §2.2 remark:
      // an even count of quads needs an even count of self-intersections).
      if (s.euler_characteristic() == 2) {
        std::size_t self = 0;
        for (std::size_t c = 0; c < chords.size(); ++c) self += chords.self_intersections(c).size();
        CHECK(self % 2 == s.quad_count() % 2);
        for (const auto& p : chords.pairwise_crossings()) CHECK(p.quads.size() % 2 == 0);
      }
      ++surfaces;
    }
  CHECK(surfaces > 30);
}

namespace {

// Orders at the corners along each chord agree with a breadth-first search of
// the vertex graph, infinity has order 0, and every self-intersection has the
// (i, i+1, i+2, i+1) pattern, the same at both visits.
void check_window(const Quad_surface& s, const Chords& chords, const Window_orders& w) {
  for (std::size_t c = 0; c < chords.size(); ++c) {
    const Vertex_map<int> region = w.region_orders(s, chords, c);
    CHECK(region[w.infinity_vertex()] == 0);
    for (std::size_t k = 0; k < chords.length(c); ++k) {
      const Quad& quad = s.quads()[chords.quad(c, k)];
      const auto& o = w.corner_orders(c, k);
      for (std::size_t i = 0; i < 4; ++i) REQUIRE(o[i] == region[quad[i]]);
    }
    for (const auto& p : self_intersection_points(chords, w, c)) {
      CHECK(has_crossing_pattern(p.orders));
      CHECK(p.orders == w.corner_orders(c, p.steps[1]));
    }
  }
}

}  // namespace

TEST_CASE("window orders: region at infinity 0, crossing patterns, agreement with a graph search") {
  for (const char* file : {"named/cube.txt", "named/schneiders_pyramid.txt", "named/tetragonal_trapezohedron.txt",
                           "quadrangulations/q3c_F12.txt"})
    for (const Quad_soup& soup : io::read_surfaces(corpus(file))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      const Chords chords(s);
      for (Quad_index q : s.quad_indices())
        check_window(s, chords, Window_orders(s, chords, q, static_cast<int>(q.index() % 4)));
    }
  const Quad_surface big = load("gmsh/sphere_q1k.txt");
  const Chords chords(big);
  check_window(big, chords, Window_orders(big, chords, default_window_quad(chords)));
}

TEST_CASE("window orders need a sphere") {
  const Quad_surface torus = load("gmsh/torus_q100.txt");
  const Chords chords(torus);
  CHECK_THROWS_AS(Window_orders(torus, chords, Quad_index(0)), Surface_error);
  const Quad_surface cube = load("named/cube.txt");
  const Chords cube_chords(cube);
  CHECK_THROWS_AS(Window_orders(cube, cube_chords, Quad_index(6)), std::out_of_range);
}

TEST_CASE("point types do not depend on the window: all q3c surfaces up to 14 quads") {
  std::size_t surfaces = 0, with_pairs = 0;
  std::set<Point_type> seen;
  for (int f = 6; f <= 14; ++f)
    for (const Quad_soup& soup : io::read_surfaces(corpus(fmt::format("quadrangulations/q3c_F{:02}.txt", f)))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      CHECK_MESSAGE(hexcomb::test::sweep_windows(s).independent, soup.name);
      ++surfaces;
      const Chords chords(s);
      const Window_orders w(s, chords, default_window_quad(chords));
      for (std::size_t c = 0; c < chords.size(); ++c) {
        const auto points = self_intersection_points(chords, w, c);
        if (points.size() != 2) continue;
        ++with_pairs;
        seen.insert(point_type(points[0], points[1]));
      }
    }
  CHECK(surfaces == 1 + 1 + 1 + 3 + 3 + 11 + 18 + 58);
  CHECK(with_pairs > 0);
  // The simple quadrangulations with a degree-2 vertex have many more such chords.
  std::size_t md2 = 0;
  for (const Quad_soup& soup : io::read_surfaces(corpus("chords/md2_F10.txt"))) {
    CHECK_MESSAGE(hexcomb::test::sweep_windows(Quad_surface::from_soup(soup)).independent, soup.name);
    ++md2;
  }
  CHECK(md2 == 800);
  MESSAGE("chords with two self-intersections: ", with_pairs, ", types seen: ", seen.size());
}

TEST_CASE("point types do not depend on the window: random quad spheres") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::size_t quads = 16 + 2 * (seed % 12);
    const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(quads, seed));
    CHECK_MESSAGE(hexcomb::test::sweep_windows(s).independent, "seed ", seed, ", ", quads, " quads");
  }
}
