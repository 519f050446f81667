#include "hexcomb/surface/window.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/surface/surface_problem.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace hexcomb {

Quad_index default_window_quad(const Chords& chords) {
  for (Quad_index q : chords.quad_indices())
    if (!chords.is_self_intersection(q)) return q;
  return Quad_index(0);
}

namespace {

// Order change for chord chord_of(e) along the edge of e, leaving e's vertex.
int crossing_at(const Chords& chords, Dart e) {
  return chords.crossing_sign(Quad_surface::quad_of(e), Quad_surface::side_of(e), Quad_surface::corner_of(e));
}

}  // namespace

Window_orders::Window_orders(const Quad_surface& surface, const Chords& chords, Quad_index window_quad,
                             int infinity_corner)
    : window_(window_quad), corner_(infinity_corner) {
  if (surface.euler_characteristic() != 2)
    throw Surface_error({Surface_rule::not_a_sphere,
                         fmt::format("window orders need a sphere; this surface has genus {}", surface.genus()),
                         surface.name()});
  if (!surface.quads().contains(window_quad))
    throw std::out_of_range(fmt::format("window quad {} is not a quad (the surface has {})", window_quad,
                                        surface.quad_count()));
  if (infinity_corner < 0 || infinity_corner > 3) throw std::out_of_range("window corner must be 0..3");
  infinity_ = surface.quads()[window_quad][static_cast<std::size_t>(infinity_corner)];

  // Orders at one anchor vertex per chord (the left corner of its first
  // entry side), by one depth-first search from infinity that keeps the
  // running order of every chord along the current tree path.
  const std::size_t n_chords = chords.size();
  Vertex_map<std::vector<std::uint32_t>> anchored(surface.vertex_count());
  for (std::size_t c = 0; c < n_chords; ++c)
    anchored[surface.vertex(chords.darts(c)[0])].push_back(static_cast<std::uint32_t>(c));
  std::vector<int> running(n_chords, 0), anchor(n_chords, 0);
  Vertex_map<char> seen(surface.vertex_count(), 0);
  struct Frame {
    Vertex_id v;
    Dart next;
    std::size_t chord;  // crossed on the tree edge into v
    int sign;
  };
  const Gmap<2>& map = surface.map();
  std::vector<Frame> stack;
  auto enter = [&](Vertex_id v, std::size_t chord, int sign) {
    seen[v] = 1;
    if (sign != 0) running[chord] += sign;
    for (std::uint32_t c : anchored[v]) anchor[c] = running[c];
    stack.push_back({v, surface.dart_at(v), chord, sign});
  };
  enter(infinity_, 0, 0);
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next == null_dart) {
      if (f.sign != 0) running[f.chord] -= f.sign;
      stack.pop_back();
      continue;
    }
    const Dart e = f.next;
    const Dart after = map.alpha(e, 1, 2);
    f.next = after == surface.dart_at(f.v) ? null_dart : after;
    const Vertex_id w = surface.vertex(map.alpha(e, 0));
    if (!seen[w]) enter(w, chords.chord_of(e), crossing_at(chords, e));
  }

  // Every corner order along each chord from its anchor: a step changes the
  // order only where the chord meets itself.
  start_.reserve(n_chords + 1);
  start_.push_back(0);
  orders_.reserve(2 * surface.quad_count());
  for (std::size_t c = 0; c < n_chords; ++c) {
    int left = anchor[c];
    for (std::size_t k = 0; k < chords.length(c); ++k) {
      const Quad_index q = chords.quad(c, k);
      const int s = chords.entry_side(c, k);
      std::array<int, 4> o{};
      o[static_cast<std::size_t>(s)] = left;
      o[static_cast<std::size_t>((s + 1) % 4)] = left - 1;
      const int back = (s + 3) % 4;  // the side from corner s+3 to corner s
      const int step = chords.chord_of(Quad_surface::dart(q, 2 * back)) == c ? chords.crossing_sign(q, back, s) : 0;
      o[static_cast<std::size_t>(back)] = left + step;
      o[static_cast<std::size_t>((s + 2) % 4)] = left + step - 1;
      orders_.push_back(o);
      left = o[static_cast<std::size_t>(back)];
    }
    if (left != anchor[c]) throw std::logic_error("Window_orders: chord orders do not close up");
    start_.push_back(orders_.size());
  }
}

Vertex_map<int> Window_orders::region_orders(const Quad_surface& surface, const Chords& chords, std::size_t c) const {
  Vertex_map<int> order(surface.vertex_count(), 0);
  Vertex_map<char> seen(surface.vertex_count(), 0);
  std::vector<Vertex_id> queue{infinity_};
  seen[infinity_] = 1;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Vertex_id v = queue[i];
    for_each_edge_at(surface, v, [&](Dart e, Vertex_id w) {
      if (seen[w]) return;
      seen[w] = 1;
      order[w] = order[v] + (chords.chord_of(e) == c ? crossing_at(chords, e) : 0);
      queue.push_back(w);
    });
  }
  return order;
}

}  // namespace hexcomb
