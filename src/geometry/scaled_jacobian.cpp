#include "hexcomb/geometry/scaled_jacobian.hpp"

#include "hex_frames.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <algorithm>
#include <limits>

namespace hexcomb::geometry {

Hex_points hex_points(const Hex& hex, const Vertex_map<Point>& points) {
  Hex_points p;
  for (int i = 0; i < 8; ++i) p[i] = points.at(hex[i]);
  return p;
}

double scaled_jacobian(const Hex_points& p) {
  using namespace detail;
  // Verdict calls a hex with a zero-length edge degenerate; an edge shorter
  // than 1e-9 of the hex's longest is collapsed too, else rounding alone
  // would decide the sign of its corners.
  double longest = 0;
  for (const auto& e : reference_hex::edges) longest = std::max(longest, length(sub(p[e[0]], p[e[1]])));
  const double tiny = std::max(1e-9 * longest, std::numeric_limits<double>::min());
  double worst = std::numeric_limits<double>::max();
  for (int f = 0; f < 9; ++f) {
    const auto [a, b, c] = frame(p, f);
    const double la = length(a), lb = length(b), lc = length(c);
    if (!(la > tiny && lb > tiny && lc > tiny)) return 0;
    // The determinant of the unit vectors, not of the edges over their
    // lengths' product: a uniformly scaled hex (by 1e200 or 1e-200) keeps its
    // value instead of overflowing to a degenerate 0.
    worst = std::min(worst, det(scale(a, 1 / la), scale(b, 1 / lb), scale(c, 1 / lc)));
  }
  // Hadamard bounds the value by 1; only rounding can exceed it.
  return std::clamp(worst, -1.0, 1.0);
}

Hex_map<double> scaled_jacobians(const Hex_map<Hex>& hexes, const Vertex_map<Point>& points) {
  Hex_map<double> sj(hexes.size());
  for (Hex_index h : hexes.keys()) sj[h] = scaled_jacobian(hex_points(hexes[h], points));
  return sj;
}

}  // namespace hexcomb::geometry
