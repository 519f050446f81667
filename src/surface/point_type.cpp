#include "hexcomb/surface/point_type.hpp"

#include <algorithm>

namespace hexcomb {

std::vector<Self_intersection_point> self_intersection_points(const Chords& chords, const Window_orders& window,
                                                              std::size_t c) {
  std::vector<Self_intersection_point> out;
  for (Quad_index q : chords.self_intersections(c)) {
    Self_intersection_point p;
    p.chord = c;
    p.quad = q;
    p.steps = chords.steps_in(q);
    p.orders = window.corner_orders(c, p.steps[0]);
    p.minimum_order = *std::min_element(p.orders.begin(), p.orders.end());
    out.push_back(p);
  }
  return out;
}

bool has_crossing_pattern(const std::array<int, 4>& o) {
  for (std::size_t s = 0; s < 4; ++s) {
    const int i = o[s];
    if (o[(s + 1) % 4] == i + 1 && o[(s + 2) % 4] == i + 2 && o[(s + 3) % 4] == i + 1) return true;
  }
  return false;
}

const char* to_string(Point_type t) { return t == Point_type::identical ? "identical" : "distinct"; }

const char* to_string(Surface_class c) {
  switch (c) {
    case Surface_class::disk: return "disk";
    case Surface_class::orientable_sweep: return "orientable_sweep";
    case Surface_class::non_orientable: return "non_orientable";
    case Surface_class::needs_partner: return "needs_partner";
    case Surface_class::needs_decomposition: return "needs_decomposition";
  }
  return "?";
}

Surface_class surface_class(const std::vector<int>& m) {
  if (m.empty()) return Surface_class::disk;
  if (m.size() % 2 == 1) return Surface_class::needs_partner;
  if (m.size() > 2) return Surface_class::needs_decomposition;
  return point_type(m[0], m[1]) == Point_type::identical ? Surface_class::orientable_sweep : Surface_class::non_orientable;
}

Surface_class surface_class(const std::vector<Self_intersection_point>& points) {
  std::vector<int> m;
  for (const auto& p : points) m.push_back(p.minimum_order);
  return surface_class(m);
}

}  // namespace hexcomb
