#include "hexcomb/geometry/sphere_embedding.hpp"

#include "hex_frames.hpp"
#include "laplacian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hexcomb::geometry {

namespace {
using namespace detail;

Point lift(const Point& plane, double dilation) {
  const double u = plane[0] * dilation, v = plane[1] * dilation, r2 = u * u + v * v;
  return {2 * u / (r2 + 1), 2 * v / (r2 + 1), (r2 - 1) / (r2 + 1)};
}

double signed_volume(const Quad_soup& s, const Vertex_map<Point>& p) {
  double v = 0;
  for (const Quad& q : s.quads)
    for (int i = 1; i < 3; ++i) v += det(p[q[0]], p[q[i]], p[q[i + 1]]);
  return v / 6;
}
}  // namespace

Vertex_map<Point> sphere_embedding(const Quad_soup& surface) {
  const std::size_t n = surface.vertex_count;
  Vertex_map<Point> points(n, Point{0, 0, 0});
  if (surface.quads.empty()) return points;
  Adjacency adjacency(n);
  for (const Quad& q : surface.quads)
    for (int i = 0; i < 4; ++i) {
      adjacency[q[i]].push_back(q[(i + 1) % 4]);
      adjacency[q[(i + 1) % 4]].push_back(q[i]);
    }
  for (auto& a : adjacency) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  // The first quad is the outer face, on the unit square's corners.
  Vertex_map<bool> fixed(n, false);
  const Quad& outer = surface.quads[Quad_index(0)];
  for (int i = 0; i < 4; ++i) {
    fixed[outer[i]] = true;
    points[outer[i]] = {std::cos(i * M_PI / 2), std::sin(i * M_PI / 2), 0};
  }
  if (!solve_harmonic(adjacency, fixed, points, std::numeric_limits<std::size_t>::max()))
    throw std::invalid_argument(surface.source + ": the surface graph is not connected");

  Vertex_map<bool> used(n, false);
  for (const Quad& q : surface.quads)
    for (Vertex_id v : q) used[v] = true;
  auto mean_height = [&](double dilation) {
    double z = 0;
    std::size_t count = 0;
    for (Vertex_id v : used.keys())
      if (used[v]) z += lift(points[v], dilation)[2], ++count;
    return z / double(count);
  };
  // The mean height grows from -1 to 1 with the dilation.
  double lo = -40, hi = 40;
  for (int it = 0; it < 200; ++it) {
    const double mid = (lo + hi) / 2;
    (mean_height(std::exp(mid)) < 0 ? lo : hi) = mid;
  }
  const double dilation = std::exp((lo + hi) / 2);
  for (Vertex_id v : used.keys())
    if (used[v]) points[v] = lift(points[v], dilation);
  if (signed_volume(surface, points) < 0)
    for (Point& p : points) p[0] = -p[0];
  return points;
}

}  // namespace hexcomb::geometry
