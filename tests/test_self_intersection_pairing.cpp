// The greedy pairing of self-intersecting points (self_intersection_pairing.hpp),
// as properties checked on random spheres and on gmsh surfaces whose chords
// cross themselves over a hundred times:
//  - every self-intersecting point is paired exactly once, and one is left
//    over exactly when the count is odd;
//  - every piece cut off visits no quad twice (it was an innermost loop);
//  - any two pieces share an even number of crossings (two closed curves on
//    a sphere), and each crossing pair lies on the two pieces it names;
//  - a pair's type follows the minimum orders, and neither the pairs nor
//    their types change when the window moves (point_type.hpp).
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/surface/self_intersection_pairing.hpp"
#include "hexcomb/surface/window.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace hexcomb;

namespace {

// The pieces each self-intersecting point's two visits lie on.
std::map<Quad_index, std::pair<std::size_t, std::size_t>> pieces_of(const Closed_curve& curve,
                                                                    const Self_intersection_pairing& r) {
  std::map<Quad_index, std::pair<std::size_t, std::size_t>> out;
  std::map<Quad_index, std::size_t> first;
  for (std::size_t i = 0; i < curve.quads.size(); ++i) {
    const auto [it, fresh] = first.try_emplace(curve.quads[i], i);
    if (!fresh) out[curve.quads[i]] = {r.piece[it->second], r.piece[i]};
  }
  return out;
}

// Checks every property on chord c; returns its number of points.
std::size_t check_chord(const Quad_surface& s, const Chords& chords, std::size_t c) {
  const Window_orders window(s, chords, default_window_quad(chords));
  const Closed_curve curve = chord_curve(chords, window, c);
  const Self_intersection_pairing r = pair_self_intersections(curve);
  const std::size_t k = curve.minimum_order.size();
  REQUIRE(r.piece.size() == curve.quads.size());

  // Paired exactly once; one left exactly when odd.
  std::multiset<Quad_index> seen;
  for (const Point_pair& p : r.pairs) {
    CHECK(p.p != p.q);
    seen.insert(p.p);
    seen.insert(p.q);
  }
  if (r.unpaired) seen.insert(*r.unpaired);
  CHECK(r.unpaired.has_value() == (k % 2 == 1));
  CHECK(seen.size() == k);
  for (const auto& [quad, order] : curve.minimum_order) CHECK(seen.count(quad) == 1);

  // Pieces cut off were innermost loops: no quad twice on one.
  std::map<std::size_t, std::set<Quad_index>> on_piece;
  for (std::size_t i = 0; i < curve.quads.size(); ++i) {
    if (r.piece[i] == 0) continue;
    CHECK(r.piece[i] < r.pieces);
    CHECK(on_piece[r.piece[i]].insert(curve.quads[i]).second);
  }

  // Crossings of two pieces come in even numbers, and pairs lie on them.
  const auto where = pieces_of(curve, r);
  std::set<Quad_index> base_or_left;
  for (const Point_pair& p : r.pairs)
    if (p.kind != Point_pair::Kind::crossing) base_or_left.insert({p.p, p.q});
  if (r.unpaired) base_or_left.insert(*r.unpaired);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared;
  for (const auto& [quad, pieces] : where) {
    if (base_or_left.contains(quad)) continue;
    CHECK(pieces.first != pieces.second);
    ++shared[{std::min(pieces.first, pieces.second), std::max(pieces.first, pieces.second)}];
  }
  for (const auto& entry : shared) {
    const std::size_t piece_a = entry.first.first, piece_b = entry.first.second;
    CAPTURE(piece_a);
    CAPTURE(piece_b);
    CHECK(entry.second % 2 == 0);
  }
  for (const Point_pair& p : r.pairs) {
    CHECK(p.type == point_type(curve.minimum_order.at(p.p), curve.minimum_order.at(p.q)));
    if (p.kind != Point_pair::Kind::crossing) continue;
    for (Quad_index quad : {p.p, p.q}) {
      const auto [a, b] = where.at(quad);
      CHECK(std::min(a, b) == p.piece_a);
      CHECK(std::max(a, b) == p.piece_b);
    }
  }

  // Another window, infinity at another corner: same pairs, same types.
  const Quad_index other = quad_at((window.window_quad().index() + s.quad_count() / 2) % s.quad_count());
  const Window_orders moved(s, chords, other, 3);
  const Self_intersection_pairing m = pair_self_intersections(chord_curve(chords, moved, c));
  REQUIRE(m.pairs.size() == r.pairs.size());
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    CHECK(m.pairs[i].p == r.pairs[i].p);
    CHECK(m.pairs[i].q == r.pairs[i].q);
    CHECK(m.pairs[i].type == r.pairs[i].type);
  }
  return k;
}

std::size_t check_surface(const Quad_surface& s) {
  const Chords chords(s);
  std::size_t most = 0;
  for (std::size_t c = 0; c < chords.size(); ++c) {
    CAPTURE(c);
    most = std::max(most, check_chord(s, chords, c));
  }
  return most;
}

}  // namespace

TEST_CASE("self-intersecting points of random spheres are paired exactly once") {
  std::size_t odd = 0, many = 0;
  for (std::size_t quads : {40, 120, 400}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      CAPTURE(quads);
      CAPTURE(seed);
      const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(quads, seed));
      const Chords chords(s);
      for (std::size_t c = 0; c < chords.size(); ++c) odd += chords.self_intersections(c).size() % 2;
      if (check_surface(s) >= 50) ++many;
    }
  }
  // The sweep meets odd chords and chords of many points.
  CHECK(odd > 0);
  CHECK(many > 0);
}

TEST_CASE("the gmsh surfaces' long chords are paired exactly once") {
  for (const char* name : {"box_q100", "lshape_q100", "sphere_q1k", "box_q1k", "lshape_q1k"}) {
    CAPTURE(name);
    const Quad_surface s =
        Quad_surface::from_soup(io::read_surface(test::corpus(std::string("gmsh/") + name + ".txt")));
    CHECK(check_surface(s) >= 50);
    // Their long chords have loops cut off in pairs and crossings between
    // the pieces, so every rule above is exercised.
    const Chords chords(s);
    const Window_orders window(s, chords, default_window_quad(chords));
    std::map<Point_pair::Kind, std::size_t> kinds;
    for (std::size_t c = 0; c < chords.size(); ++c)
      for (const Point_pair& p : pair_self_intersections(chord_curve(chords, window, c)).pairs) ++kinds[p.kind];
    CHECK(kinds[Point_pair::Kind::triple_circuit] > 0);
    CHECK(kinds[Point_pair::Kind::crossing] > 0);
  }
}
