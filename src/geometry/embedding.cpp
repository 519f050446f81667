#include "hexcomb/geometry/embedding.hpp"

#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/geometry/sphere_embedding.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "laplacian.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <span>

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

  Frame(const Vertex_map<Point>& points, const Vertex_map<bool>& fixed) {
    Point lo, hi;
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for (Vertex_id v : points.keys())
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
  void to_unit(Vertex_map<Point>& points) const {
    for (Point& p : points)
      for (std::size_t k = 0; k < 3; ++k) p[k] = (p[k] - centre[k]) / scale;
  }
  void from_unit(Vertex_map<Point>& points) const {
    for (Point& p : points)
      for (std::size_t k = 0; k < 3; ++k) p[k] = p[k] * scale + centre[k];
  }
};

bool all_finite(const Vertex_map<Point>& points) {
  return std::all_of(points.begin(), points.end(),
                     [](const Point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); });
}

Placement_report place_in_unit_frame(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                     const Vertex_map<bool>& fixed, const Placement_options& options);

}  // namespace

Placement_report place_interior_vertices(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                         const Vertex_map<bool>& fixed, const Placement_options& options) {
  const Vertex_map<Point> given = points;
  const Frame frame(points, fixed);
  frame.to_unit(points);
  Placement_report report = place_in_unit_frame(hexes, points, fixed, options);
  frame.from_unit(points);
  // Fixed points go back exactly as given, not through the round trip's rounding.
  for (Vertex_id v : points.keys())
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

using Clock = std::chrono::steady_clock;

// The hexes around each vertex, as compressed lists.
struct Vertex_hexes {
  std::vector<std::size_t> start;
  std::vector<Hex_index> hexes;
  Vertex_hexes(const Hex_map<Hex>& mesh, std::size_t vertex_count) : start(vertex_count + 1, 0) {
    for (const Hex& h : mesh)
      for (Vertex_id v : h) ++start[v.index() + 1];
    for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
    hexes.resize(start.back());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (Hex_index h : mesh.keys())
      for (Vertex_id v : mesh[h]) hexes[next[v.index()]++] = h;
  }
  // The hexes at v.
  std::span<const Hex_index> at(Vertex_id v) const {
    return {hexes.data() + start[v.index()], hexes.data() + start[v.index() + 1]};
  }
};

// The hexes that need the optimisation: inverted, degenerate or below the
// threshold, and with a vertex that may move (the others cannot change).
std::vector<Hex_index> hexes_needing_work(const Hex_map<Hex>& hexes, const Hex_map<double>& sj,
                                          const Vertex_map<bool>& fixed, double threshold) {
  std::vector<Hex_index> needs;
  for (Hex_index h : hexes.keys())
    if ((sj[h] <= 0 || sj[h] < threshold) &&
        std::any_of(hexes[h].begin(), hexes[h].end(), [&](Vertex_id v) { return !fixed[v]; }))
      needs.push_back(h);
  return needs;
}

// A local problem on its own vertex ids: the variables are the free vertices
// of the chosen hexes, its hexes every hex with a variable vertex (the only
// ones a move changes), every other vertex of these hexes fixed.  Local ids
// follow the mesh's order, so the whole mesh as a local problem is the mesh.
struct Local_problem {
  Vertex_map<Vertex_id> vertex;  // local id -> mesh id
  Hex_map<Hex_index> hex;        // local hex -> mesh hex
  Hex_map<Hex> hexes;
  Vertex_map<Point> points;
  Vertex_map<bool> fixed;

  Local_problem(const Hex_map<Hex>& mesh, const Vertex_map<Point>& mesh_points, const Vertex_map<bool>& mesh_fixed,
                const Vertex_hexes& around, const Hex_map<bool>& chosen_hex) {
    const std::size_t n = mesh_points.size();
    Vertex_map<bool> variable(n, false);
    Hex_map<bool> taken(mesh.size(), false);
    for (Hex_index h : mesh.keys())
      if (chosen_hex[h])
        for (Vertex_id v : mesh[h])
          if (!mesh_fixed[v]) variable[v] = true;
    for (Vertex_id v : vertices(n))
      if (variable[v])
        for (Hex_index h : around.at(v)) taken[h] = true;
    Vertex_map<std::int64_t> local(n, -1);
    for (Hex_index h : mesh.keys())
      if (taken[h]) {
        hex.push_back(h);
        for (Vertex_id v : mesh[h]) local[v] = 0;
      }
    for (Vertex_id v : vertices(n))
      if (local[v] == 0) {
        local[v] = std::int64_t(vertex.size());
        vertex.push_back(v);
        points.push_back(mesh_points[v]);
        fixed.push_back(!variable[v]);
      }
    for (Hex_index h : hex) {
      Hex q;
      for (int i = 0; i < 8; ++i) q[i] = vertex_at(local[mesh[h][i]]);
      hexes.push_back(q);
    }
  }
};

// The chosen hexes grown by rings of hexes sharing a vertex.
void grow(Hex_map<bool>& chosen, const Hex_map<Hex>& hexes, const Vertex_hexes& around, std::size_t rings) {
  std::vector<Hex_index> front;
  for (Hex_index h : hexes.keys())
    if (chosen[h]) front.push_back(h);
  for (std::size_t ring = 0; ring < rings && !front.empty(); ++ring) {
    std::vector<Hex_index> next;
    for (Hex_index h : front)
      for (Vertex_id v : hexes[h])
        for (Hex_index g : around.at(v))
          if (!chosen[g]) chosen[g] = true, next.push_back(g);
    front = std::move(next);
  }
}

bool worse(const Quality_summary& a, const Quality_summary& b) {
  if (a.inverted != b.inverted) return a.inverted > b.inverted;
  return a.min < b.min;
}

// Untangles, then raises the minimum of, one local problem; its result goes
// back to the mesh unless it is worse there than what it started from.
// Returns whether a pass ran out of time.
bool optimise(Local_problem& problem, Vertex_map<Point>& points, Hex_map<double>& sj, Untangle_options limits) {
  const Quality_summary before = summarize_quality(sj, problem.hex.values());
  // Two interior vertices with the same neighbours (a pillow layer, for
  // one) get the same harmonic position, and every symmetric energy keeps
  // them together: a small fixed-seed jitter lets the untangler separate them.
  double edge_sum = 0;
  std::size_t edge_count = 0;
  for (const Hex& h : problem.hexes)
    for (const auto& e : reference_hex::edges) {
      const Point& a = problem.points[h[e[0]]];
      const Point& b = problem.points[h[e[1]]];
      edge_sum += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), ++edge_count;
    }
  const double amplitude = 1e-3 * edge_sum / double(edge_count);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
  for (Vertex_id v : problem.points.keys())
    if (!problem.fixed[v])
      for (double& x : problem.points[v]) x += jitter(rng);
  const Untangle_report untangling = untangle(problem.hexes, problem.points, problem.fixed, limits);
  const Untangle_report ascent = maximize_min_scaled_jacobian(problem.hexes, problem.points, problem.fixed, limits);
  const bool out_of_time = untangling.time_limit_reached || ascent.time_limit_reached;
  if (worse(ascent.after, before)) return out_of_time;
  for (Vertex_id v : problem.vertex.keys())
    if (!problem.fixed[v]) points[problem.vertex[v]] = problem.points[v];
  const Hex_map<double> after = scaled_jacobians(problem.hexes, problem.points);
  for (Hex_index h : problem.hex.keys()) sj[problem.hex[h]] = after[h];
  return out_of_time;
}

Placement_report place_in_unit_frame(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                     const Vertex_map<bool>& fixed, const Placement_options& options) {
  const auto start = Clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit_seconds));
  Placement_report report;
  {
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
  }
  report.harmonic_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  Hex_map<double> sj = scaled_jacobians(hexes, points);
  report.harmonic = summarize_quality(sj);
  if (options.optimise) {
    std::optional<Vertex_hexes> around;
    std::size_t rings = options.rings;
    std::vector<Hex_index> needs = hexes_needing_work(hexes, sj, fixed, options.quality_threshold);
    while (!needs.empty()) {
      const double remaining = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (remaining <= 0) {
        report.time_limit_reached = true;
        break;
      }
      if (!around) around.emplace(hexes, points.size());
      Hex_map<bool> chosen(hexes.size(), false);
      for (Hex_index h : needs) chosen[h] = true;
      grow(chosen, hexes, *around, rings);
      if (double(std::count(chosen.begin(), chosen.end(), true)) >= options.whole_mesh_fraction * double(hexes.size()))
        chosen.assign(hexes.size(), true), report.whole_mesh = true;
      Local_problem problem(hexes, points, fixed, *around, chosen);
      ++report.local_problems;
      report.optimised_hexes = std::max(report.optimised_hexes, problem.hexes.size());
      Untangle_options limits = options.untangle;
      limits.time_limit_seconds = remaining / 2;
      if (optimise(problem, points, sj, limits)) report.time_limit_reached = true;
      if (report.whole_mesh || report.time_limit_reached) break;
      // Inverted hexes left had too little room: give them more.  Hexes that
      // are only low stay as the problem left them (more room raises them a
      // little at a much higher cost: a sharp corner of the boundary keeps
      // its low hexes however much of the mesh moves).
      needs = hexes_needing_work(hexes, sj, fixed, options.quality_threshold);
      if (std::none_of(needs.begin(), needs.end(), [&](Hex_index h) { return sj[h] <= 0; })) break;
      rings *= 2;
    }
  }
  report.final = summarize_quality(sj);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace

Placement_report place_interior_vertices(Hex_mesh& mesh, const Placement_options& options) {
  const Quad_soup boundary = mesh.boundary();
  Vertex_map<bool> fixed(mesh.vertex_count(), false);
  for (const Quad& q : boundary.quads)
    for (Vertex_id v : q) fixed[v] = true;
  Vertex_map<Point> points = mesh.points();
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
