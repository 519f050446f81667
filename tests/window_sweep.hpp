// The window-independence sweep shared by the default and the long chord
// tests: every window quad, every corner of it holding infinity.
#pragma once

#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/point_type.hpp"
#include "hexcomb/surface/window.hpp"

#include <optional>
#include <vector>

namespace hexcomb::test {

struct Window_sweep {
  std::size_t two_point_chords = 0;  // chords with exactly two self-intersections
  bool independent = true;           // their type never changed with the window
  bool crossing_patterns = true;     // every point showed orders (i, i+1, i+2, i+1)
};

inline Window_sweep sweep_windows(const Quad_surface& s) {
  const Chords chords(s);
  std::vector<std::optional<Point_type>> type(chords.size());
  Window_sweep out;
  for (Quad_index q : s.quad_indices())
    for (int corner = 0; corner < 4; ++corner) {
      const Window_orders w(s, chords, q, corner);
      for (std::size_t c = 0; c < chords.size(); ++c) {
        const auto points = self_intersection_points(chords, w, c);
        for (const auto& p : points) out.crossing_patterns = out.crossing_patterns && has_crossing_pattern(p.orders);
        if (points.size() != 2) continue;
        const Point_type t = point_type(points[0], points[1]);
        if (!type[c]) type[c] = t;
        else if (*type[c] != t) out.independent = false;
      }
    }
  for (const auto& t : type) out.two_point_chords += t.has_value();
  return out;
}

}  // namespace hexcomb::test
