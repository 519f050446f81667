// Circuits, triple-circuits, decompositions (Suzuki, Takahashi & Shepherd
// §5.1), connected cycles (§4.2) and the window picture, on corpus surfaces.
#include "corpus_path.hpp"

#include "hexcomb/io/chord_svg.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/random_surface.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>

using namespace hexcomb;
using hexcomb::test::corpus;

namespace {

Quad_surface load(const std::string& relative) { return Quad_surface::from_soup(io::read_surface(corpus(relative))); }

// A circuit runs from one visit of its base to the other and visits no quad
// twice in between.
void check_circuit(const Closed_curve& curve, const Circuit& c) {
  REQUIRE(c.visits.size() >= 2);
  CHECK(curve.quads[c.visits.front()] == c.base);
  CHECK(curve.quads[c.visits.back()] == c.base);
  std::set<Quad_index> inner;
  for (std::size_t i = 1; i + 1 < c.visits.size(); ++i) CHECK(inner.insert(curve.quads[c.visits[i]]).second);
}

std::vector<Quad_surface> surfaces_with_points() {
  std::vector<Quad_surface> out;
  for (const char* file : {"quadrangulations/q3c_F10", "quadrangulations/q3c_F12", "quadrangulations/q3c_F14", "quadrangulations/md2_F08", "quadrangulations/md2_F09", "chords/md2_F10"})
    for (const Quad_soup& soup : io::read_surfaces(corpus(fmt::format("{}.txt", file))))
      out.push_back(Quad_surface::from_soup(soup));
  for (std::uint64_t seed = 1; seed <= 400; ++seed) out.push_back(Quad_surface::from_soup(random_quad_sphere(10 + 2 * (seed % 6), seed)));
  return out;
}

}  // namespace

TEST_CASE("Schneiders' pyramid: the 24-chord has triple-circuits with base points P, Q of identical type") {
  const Quad_surface s = load("named/schneiders_pyramid.txt");
  const Chord_analysis a = analyze_chords(s);
  const std::size_t big = a.chords.length(0) == 24 ? 0 : 1;
  const Chord_report& r = a.reports[big];
  CHECK(r.surface_class == Surface_class::needs_decomposition);
  REQUIRE(r.circuits.decomposed);
  for (const Circuit& c : r.circuits.circuits) check_circuit(r.circuits.curve, c);
  // Every choice of two base points whose loops do not interleave is a
  // triple-circuit whose middle is itself a circuit, the other six points
  // being crossings between the three circuits, as in the paper's Fig. 31.
  std::size_t identical = 0;
  std::set<std::set<Quad_index>> identical_pairs;
  for (const Triple_circuit& t : r.circuits.triple_circuits) {
    CHECK(t.middle_is_circuit);
    CHECK(t.crossings.size() == 6);
    check_circuit(r.circuits.curve, t.left);
    check_circuit(r.circuits.curve, t.right);
    CHECK(t.left.visits.size() + t.right.visits.size() + t.middle.size() == 24 + 2);
    if (t.orientable()) {
      ++identical;
      identical_pairs.insert({t.p, t.q});
    }
  }
  CHECK(r.circuits.triple_circuits.size() == 12);
  CHECK(identical == 4);
  // The identical pairs are two opposite base quads (around the base centre,
  // vertex 13) or two opposite side quads at the apex (vertex 4): the
  // pyramid's symmetry.
  for (const auto& pair : identical_pairs) {
    std::vector<Quad_index> q(pair.begin(), pair.end());
    const auto has = [&](Quad_index quad, Vertex_id v) {
      const Quad& x = s.quads()[quad];
      return std::find(x.begin(), x.end(), v) != x.end();
    };
    const Vertex_id centre{13}, top{4};
    const bool base = has(q[0], centre) && has(q[1], centre), apex = has(q[0], top) && has(q[1], top);
    CHECK((base || apex));
  }
  // The best decomposition is one orientable basic interior surface (the
  // paper's rotational sweep) with the six other points left as crossings.
  REQUIRE(!r.circuits.decompositions.empty());
  const Decomposition& best = r.circuits.decompositions.front();
  REQUIRE(best.triples.size() == 1);
  CHECK(best.triples[0].orientable());
  CHECK(best.unpaired.size() == 6);
}

TEST_CASE("the octagonal spindle's chord decomposes with an orientable basic surface") {
  const Quad_surface s = load("named/tetragonal_trapezohedron.txt");
  const Chord_analysis a = analyze_chords(s);
  const Chord_report& r = a.reports[0];
  REQUIRE(r.circuits.decomposed);
  CHECK(!r.circuits.triple_circuits.empty());
  REQUIRE(!r.circuits.decompositions.empty());
  CHECK(r.circuits.decompositions.front().orientable_count() == r.circuits.decompositions.front().triples.size());
}

TEST_CASE("a chord with two self-intersections has exactly one triple-circuit, orientable iff the types are identical") {
  // A closed curve on the sphere visits its crossings in an evenly
  // intersticed (Gauss) word, so the two points read P..P..Q..Q: one
  // triple-circuit, the middle itself a circuit.
  std::size_t checked = 0, identical = 0;
  for (const Quad_surface& s : surfaces_with_points()) {
    const Chord_analysis a = analyze_chords(s);
    for (std::size_t c = 0; c < a.chords.size(); ++c) {
      const Chord_report& r = a.reports[c];
      if (r.points.size() != 2) continue;
      REQUIRE(r.circuits.triple_circuits.size() == 1);
      const Triple_circuit& t = r.circuits.triple_circuits[0];
      CHECK(t.middle_is_circuit);
      CHECK(t.crossings.empty());
      CHECK(t.orientable() == (r.surface_class == Surface_class::orientable_sweep));
      REQUIRE(r.circuits.decompositions.size() == 1);
      CHECK(r.circuits.decompositions[0].unpaired.empty());
      ++checked;
      identical += t.orientable();
    }
  }
  // Both types occur (on this corpus: 134 chords, 108 identical).
  CHECK(checked > 100);
  CHECK(identical > 0);
  CHECK(identical < checked);
  MESSAGE(checked, " chords with two self-intersections, ", identical, " of identical type");
}

TEST_CASE("every listed circuit and decomposition is well formed") {
  std::size_t chords = 0, circuits = 0, decompositions = 0;
  for (const Quad_surface& s : surfaces_with_points()) {
    const Chord_analysis a = analyze_chords(s);
    for (const Chord_report& r : a.reports) {
      if (!r.circuits.decomposed) continue;
      ++chords;
      circuits += r.circuits.circuits.size();
      decompositions += r.circuits.decompositions.size();
      for (const Circuit& c : r.circuits.circuits) check_circuit(r.circuits.curve, c);
      for (const Decomposition& d : r.circuits.decompositions) {
        std::set<Quad_index> used(d.unpaired.begin(), d.unpaired.end());
        for (const Triple_circuit& t : d.triples) {
          CHECK(used.insert(t.p).second);
          CHECK(used.insert(t.q).second);
        }
        // Every point is a base point once or left unpaired.
        CHECK(used.size() == r.points.size());
      }
    }
  }
  // What was checked: a test over no circuit would pass on any code.
  CHECK(chords == 1286);
  CHECK(circuits == 7112);
  CHECK(decompositions == 5979);
}

TEST_CASE("connected cycles of two chords (§4.2): all their points, window-independent types") {
  std::size_t pairs = 0, two_point = 0;
  for (const Quad_surface& s : surfaces_with_points()) {
    const Chord_analysis a = analyze_chords(s);
    for (const Connected_report& cr : a.connected) {
      const Connected_cycle& cc = cr.cycle;
      ++pairs;
      CHECK(cc.curve.quads.size() == a.chords.length(cc.first) + a.chords.length(cc.second));
      const std::size_t points = a.chords.self_intersections(cc.first).size() +
                                 a.chords.self_intersections(cc.second).size() +
                                 a.chords.crossings(cc.first, cc.second).size();
      CHECK(cc.curve.minimum_order.size() == points);
      for (const auto& [quad, order] : cc.curve.minimum_order)
        CHECK(std::count(cc.curve.quads.begin(), cc.curve.quads.end(), quad) == 2);
      if (!cr.pair_type) continue;
      ++two_point;
      // The same pair through every other window: same orientation, same type.
      for (Quad_index q : s.quad_indices()) {
        const Window_orders w(s, a.chords, q, 0);
        bool found = false;
        for (const Connected_cycle& other : connected_cycles(s, a.chords, w, cc.first, cc.second)) {
          if (other.orientation != cc.orientation) continue;
          found = true;
          const auto& m = other.curve.minimum_order;
          CHECK(point_type(m.begin()->second, std::next(m.begin())->second) == *cr.pair_type);
        }
        CHECK(found);
      }
    }
  }
  CHECK(pairs > 0);
  CHECK(two_point > 0);
  MESSAGE(pairs, " connected cycles, ", two_point, " with two points");
}

TEST_CASE("the window picture: a planar Tutte drawing, and an SVG with every chord") {
  for (int f = 6; f <= 12; f += 2)
    for (const Quad_soup& soup : io::read_surfaces(corpus(fmt::format("quadrangulations/q3c_F{:02}.txt", f)))) {
      const Quad_surface s = Quad_surface::from_soup(soup);
      for (Quad_index w : s.quad_indices()) {
        const auto xy = io::window_layout(s, w);
        // Tutte: on a 3-connected sphere every inner face is a convex,
        // counter-clockwise polygon.
        for (Quad_index q : s.quad_indices()) {
          if (q == w) continue;
          const Quad& x = s.quads()[q];
          for (std::size_t k = 0; k < 4; ++k) {
            const auto& p = xy[x[k]];
            const auto& n = xy[x[(k + 1) % 4]];
            const auto& m = xy[x[(k + 2) % 4]];
            CHECK((n[0] - p[0]) * (m[1] - n[1]) - (n[1] - p[1]) * (m[0] - n[0]) > 1e-9);
          }
        }
      }
    }
  const Quad_surface s = load("named/schneiders_pyramid.txt");
  const Chord_analysis a = analyze_chords(s);
  std::ostringstream out;
  io::write_chord_svg(out, s, a);
  const std::string svg = out.str();
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  CHECK(paths == a.chords.size());
}
