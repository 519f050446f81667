#include "hexcomb/geometry/untangle.hpp"

#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "hex_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

namespace hexcomb::geometry {

namespace {

using namespace detail;
using Clock = std::chrono::steady_clock;

// Signed volume with each face fanned from its centroid.  Both hexes at an
// interior face use the same triangles, so the sum over a mesh is the volume
// bounded by its boundary, however tangled the interior is.
double signed_volume(const Hex_points& p) {
  double v = 0;
  for (const auto& f : reference_hex::faces) {
    Vec m{0, 0, 0};
    for (int i : f) m = add(m, scale(p[i], 0.25));
    for (int i = 0; i < 4; ++i) v += det(m, p[f[i]], p[f[(i + 1) % 4]]);
  }
  return v / 6;
}

// The length that makes the reference cube's volume the mean hex volume.
double reference_length(const Hex_map<Hex>& hexes, const Vertex_map<Point>& points) {
  double volume = 0, edges = 0;
  for (const Hex& h : hexes) {
    const Hex_points p = hex_points(h, points);
    volume += signed_volume(p);
    for (int c = 0; c < 4; ++c) edges += norm(sub(p[c], p[(c + 1) % 4])) + norm(sub(p[c], p[c + 4]));
  }
  if (volume > 0) return std::cbrt(volume / double(hexes.size()));
  return edges / (8.0 * double(hexes.size()));
}

// The free vertices as one vector of unknowns, in units of the reference
// length, and which of the 9 frames of each hex they can change.
struct Free_vertices {
  const Hex_map<Hex>& hexes;
  Vertex_map<Point>& points;
  Vertex_map<std::int64_t> index;  // variable block of each vertex, -1 when fixed
  std::size_t blocks = 0;
  double length = 1;
  std::vector<bool> movable;  // per frame_use(hex, frame): some vertex of the frame is free
  static std::size_t frame_use(Hex_index h, int f) { return 9 * h.index() + static_cast<std::size_t>(f); }

  Free_vertices(const Hex_map<Hex>& h, Vertex_map<Point>& p, const Vertex_map<bool>& fixed)
      : hexes(h), points(p), index(p.size(), -1), length(reference_length(h, p)), movable(9 * h.size(), false) {
    for (const Hex& hex : hexes)
      for (Vertex_id v : hex)
        if (!fixed[v] && index[v] < 0) index[v] = std::int64_t(blocks++);
    for (Hex_index hx : hexes.keys())
      for (int f = 0; f < 9; ++f)
        for (int i = 0; i < 8; ++i)
          for (int k = 0; k < 3; ++k)
            if (frame_weights[f][k][i] != 0 && index[hexes[hx][i]] >= 0) movable[frame_use(hx, f)] = true;
  }
  std::vector<double> gather() const {
    std::vector<double> x(3 * blocks);
    for (Vertex_id v : index.keys())
      if (index[v] >= 0)
        for (int k = 0; k < 3; ++k) x[3 * std::size_t(index[v]) + k] = points[v][k] / length;
    return x;
  }
  void set(const std::vector<double>& x) {
    for (Vertex_id v : index.keys())
      if (index[v] >= 0)
        for (int k = 0; k < 3; ++k) points[v][k] = x[3 * std::size_t(index[v]) + k] * length;
  }
  // Adds the gradient with respect to frame f's columns to the nodes' blocks.
  void scatter(const Hex& h, int f, const std::array<Vec, 3>& dcol, std::vector<double>& grad) const {
    for (int i = 0; i < 8; ++i) {
      const std::int64_t block = index[h[i]];
      if (block < 0) continue;
      for (int k = 0; k < 3; ++k)
        if (double wi = frame_weights[f][k][i]; wi != 0)
          for (int j = 0; j < 3; ++j) grad[3 * std::size_t(block) + j] += wi * dcol[k][j];
    }
  }
  // The hex's nodes in reference units.
  Hex_points scaled_points(const Hex& h) const {
    Hex_points p = hex_points(h, points);
    for (auto& q : p) q = scale(q, 1 / length);
    return p;
  }
};

struct Elliptic_energy {
  Free_vertices& vars;
  double eps = 1;
  double volume_weight = 0.1;
  double min_det = 0;  // of the last evaluation over movable frames, in reference units

  static double chi(double d, double e) { return (d + std::sqrt(e * e + d * d)) / 2; }
  void set(const std::vector<double>& x) { vars.set(x); }

  double operator()(const std::vector<double>& x, std::vector<double>* grad) {
    set(x);
    if (grad) std::fill(grad->begin(), grad->end(), 0.0);
    double energy = 0;
    min_det = std::numeric_limits<double>::max();
    for (Hex_index hx : vars.hexes.keys()) {
      const Hex& h = vars.hexes[hx];
      const Hex_points p = vars.scaled_points(h);
      for (int f = 0; f < 9; ++f) {
        // A frame on fixed vertices only is a constant, and a large one when
        // the boundary makes it degenerate: leaving it out keeps the
        // convergence tests meaningful.
        if (!vars.movable[Free_vertices::frame_use(hx, f)]) continue;
        const auto [a, b, c] = frame(p, f);
        const double tr = dot(a, a) + dot(b, b) + dot(c, c);
        const double d = det(a, b, c);
        min_det = std::min(min_det, d);
        const double root = std::sqrt(eps * eps + d * d);
        const double ch = (d + root) / 2, dch = ch / root;
        const double c23 = std::cbrt(ch * ch);
        const double w = volume_weight;
        energy += (1 - w) * tr / (3 * c23) + w * (d * d + 1) / (2 * ch);
        if (!grad) continue;
        const double de_dtr = (1 - w) / (3 * c23);
        const double de_dd = -(1 - w) * tr * 2 / (9 * c23 * ch) * dch + w * (2 * d * ch - (d * d + 1) * dch) / (2 * ch * ch);
        vars.scatter(h, f,
                     {add(scale(a, 2 * de_dtr), scale(cross(b, c), de_dd)), add(scale(b, 2 * de_dtr), scale(cross(c, a), de_dd)),
                      add(scale(c, 2 * de_dtr), scale(cross(a, b), de_dd))},
                     *grad);
      }
    }
    return energy;
  }
};

// -softmin_beta of the normalised frame determinants (the quantities whose
// minimum is the scaled Jacobian): minimising it raises the worst frames of
// the whole mesh together, which single-vertex moves cannot do when the
// worst hexes share vertices.
struct Soft_min_energy {
  Free_vertices& vars;
  double beta = 20;
  void set(const std::vector<double>& x) { vars.set(x); }

  double operator()(const std::vector<double>& x, std::vector<double>* grad) {
    set(x);
    if (grad) std::fill(grad->begin(), grad->end(), 0.0);
    struct Term {
      Hex_index hex;
      int f;
      double value;
      std::array<Vec, 3> dvalue;
    };
    std::vector<Term> terms;
    double low = std::numeric_limits<double>::max();
    for (Hex_index hx : vars.hexes.keys()) {
      const Hex_points p = vars.scaled_points(vars.hexes[hx]);
      for (int f = 0; f < 9; ++f) {
        if (!vars.movable[Free_vertices::frame_use(hx, f)]) continue;
        const auto col = frame(p, f);
        const double la = norm(col[0]), lb = norm(col[1]), lc = norm(col[2]);
        if (!(la > 0 && lb > 0 && lc > 0)) return std::numeric_limits<double>::infinity();
        const double value = det(col[0], col[1], col[2]) / (la * lb * lc);
        // d(det / (|a||b||c|)) / da = (b x c) / (|a||b||c|) - value a / |a|^2, and so on.
        const double l = la * lb * lc;
        terms.push_back({hx, f, value,
                         {sub(scale(cross(col[1], col[2]), 1 / l), scale(col[0], value / (la * la))),
                          sub(scale(cross(col[2], col[0]), 1 / l), scale(col[1], value / (lb * lb))),
                          sub(scale(cross(col[0], col[1]), 1 / l), scale(col[2], value / (lc * lc)))}});
        low = std::min(low, value);
      }
    }
    double sum = 0;
    for (const Term& t : terms) sum += std::exp(-beta * (t.value - low));
    if (grad)
      for (const Term& t : terms) {
        const double w = -std::exp(-beta * (t.value - low)) / sum;
        vars.scatter(vars.hexes[t.hex], t.f, {scale(t.dvalue[0], w), scale(t.dvalue[1], w), scale(t.dvalue[2], w)}, *grad);
      }
    return std::log(sum) / beta - low;
  }
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

// Limited-memory BFGS with a backtracking Armijo line search.
template <class F>
void minimize_lbfgs(F& f, std::vector<double>& x, std::size_t max_iterations, Clock::time_point deadline) {
  constexpr std::size_t memory = 10;
  std::deque<std::pair<std::vector<double>, std::vector<double>>> history;  // (s, y)
  std::vector<double> g(x.size()), g_new(x.size()), d(x.size()), x_new(x.size());
  double e = f(x, &g);
  for (std::size_t it = 0; it < max_iterations && Clock::now() < deadline; ++it) {
    // Two-loop recursion: d = -H g.
    d = g;
    std::vector<double> alpha(history.size());
    for (std::size_t k = history.size(); k-- > 0;) {
      const auto& [s, y] = history[k];
      alpha[k] = dot(s, d) / dot(y, s);
      for (std::size_t i = 0; i < d.size(); ++i) d[i] -= alpha[k] * y[i];
    }
    double gamma = 1;
    if (!history.empty()) gamma = dot(history.back().first, history.back().second) / dot(history.back().second, history.back().second);
    else {
      // First step: move the fastest vertex by a tenth of the reference length.
      double gmax = 0;
      for (double v : g) gmax = std::max(gmax, std::abs(v));
      if (gmax == 0) return;
      gamma = 0.1 / gmax;
    }
    for (double& v : d) v *= gamma;
    for (std::size_t k = 0; k < history.size(); ++k) {
      const auto& [s, y] = history[k];
      const double beta = dot(y, d) / dot(y, s);
      for (std::size_t i = 0; i < d.size(); ++i) d[i] += (alpha[k] - beta) * s[i];
    }
    for (double& v : d) v = -v;
    double slope = dot(g, d);
    if (!(slope < 0)) {
      history.clear();
      continue;
    }
    double t = 1, e_new = 0;
    bool accepted = false;
    for (int back = 0; back < 40; ++back, t /= 2) {
      for (std::size_t i = 0; i < x.size(); ++i) x_new[i] = x[i] + t * d[i];
      e_new = f(x_new, &g_new);
      if (std::isfinite(e_new) && e_new <= e + 1e-4 * t * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    std::vector<double> s(x.size()), y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) s[i] = x_new[i] - x[i], y[i] = g_new[i] - g[i];
    if (dot(s, y) > 1e-16) {
      history.emplace_back(std::move(s), std::move(y));
      if (history.size() > memory) history.pop_front();
    }
    const bool converged = e - e_new <= 1e-10 * std::abs(e);
    x.swap(x_new);
    g.swap(g_new);
    e = e_new;
    if (converged) break;
  }
  f.set(x);
}

bool better(const Quality_summary& a, const Quality_summary& b) {
  if (a.inverted != b.inverted) return a.inverted < b.inverted;
  return a.min > b.min;
}

}  // namespace

Untangle_report untangle(const Hex_map<Hex>& hexes, Vertex_map<Point>& points, const Vertex_map<bool>& fixed,
                         const Untangle_options& options) {
  Untangle_report report;
  report.before = summarize_quality(scaled_jacobians(hexes, points));
  report.after = report.before;
  if (hexes.empty()) return report;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.time_limit_seconds));
  Free_vertices vars(hexes, points, fixed);
  if (vars.blocks == 0) return report;
  const Vertex_map<Point> original = points;
  Elliptic_energy energy{vars};
  std::vector<double> x = vars.gather();
  energy(x, nullptr);
  energy.eps = energy.min_det < 0 ? std::max(1e-3, -2 * energy.min_det) : 1e-3;
  double e_prev = energy(x, nullptr);
  for (; report.steps < options.max_steps; ++report.steps) {
    if (Clock::now() >= deadline) {
      report.time_limit_reached = true;
      break;
    }
    minimize_lbfgs(energy, x, options.max_iterations, deadline);
    const double e = energy(x, nullptr);
    const double d_min = energy.min_det;
    // The eps update of Garanzha et al.: shrink eps as fast as the energy
    // decrease allows while the worst determinant stays within reach.
    const double sigma = std::max(1 - e / e_prev, 0.1);
    const double mu = (1 - sigma) * Elliptic_energy::chi(d_min, energy.eps);
    const double eps_prev = energy.eps;
    energy.eps = d_min < mu ? std::max(2 * std::sqrt(mu * (mu - d_min)), 1e-12) : 1e-12;
    if (d_min > 0 && std::abs(e - e_prev) <= 1e-6 * e && eps_prev <= 1e-6) break;
    e_prev = energy(x, nullptr);
  }
  energy.set(x);
  const Quality_summary after = summarize_quality(scaled_jacobians(hexes, points));
  if (better(after, report.before)) report.after = after;
  else points = original;
  return report;
}

Untangle_report maximize_min_scaled_jacobian(const Hex_map<Hex>& hexes, Vertex_map<Point>& points,
                                             const Vertex_map<bool>& fixed, const Untangle_options& options) {
  Untangle_report report;
  Hex_map<double> sj = scaled_jacobians(hexes, points);
  report.before = summarize_quality(sj);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.time_limit_seconds));
  // First all free vertices together on the smooth soft minimum, with beta
  // raised so that it tends to the minimum itself; kept only if the exact
  // minimum improved.
  if (Free_vertices vars(hexes, points, fixed); vars.blocks > 0) {
    const Vertex_map<Point> start = points;
    Soft_min_energy energy{vars};
    std::vector<double> x = vars.gather();
    for (double beta : {100.0, 300.0, 1000.0}) {
      energy.beta = beta;
      minimize_lbfgs(energy, x, options.max_iterations, deadline);
    }
    vars.set(x);
    Hex_map<double> moved = scaled_jacobians(hexes, points);
    if (better(summarize_quality(moved), report.before)) sj = std::move(moved);
    else points = start;
  }
  // Then one vertex at a time.
  Vertex_map<std::vector<Hex_index>> incident(points.size());
  for (Hex_index h : hexes.keys())
    for (Vertex_id v : hexes[h]) incident[v].push_back(h);

  // The scaled Jacobians around v, sorted: a move is taken when this list
  // grows in lexicographic order (the worst first) without more hexes that
  // are not positive, so hexes that the fixed boundary makes bad do not
  // block the others.
  auto local_values = [&](Vertex_id v) {
    std::vector<double> values;
    for (Hex_index h : incident[v]) values.push_back(scaled_jacobian(hex_points(hexes[h], points)));
    std::sort(values.begin(), values.end());
    return values;
  };
  auto improves = [](const std::vector<double>& after, const std::vector<double>& before) {
    const auto bad = [](const std::vector<double>& v) { return std::count_if(v.begin(), v.end(), [](double x) { return x <= 0; }); };
    if (bad(after) > bad(before)) return false;
    for (std::size_t i = 0; i < after.size(); ++i) {
      if (after[i] > before[i] + 1e-9) return true;
      if (after[i] < before[i] - 1e-12) return false;
    }
    return false;
  };
  // A smooth stand-in for the local minimum over all frames, for the search
  // direction only: every move is judged by the exact minimum.
  auto soft_min = [&](Vertex_id v) {
    constexpr double beta = 30;
    std::vector<double> values;
    for (Hex_index h : incident[v]) {
      const Hex_points p = hex_points(hexes[h], points);
      for (int f = 0; f < 9; ++f) values.push_back(normalized_det(frame(p, f)));
    }
    const double m = *std::min_element(values.begin(), values.end());
    double sum = 0;
    for (double a : values) sum += std::exp(-beta * (a - m));
    return m - std::log(sum) / beta;
  };
  auto mean_edge = [&](Vertex_id v) {
    double sum = 0;
    int count = 0;
    for (Hex_index h : incident[v]) {
      const Hex_points p = hex_points(hexes[h], points);
      for (int c = 0; c < 4; ++c) sum += norm(sub(p[c], p[(c + 1) % 4])) + norm(sub(p[c], p[c + 4])), count += 2;
    }
    return sum / count;
  };

  double band = 0.05;
  for (; report.steps < options.max_sweeps; ++report.steps) {
    if (Clock::now() >= deadline) {
      report.time_limit_reached = true;
      break;
    }
    const double worst = *std::min_element(sj.begin(), sj.end());
    std::vector<std::pair<double, Vertex_id>> active;
    Vertex_map<bool> seen(points.size(), false);
    for (Hex_index h : hexes.keys())
      if (sj[h] <= worst + band)
        for (Vertex_id v : hexes[h])
          if (!fixed[v] && !seen[v]) seen[v] = true, active.emplace_back(local_values(v).front(), v);
    std::sort(active.begin(), active.end());
    bool improved = false;
    for (auto [unused, v] : active) {
      (void)unused;
      const std::vector<double> before = local_values(v);
      const double step0 = mean_edge(v);
      const Point home = points[v];
      Vec grad{0, 0, 0};
      const double h = 1e-5 * step0;
      for (int k = 0; k < 3; ++k) {
        points[v][k] = home[k] + h;
        const double up = soft_min(v);
        points[v][k] = home[k] - h;
        const double down = soft_min(v);
        points[v][k] = home[k];
        grad[k] = (up - down) / (2 * h);
      }
      const double length = norm(grad);
      if (!(length > 0)) continue;
      const Vec dir = scale(grad, 1 / length);
      bool moved = false;
      for (double t = 0.25 * step0; t > 1e-6 * step0; t /= 2) {
        points[v] = add(home, scale(dir, t));
        if (improves(local_values(v), before)) {
          moved = true;
          break;
        }
      }
      if (!moved) {
        points[v] = home;
        continue;
      }
      improved = true;
      for (Hex_index hx : incident[v]) sj[hx] = scaled_jacobian(hex_points(hexes[hx], points));
    }
    // Widen the active set when its vertices are stuck, narrow it again
    // after progress so that the sweeps stay on the worst hexes.
    if (!improved) {
      if (band >= 2) break;
      band *= 2;
    } else {
      band = std::max(0.05, band / 2);
    }
  }
  report.after = summarize_quality(sj);
  return report;
}

}  // namespace hexcomb::geometry
