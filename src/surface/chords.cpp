#include "hexcomb/surface/chords.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace hexcomb {

namespace {
constexpr std::uint32_t unassigned = std::numeric_limits<std::uint32_t>::max();
}

Chords::Chords(const Quad_surface& surface) {
  const std::size_t quads = surface.quad_count();
  const Gmap<2>& map = surface.map();
  const Dart_map<std::uint32_t> edge = surface.edge_labels();
  // Every edge (u, v), u < v, runs from u to v along exactly one quad side
  // (the surface is consistently oriented); a chord starts at its smallest
  // such edge, entering that quad there.  Only vertex ids decide, not the
  // order of the quads, so a surface and the boundary of a mesh of it
  // (which keeps its vertex ids, in any quad order) number chords alike.
  std::vector<std::tuple<Vertex_id, Vertex_id, Dart>> starts;
  starts.reserve(2 * quads);
  for (Quad_index q : surface.quad_indices())
    for (int side = 0; side < 4; ++side) {
      const Dart d = Quad_surface::dart(q, 2 * side);
      const Vertex_id u = surface.vertex(d), v = surface.vertex(map.alpha(d, 0));
      if (u < v) starts.emplace_back(u, v, d);
    }
  std::sort(starts.begin(), starts.end());
  segment_.assign(2 * quads, Chord_step{unassigned, unassigned});
  darts_.reserve(2 * quads);
  entry_edge_.reserve(2 * quads);
  start_.push_back(0);
  for (const auto& [u, v, first] : starts) {
    if (segment_[segment(Quad_surface::quad_of(first), Quad_surface::side_of(first))].chord != unassigned) continue;
    const auto c = static_cast<std::uint32_t>(start_.size() - 1);
    Dart d = first;
    std::uint32_t k = 0;
    do {
      Chord_step& slot = segment_[segment(Quad_surface::quad_of(d), Quad_surface::side_of(d))];
      // Only a surface that is not consistently oriented could lead a chord
      // back into a segment from its other end; Quad_surface rules that out.
      if (slot.chord != unassigned) throw std::logic_error("Chords: surface is not consistently oriented");
      slot = Chord_step{c, k++};
      darts_.push_back(d);
      entry_edge_.push_back(edge[d]);
      d = map.alpha(surface.across(d), 2);
    } while (d != first);
    start_.push_back(darts_.size());
  }
}

int Chords::crossing_sign(Quad_index q, int side, int from_corner) const {
  const Chord_step at = segment_[segment(q, side)];
  const int entry = Quad_surface::side_of(darts_[start_[at.chord] + at.step]);
  const int left = entry == side ? side : (side + 1) % 4;
  return from_corner == left ? -1 : +1;
}

std::vector<Quad_index> Chords::self_intersections(std::size_t c) const {
  std::vector<Quad_index> out;
  for (std::size_t k = 0; k < length(c); ++k) {
    const Quad_index q = quad(c, k);
    if (is_self_intersection(q) && steps_in(q)[0] == k) out.push_back(q);
  }
  return out;
}

std::array<std::size_t, 2> Chords::steps_in(Quad_index q) const {
  const std::size_t a = segment_[segment(q, 0)].step, b = segment_[segment(q, 1)].step;
  return {std::min(a, b), std::max(a, b)};
}

std::vector<Quad_index> Chords::crossings(std::size_t a, std::size_t b) const {
  std::vector<Quad_index> out;
  if (a == b) return out;
  const std::size_t walk = length(a) <= length(b) ? a : b, other = walk == a ? b : a;
  for (std::size_t k = 0; k < length(walk); ++k) {
    const Quad_index q = quad(walk, k);
    const auto cs = chords_of_quad(q);
    if ((cs[0] == walk && cs[1] == other) || (cs[1] == walk && cs[0] == other)) out.push_back(q);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Chord_crossing> Chords::pairwise_crossings() const {
  std::vector<std::tuple<std::size_t, std::size_t, Quad_index>> all;
  for (Quad_index q : quad_indices()) {
    const auto cs = chords_of_quad(q);
    if (cs[0] != cs[1]) all.emplace_back(std::min(cs[0], cs[1]), std::max(cs[0], cs[1]), q);
  }
  std::sort(all.begin(), all.end());
  std::vector<Chord_crossing> out;
  for (const auto& [a, b, q] : all) {
    if (out.empty() || out.back().first != a || out.back().second != b) out.push_back({a, b, {}});
    out.back().quads.push_back(q);
  }
  return out;
}

}  // namespace hexcomb
