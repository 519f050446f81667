// Scaled Jacobian (Verdict's definition), quality summaries, harmonic
// placement, untangling and the sphere embedding.
#include <doctest/doctest.h>

#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/geometry/mesh_quality.hpp"
#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/geometry/sphere_embedding.hpp"
#include "hexcomb/geometry/untangle.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <cmath>
#include <random>

using namespace hexcomb;
using namespace hexcomb::geometry;

namespace {

const Hex_points unit_cube{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

template <class F>
Hex_points mapped(F f) {
  Hex_points p = unit_cube;
  for (Point& q : p) q = f(q);
  return p;
}

// The n^3 grid of unit cubes, with its boundary vertices.
struct Grid {
  Hex_map<Hex> hexes;
  Vertex_map<Point> points;
  Vertex_map<bool> boundary;
};
Grid grid(std::size_t n) {
  const Hex_mesh mesh = hex_grid(n, n, n);
  Grid g{mesh.hexes(), mesh.points(), Vertex_map<bool>(mesh.vertex_count(), false)};
  for (const Quad& q : mesh.boundary().quads)
    for (Vertex_id v : q) g.boundary[v] = true;
  return g;
}

void scramble_interior(Grid& g, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Vertex_id v : g.points.keys())
    if (!g.boundary[v])
      for (double& x : g.points[v]) x += u(rng);
}

}  // namespace

TEST_CASE("the scaled Jacobian of the unit cube is 1, and of a scaled, rotated cube too") {
  CHECK(scaled_jacobian(unit_cube) == doctest::Approx(1.0));
  const double c = std::cos(0.3), s = std::sin(0.3);
  CHECK(scaled_jacobian(mapped([&](Point p) {
          return Point{5 * (c * p[0] - s * p[1]) + 2, 5 * (s * p[0] + c * p[1]), 5 * p[2] - 7};
        })) == doctest::Approx(1.0));
}

TEST_CASE("a parallelepiped's scaled Jacobian is the sine-like value of its corner frame") {
  // Shear by 0.6: every frame is (e1, e2, (0.6, 0, 1)), value 1 / sqrt(1.36) =
  // 0.8575, the value gmsh's IGE gives for this hex (research-ecosystem LOCAL-2).
  const double shear = scaled_jacobian(mapped([](Point p) { return Point{p[0] + 0.6 * p[2], p[1], p[2]}; }));
  CHECK(shear == doctest::Approx(0.8575).epsilon(1e-4));
  CHECK(shear == doctest::Approx(1 / std::sqrt(1.36)));
  // Stretching does not change a right-angled hex's value.
  CHECK(scaled_jacobian(mapped([](Point p) { return Point{10 * p[0], p[1], 0.1 * p[2]}; })) == doctest::Approx(1.0));
}

TEST_CASE("a tapered hex: the top face shrunk by t about its centre") {
  // At a bottom corner the side edge is (a, a, 1) with a = (1 - t) / 2, so the
  // corner value is 1 / sqrt(1 + 2 a^2); the top corners and the centre are better.
  for (double t : {0.9, 0.5, 0.2}) {
    const double a = (1 - t) / 2;
    const double sj = scaled_jacobian(mapped([t](Point p) {
      const double f = p[2] > 0 ? t : 1.0;
      return Point{0.5 + (p[0] - 0.5) * f, 0.5 + (p[1] - 0.5) * f, p[2]};
    }));
    CHECK(sj == doctest::Approx(1 / std::sqrt(1 + 2 * a * a)));
  }
}

TEST_CASE("inverted, twisted and collapsed hexes are not positive") {
  // Mirrored: bottom and top swapped, every frame left-handed.
  Hex_points mirrored = unit_cube;
  for (int i = 0; i < 4; ++i) std::swap(mirrored[i], mirrored[i + 4]);
  CHECK(scaled_jacobian(mirrored) == doctest::Approx(-1.0));
  // The OpenVolumeMesh vertex order read as VTK order (a wrong permutation).
  const int ovm[8] = {0, 1, 5, 4, 3, 7, 6, 2};
  Hex_points twisted;
  for (int i = 0; i < 8; ++i) twisted[i] = unit_cube[ovm[i]];
  CHECK(scaled_jacobian(twisted) < 0);
  // A node pushed through the opposite face folds one corner.
  Hex_points folded = unit_cube;
  folded[6] = {0.2, 0.2, 0.2};
  CHECK(scaled_jacobian(folded) < 0);
  // Two nodes at the same place: no orientation at all.
  Hex_points collapsed = unit_cube;
  collapsed[1] = collapsed[0];
  CHECK(scaled_jacobian(collapsed) == 0.0);
}

TEST_CASE("the scaled Jacobian does not depend on the scale: cubes and sheared hexes of 1e200 and 1e-200") {
  // Squared edges of 1e200 overflow and of 1e-200 underflow; both once made
  // every hex of a valid mesh degenerate (0, counted as inverted).
  const double shear = 1 / std::sqrt(1.36);
  for (double k : {1e200, 1e-200}) {
    CAPTURE(k);
    CHECK(scaled_jacobian(mapped([k](Point p) { return Point{k * p[0], k * p[1], k * p[2]}; })) == 1.0);
    CHECK(scaled_jacobian(mapped([k](Point p) { return Point{k * (p[0] + 0.6 * p[2]), k * p[1], k * p[2]}; })) ==
          doctest::Approx(shear));
    Hex_mesh g = hex_grid(2, 2, 2);
    Vertex_map<Point> points = g.points();
    for (Point& x : points) x = {k * x[0], k * x[1], k * x[2]};
    const Quality_summary q = summarize_quality(scaled_jacobians(g.hexes(), points));
    CHECK(q.hexes == 8);
    CHECK(q.inverted == 0);
    CHECK(q.min == 1.0);
  }
}

TEST_CASE("quality summary: min, mean, histogram bins and the inverted count") {
  const Hex_map<double> sj{1.0, 0.5, -0.25, 0.0, 0.85, 0.1};
  const Quality_summary q = summarize_quality(sj);
  CHECK(q.hexes == 6);
  CHECK(q.min == -0.25);
  CHECK(q.max == 1.0);
  CHECK(q.mean == doctest::Approx(2.2 / 6));
  CHECK(q.inverted == 2);
  CHECK(q.positive_fraction() == doctest::Approx(4.0 / 6));
  const std::array<std::size_t, 6> bins{1, 2, 0, 1, 0, 2};
  CHECK(q.histogram == bins);
  const std::vector<Hex_index> subset{Hex_index(0), Hex_index(4)};
  const Quality_summary s = summarize_quality(sj, subset);
  CHECK(s.hexes == 2);
  CHECK(s.min == 0.85);
  CHECK(s.inverted == 0);
}

TEST_CASE("the harmonic placement puts a grid's scrambled interior back on the grid") {
  Grid g = grid(4);
  const Vertex_map<Point> exact = g.points;
  scramble_interior(g, 0.9, 1);
  CHECK(summarize_quality(scaled_jacobians(g.hexes, g.points)).inverted > 0);
  Placement_options no_optimisation;
  no_optimisation.optimise = false;
  const Placement_report r = place_interior_vertices(g.hexes, g.points, g.boundary, no_optimisation);
  CHECK(r.final.inverted == 0);
  CHECK(r.final.min == doctest::Approx(1.0));
  for (Vertex_id v : exact.keys())
    for (int k = 0; k < 3; ++k) CHECK(g.points[v][k] == doctest::Approx(exact[v][k]));
}

TEST_CASE("on a bent grid the placement and optimisation give all hexes positive") {
  // The 5^3 grid bent into a quarter annulus: the boundary is curved, so the
  // harmonic placement is not exact and the optimisation has work to do.
  Grid g = grid(5);
  for (Point& p : g.points) {
    const double r = 2 + p[0], phi = p[1] * (M_PI / 2) / 5;
    p = {r * std::cos(phi), r * std::sin(phi), p[2]};
  }
  scramble_interior(g, 0.9, 2);
  const Placement_report r = place_interior_vertices(g.hexes, g.points, g.boundary);
  CHECK(r.final.inverted == 0);
  CHECK(r.final.min >= r.harmonic.min);
  CHECK(r.final.min > 0.5);
  CHECK(r.final.min == doctest::Approx(summarize_quality(scaled_jacobians(g.hexes, g.points)).min));
}

TEST_CASE("the untangler alone turns a scrambled grid into a positive one") {
  Grid g = grid(4);
  scramble_interior(g, 0.9, 3);
  const Quality_summary before = summarize_quality(scaled_jacobians(g.hexes, g.points));
  REQUIRE(before.inverted > 0);
  const Untangle_report r = untangle(g.hexes, g.points, g.boundary);
  CHECK(r.before.inverted == before.inverted);
  CHECK(r.after.inverted == 0);
  CHECK(summarize_quality(scaled_jacobians(g.hexes, g.points)).inverted == 0);
  // Boundary vertices never move.
  const Grid exact = grid(4);
  for (Vertex_id v : exact.points.keys())
    if (exact.boundary[v]) CHECK(g.points[v] == exact.points[v]);
}

TEST_CASE("the min-scaled-Jacobian ascent never lowers the minimum and raises it on a positive grid") {
  Grid g = grid(3);
  scramble_interior(g, 0.2, 4);
  const Quality_summary before = summarize_quality(scaled_jacobians(g.hexes, g.points));
  REQUIRE(before.inverted == 0);
  const Untangle_report r = maximize_min_scaled_jacobian(g.hexes, g.points, g.boundary);
  CHECK(r.after.min > before.min + 0.05);
  CHECK(r.after.min == doctest::Approx(summarize_quality(scaled_jacobians(g.hexes, g.points)).min));
}

TEST_CASE("the sphere embedding of coordinate-less surfaces is one-to-one and outward") {
  for (const char* name : {"named/cube.txt", "named/cube_3x3x3.txt", "named/schneiders_pyramid.txt",
                           "named/tetragonal_trapezohedron.txt", "gmsh/sphere_q100.txt"}) {
    CAPTURE(name);
    const Quad_soup soup = io::read_surface(std::string(HEXCOMB_CORPUS_DIR) + "/" + name, 0);
    const Vertex_map<Point> p = sphere_embedding(soup);
    REQUIRE(p.size() == soup.vertex_count);
    for (const Point& q : p) CHECK(std::hypot(q[0], q[1], q[2]) == doctest::Approx(1.0));
    // Each quad faces away from the centre: its normal (the cross product of
    // its diagonals) points the same way as its centroid.
    for (const Quad& q : soup.quads) {
      const Point d1{p[q[2]][0] - p[q[0]][0], p[q[2]][1] - p[q[0]][1], p[q[2]][2] - p[q[0]][2]};
      const Point d2{p[q[3]][0] - p[q[1]][0], p[q[3]][1] - p[q[1]][1], p[q[3]][2] - p[q[1]][2]};
      const Point nrm{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
      double c = 0;
      for (int k = 0; k < 3; ++k) c += nrm[k] * (p[q[0]][k] + p[q[1]][k] + p[q[2]][k] + p[q[3]][k]);
      CHECK(c > 0);
    }
  }
}

TEST_CASE("placing a Hex_mesh: boundary points kept, interior placed, none given means the sphere") {
  Hex_mesh mesh = hex_grid(3, 2, 4);
  Vertex_map<Point> points = mesh.points();
  const Vertex_map<Point> exact = points;
  const Quad_soup boundary = mesh.boundary();
  Vertex_map<bool> on_boundary(mesh.vertex_count(), false);
  for (const Quad& q : boundary.quads)
    for (Vertex_id v : q) on_boundary[v] = true;
  for (Vertex_id v : points.keys())
    if (!on_boundary[v]) points[v] = {0, 0, 0};
  mesh.set_points(points);
  const Placement_report r = place_interior_vertices(mesh);
  CHECK_FALSE(r.boundary_on_sphere);
  CHECK(r.final.min == doctest::Approx(1.0));
  for (Vertex_id v : exact.keys())
    for (int k = 0; k < 3; ++k) CHECK(mesh.points()[v][k] == doctest::Approx(exact[v][k]));

  mesh.set_points({});
  const Placement_report s = place_interior_vertices(mesh);
  CHECK(s.boundary_on_sphere);
  REQUIRE(mesh.has_points());
  CHECK(s.final.inverted == 0);
  for (Vertex_id v : exact.keys())
    if (on_boundary[v]) CHECK(std::hypot(mesh.points()[v][0], mesh.points()[v][1], mesh.points()[v][2]) == doctest::Approx(1.0));
}

TEST_CASE("Schneiders' pyramid: the repaired 74-hex mesh of Suzuki et al.'s Table 1 gets every hex positive") {
  // Harmonic placement alone leaves 26 of the 74 hexes inverted; the
  // untangler has to do the work.
  io::Hex_mesh_file file = io::read_hex_mesh(std::string(HEXCOMB_CORPUS_DIR) + "/geometry/schneiders_pyramid_repaired_74.vtk");
  Hex_mesh& mesh = file.mesh;
  REQUIRE(mesh.hex_count() == 74);
  const Vertex_map<Point> given = mesh.points();
  // The untangler's step and sweep limits bound the work; the clock is only
  // a safety bound here, so that a slow (sanitized or loaded) build reaches
  // the same positions.
  Placement_options o;
  o.time_limit_seconds = 600;
  const Placement_report r = place_interior_vertices(mesh, o);
  CHECK_FALSE(r.time_limit_reached);
  CHECK(r.harmonic.inverted > 0);
  CHECK(r.final.inverted == 0);
  CHECK(r.final.min > 0);
  for (Vertex_id v : vertices(18)) CHECK(mesh.points()[v] == given[v]);
}
