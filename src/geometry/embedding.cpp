#include "hexcomb/geometry/embedding.hpp"

#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/geometry/sphere_embedding.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "laplacian.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace hexcomb::geometry {

namespace {

// An affine change of frame x -> (x - centre) / scale that puts the fixed
// points in [-1, 1]^3.  The solve, the jitter and the energies then work on
// numbers of order 1 whatever the input's units: boundaries at 1e200, or with
// 1e200 and 2 side by side, overflow nowhere.  Computed without overflow
// (midpoints as halves, not sums).
struct Frame {
  Point centre{0, 0, 0};
  double scale = 1;

  Frame(const std::vector<Point>& points, const std::vector<bool>& fixed) {
    Point lo, hi;
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for (std::size_t v = 0; v < points.size(); ++v)
      if (fixed[v])
        for (std::size_t k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], points[v][k]);
          hi[k] = std::max(hi[k], points[v][k]);
        }
    if (!(lo[0] <= hi[0])) return;  // nothing fixed
    double half_extent = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      centre[k] = lo[k] / 2 + hi[k] / 2;
      half_extent = std::max(half_extent, hi[k] / 2 - lo[k] / 2);
    }
    if (half_extent > 0 && std::isfinite(half_extent)) scale = half_extent;
  }
  void to_unit(std::vector<Point>& points) const {
    for (Point& p : points)
      for (std::size_t k = 0; k < 3; ++k) p[k] = (p[k] - centre[k]) / scale;
  }
  void from_unit(std::vector<Point>& points) const {
    for (Point& p : points)
      for (std::size_t k = 0; k < 3; ++k) p[k] = p[k] * scale + centre[k];
  }
};

bool all_finite(const std::vector<Point>& points) {
  return std::all_of(points.begin(), points.end(),
                     [](const Point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); });
}

Placement_report place_in_unit_frame(const std::vector<Hex>& hexes, std::vector<Point>& points,
                                     const std::vector<bool>& fixed, const Placement_options& options);

}  // namespace

Placement_report place_interior_vertices(const std::vector<Hex>& hexes, std::vector<Point>& points,
                                         const std::vector<bool>& fixed, const Placement_options& options) {
  const std::vector<Point> given = points;
  const Frame frame(points, fixed);
  frame.to_unit(points);
  Placement_report report = place_in_unit_frame(hexes, points, fixed, options);
  frame.from_unit(points);
  // Fixed points go back exactly as given, not through the round trip's rounding.
  for (std::size_t v = 0; v < points.size(); ++v)
    if (fixed[v]) points[v] = given[v];
  if (!all_finite(points)) {
    // Never hand out a coordinate that is not a number: keep the positions
    // the caller gave, and say so.
    points = given;
    report.undone = true;
    report.final = summarize_quality(scaled_jacobians(hexes, points));
  }
  return report;
}

namespace {

Placement_report place_in_unit_frame(const std::vector<Hex>& hexes, std::vector<Point>& points,
                                     const std::vector<bool>& fixed, const Placement_options& options) {
  const auto start = std::chrono::steady_clock::now();
  Placement_report report;
  detail::Adjacency adjacency(points.size());
  for (const Hex& h : hexes)
    for (const auto& e : reference_hex::edges) {
      adjacency[h[e[0]]].push_back(h[e[1]]);
      adjacency[h[e[1]]].push_back(h[e[0]]);
    }
  for (auto& a : adjacency) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  detail::solve_harmonic(adjacency, fixed, points);
  report.harmonic = summarize_quality(scaled_jacobians(hexes, points));
  report.final = report.harmonic;
  if (options.optimise && !hexes.empty()) {
    // Two interior vertices with the same neighbours (a pillow layer, for
    // one) get the same harmonic position, and every symmetric energy keeps
    // them together: a small fixed-seed jitter lets the untangler separate them.
    double edge_sum = 0;
    std::size_t edge_count = 0;
    for (std::size_t v = 0; v < adjacency.size(); ++v)
      for (Vertex_id w : adjacency[v]) {
        const Point& a = points[v];
        const Point& b = points[w];
        edge_sum += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), ++edge_count;
      }
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-1e-3 * edge_sum / double(edge_count), 1e-3 * edge_sum / double(edge_count));
    for (std::size_t v = 0; v < points.size(); ++v)
      if (!fixed[v] && !adjacency[v].empty())
        for (double& x : points[v]) x += jitter(rng);
    report.untangle = untangle(hexes, points, fixed, options.untangle);
    report.ascent = maximize_min_scaled_jacobian(hexes, points, fixed, options.untangle);
    report.final = report.ascent.after;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace

Placement_report place_interior_vertices(Hex_mesh& mesh, const Placement_options& options) {
  const Quad_soup boundary = mesh.boundary();
  std::vector<bool> fixed(mesh.vertex_count(), false);
  for (const Quad& q : boundary.quads)
    for (Vertex_id v : q) fixed[v] = true;
  std::vector<Point> points = mesh.points();
  const bool on_sphere = !mesh.has_points();
  if (on_sphere) {
    Quad_soup surface = boundary;
    surface.vertex_count = mesh.vertex_count();
    points = sphere_embedding(surface);
  }
  Placement_report report = place_interior_vertices(mesh.hexes(), points, fixed, options);
  report.boundary_on_sphere = on_sphere;
  mesh.set_points(std::move(points));
  return report;
}

}  // namespace hexcomb::geometry
