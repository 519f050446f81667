#include "hexcomb/surface/connected_cycle.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace hexcomb {

namespace {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// For one region of the sphere minus both chords: a step of each chord whose
// entry edge has the region on its left (index 0) or right (index 1).
struct Region_sides {
  std::array<std::size_t, 2> a{none, none}, b{none, none};
  Vertex_id vertex{0};
};

}  // namespace

std::vector<Connected_cycle> connected_cycles(const Quad_surface& surface, const Chords& chords,
                                              const Window_orders& window, std::size_t a, std::size_t b) {
  if (a == b || a >= chords.size() || b >= chords.size())
    throw std::invalid_argument("connected_cycles: two distinct chords are needed");
  return connected_cycles(surface, chords, a, b, window.region_orders(surface, chords, a),
                          window.region_orders(surface, chords, b));
}

std::vector<Connected_cycle> connected_cycles(const Quad_surface& surface, const Chords& chords, std::size_t a,
                                              std::size_t b, const Vertex_map<int>& oa, const Vertex_map<int>& ob) {
  if (a == b || a >= chords.size() || b >= chords.size())
    throw std::invalid_argument("connected_cycles: two distinct chords are needed");
  // Regions of the sphere minus both chords.
  constexpr std::size_t unlabelled = none;
  Vertex_map<std::size_t> region(surface.vertex_count(), unlabelled);
  std::vector<Region_sides> sides;
  for (Vertex_id root : surface.vertices()) {
    if (region[root] != unlabelled) continue;
    const std::size_t label = sides.size();
    sides.push_back({});
    sides.back().vertex = root;
    std::vector<Vertex_id> queue{root};
    region[root] = label;
    for (std::size_t i = 0; i < queue.size(); ++i)
      for_each_edge_at(surface, queue[i], [&](Dart e, Vertex_id w) {
        const std::size_t c = chords.chord_of(e);
        if (c == a || c == b || region[w] != unlabelled) return;
        region[w] = label;
        queue.push_back(w);
      });
  }
  for (std::size_t which = 0; which < 2; ++which) {
    const std::size_t c = which == 0 ? a : b;
    for (std::size_t k = 0; k < chords.length(c); ++k) {
      const Quad& quad = surface.quads()[chords.quad(c, k)];
      const int s = chords.entry_side(c, k);
      const Vertex_id left = quad[static_cast<std::size_t>(s)], right = quad[static_cast<std::size_t>((s + 1) % 4)];
      for (std::size_t side = 0; side < 2; ++side) {
        auto& slot = which == 0 ? sides[region[side == 0 ? left : right]].a : sides[region[side == 0 ? left : right]].b;
        if (slot[side] == none) slot[side] = k;
      }
    }
  }

  std::vector<Quad_index> points = chords.self_intersections(a);
  for (Quad_index q : chords.self_intersections(b)) points.push_back(q);
  for (Quad_index q : chords.crossings(a, b)) points.push_back(q);

  std::vector<Connected_cycle> out;
  for (int s : {+1, -1}) {
    // s = +1: the region on the same side of both chords; -1: opposite sides.
    const Region_sides* found = nullptr;
    std::size_t side_a = 0, side_b = 0;
    for (const Region_sides& r : sides) {
      for (std::size_t x = 0; x < 2 && !found; ++x) {
        const std::size_t y = s == 1 ? x : 1 - x;
        if (r.a[x] != none && r.b[y] != none) {
          found = &r;
          side_a = x;
          side_b = y;
        }
      }
      if (found) break;
    }
    if (!found) continue;
    Connected_cycle cc;
    cc.first = a;
    cc.second = b;
    cc.orientation = s;
    cc.band_vertex = found->vertex;
    cc.first_step = found->a[side_a];
    cc.second_step = found->b[side_b];
    const std::size_t la = chords.length(a), lb = chords.length(b);
    for (std::size_t i = 0; i < la; ++i) cc.curve.quads.push_back(chords.quad(a, (cc.first_step + i) % la));
    for (std::size_t i = 0; i < lb; ++i)
      cc.curve.quads.push_back(s == 1 ? chords.quad(b, (cc.second_step + i) % lb)
                                      : chords.quad(b, (cc.second_step + lb - 1 - i) % lb));
    for (Quad_index q : points) {
      int lowest = std::numeric_limits<int>::max();
      for (Vertex_id v : surface.quads()[q]) lowest = std::min(lowest, oa[v] + s * ob[v]);
      cc.curve.minimum_order[q] = lowest;
    }
    out.push_back(std::move(cc));
  }
  return out;
}

}  // namespace hexcomb
