#include "hexcomb/io/chord_svg.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/kernel/handle_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexcomb::io {

using Xy = std::array<double, 2>;

namespace {

Xy operator+(Xy a, Xy b) { return {a[0] + b[0], a[1] + b[1]}; }
Xy operator-(Xy a, Xy b) { return {a[0] - b[0], a[1] - b[1]}; }
Xy operator*(double s, Xy a) { return {s * a[0], s * a[1]}; }
Xy mid(Xy a, Xy b) { return 0.5 * (a + b); }

}  // namespace

Vertex_map<Xy> window_layout(const Quad_surface& surface, Quad_index window_quad) {
  const std::size_t n = surface.vertex_count();
  Vertex_map<std::vector<Vertex_id>> neighbours(n);
  for (Vertex_id v : vertices(n)) for_each_edge_at(surface, v, [&](Dart, Vertex_id w) { neighbours[v].push_back(w); });
  Vertex_map<Xy> xy(n, Xy{0, 0});
  Vertex_map<char> fixed(n, 0);
  const Quad& w = surface.quads()[window_quad];
  // Clockwise in the plane: the window is the outer face, seen from the other
  // quads' side, so they come out counter-clockwise.
  for (std::size_t k = 0; k < 4; ++k) {
    const double angle = std::numbers::pi * (1.25 - 0.5 * static_cast<double>(k));
    xy[w[k]] = {std::sqrt(2.0) * std::cos(angle), std::sqrt(2.0) * std::sin(angle)};
    fixed[w[k]] = 1;
  }
  const double omega = 1.7;
  for (int iteration = 0; iteration < 20000; ++iteration) {
    double change = 0;
    for (Vertex_id v : vertices(n)) {
      if (fixed[v]) continue;
      Xy mean{0, 0};
      for (Vertex_id u : neighbours[v]) mean = mean + xy[u];
      mean = (1.0 / static_cast<double>(neighbours[v].size())) * mean;
      const Xy next = xy[v] + omega * (mean - xy[v]);
      change = std::max(change, std::abs(next[0] - xy[v][0]) + std::abs(next[1] - xy[v][1]));
      xy[v] = next;
    }
    if (change < 1e-12) break;
  }
  return xy;
}

namespace {

const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                               "#17becf", "#e377c2", "#8c564b", "#bcbd22", "#7f7f7f"};

// Pixel coordinates: layout square [-1, 1]^2, detours out to 1.35, y down.
struct Frame {
  double scale, ox, oy;
  Xy operator()(Xy p) const { return {ox + scale * p[0], oy - scale * p[1]}; }
};

// A closed centripetal Catmull-Rom spline through the points, as an SVG path
// (the centripetal knots avoid the loops and overshoots of the uniform one
// where consecutive points are unevenly spaced).
std::string closed_spline(const std::vector<Xy>& p, const Frame& f) {
  const std::size_t n = p.size();
  auto at = [&](std::size_t i) { return f(p[i % n]); };
  auto knot = [](Xy a, Xy b) { return std::max(1e-9, std::sqrt(std::hypot(b[0] - a[0], b[1] - a[1]))); };
  std::string d = fmt::format("M{:.2f},{:.2f}", at(0)[0], at(0)[1]);
  for (std::size_t i = 0; i < n; ++i) {
    const Xy p0 = at(i + n - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    const double d1 = knot(p0, p1), d2 = knot(p1, p2), d3 = knot(p2, p3);
    const Xy c1 = (1.0 / (3 * d1 * (d1 + d2))) * ((d1 * d1) * p2 - (d2 * d2) * p0 + (2 * d1 * d1 + 3 * d1 * d2 + d2 * d2) * p1);
    const Xy c2 = (1.0 / (3 * d3 * (d3 + d2))) * ((d3 * d3) * p1 - (d2 * d2) * p3 + (2 * d3 * d3 + 3 * d3 * d2 + d2 * d2) * p2);
    d += fmt::format(" C{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}", c1[0], c1[1], c2[0], c2[1], p2[0], p2[1]);
  }
  return d + " Z";
}

struct Picture {
  const Quad_surface& s;
  const Chord_analysis& a;
  Vertex_map<Xy> xy;
  Quad_index window;
  int corner;

  Xy corner_xy(Quad_index q, int k) const { return xy[s.quads()[q][static_cast<std::size_t>(((k % 4) + 4) % 4)]]; }
  Xy side_mid(Quad_index q, int side) const { return mid(corner_xy(q, side), corner_xy(q, side + 1)); }
  Xy center(Quad_index q) const {
    return 0.25 * (corner_xy(q, 0) + corner_xy(q, 1) + corner_xy(q, 2) + corner_xy(q, 3));
  }
  // Where the window's two segments cross, out beyond its corner opposite infinity.
  Xy window_crossing() const { return 1.3 * corner_xy(window, corner + 2); }
  // The points a chord passes in quad q, entering through side `entry`.
  void step_points(Quad_index q, int entry, std::vector<Xy>& out) const {
    out.push_back(side_mid(q, entry));
    if (q != window) {
      out.push_back(center(q));
      return;
    }
    // Around the outside, on the side away from the infinity corner: the
    // segment of sides {c, c+2} passes corners c+1 and c+2, that of sides
    // {c+1, c+3} corners c+2 and c+3.
    const bool through_c = (entry - corner + 4) % 2 == 0;
    const int first = through_c ? corner + 1 : corner + 2;
    const int exit = entry + 2;
    const bool forward = ((entry - corner + 4) % 4) == (through_c ? 0 : 1);
    const int k1 = forward ? first : first + 1, k2 = forward ? first + 1 : first;
    out.push_back(1.2 * side_mid(q, entry));
    out.push_back(1.3 * corner_xy(q, k1));
    out.push_back(1.3 * corner_xy(q, k2));
    out.push_back(1.2 * side_mid(q, exit));
  }
  Xy point_xy(Quad_index q) const { return q == window ? window_crossing() : center(q); }
};

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

}  // namespace

void write_chord_svg(std::ostream& out, const Quad_surface& s, const Chord_analysis& a, const Chord_svg_options& o) {
  if (!a.window) throw std::invalid_argument("write_chord_svg: the chord picture needs a window (a sphere)");
  const Window_orders& win = *a.window;
  Picture pic{s, a, window_layout(s, win.window_quad()), win.window_quad(), win.infinity_corner()};
  const std::size_t chords = a.chords.size();
  std::size_t labelled = 0;
  if (o.order_chord) labelled = *o.order_chord;
  else
    for (std::size_t c = 1; c < chords; ++c)
      if (a.reports[c].points.size() > a.reports[labelled].points.size()) labelled = c;

  const double legend = 22.0 * static_cast<double>(std::min<std::size_t>(chords, 12) + 2);
  const double width = o.size, height = o.size + legend;
  const Frame f{o.size / 3.4, o.size / 2, legend + o.size / 2};
  out << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"Helvetica, Arial, sans-serif\">\n",
      width, height);
  out << fmt::format("<rect width=\"{:.0f}\" height=\"{:.0f}\" fill=\"white\"/>\n", width, height);
  out << fmt::format("<text x=\"12\" y=\"20\" font-size=\"15\" font-weight=\"bold\">{}: {} quads, {} chords, window quad {}</text>\n",
                     escape(s.name()), s.quad_count(), chords, win.window_quad());

  // Quads (the window is the outer face: its boundary is drawn, not filled).
  out << "<g stroke=\"#9aa5b1\" stroke-width=\"1\" fill=\"#eef2f7\">\n";
  for (Quad_index q : s.quad_indices()) {
    if (q == win.window_quad()) continue;
    std::string points;
    for (int k = 0; k < 4; ++k) {
      const Xy p = f(pic.corner_xy(q, k));
      points += fmt::format("{:.2f},{:.2f} ", p[0], p[1]);
    }
    out << fmt::format("<polygon points=\"{}\"/>\n", points);
  }
  out << "</g>\n";

  // Chords.
  out << "<g fill=\"none\" stroke-width=\"3\" stroke-linejoin=\"round\" opacity=\"0.85\">\n";
  for (std::size_t c = 0; c < chords; ++c) {
    std::vector<Xy> points;
    for (std::size_t k = 0; k < a.chords.length(c); ++k) pic.step_points(a.chords.quad(c, k), a.chords.entry_side(c, k), points);
    out << fmt::format("<path stroke=\"{}\" d=\"{}\"/>\n", palette[c % std::size(palette)], closed_spline(points, f));
  }
  out << "</g>\n";

  // Region orders of one chord, at the vertices (each region holds one vertex).
  if (chords > 0) {
    const Vertex_map<int> orders = win.region_orders(s, a.chords, labelled);
    out << fmt::format("<g font-size=\"12\" fill=\"{}\" text-anchor=\"middle\">\n", palette[labelled % std::size(palette)]);
    for (Vertex_id v : s.vertices()) {
      const Xy p = f(pic.xy[v]);
      out << fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"2\" fill=\"#555\"/>", p[0], p[1]);
      out << fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-weight=\"bold\">{}</text>\n", p[0], p[1] - 5, orders[v]);
    }
    const Xy inf = f(1.45 * pic.corner_xy(win.window_quad(), win.infinity_corner()));
    out << fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">0 (infinity)</text>\n", inf[0], inf[1]);
    out << "</g>\n";
  }

  // Self-intersecting points: for a chord with two, green discs (identical)
  // or red diamonds (distinct); for more, the base points P and Q of the best
  // decomposition's first triple-circuit; every point shows its minimum order.
  out << "<g font-size=\"11\" stroke=\"black\" stroke-width=\"1\">\n";
  for (std::size_t c = 0; c < chords; ++c) {
    const Chord_report& r = a.reports[c];
    std::optional<Point_type> pair;
    if (r.points.size() == 2) pair = point_type(r.points[0], r.points[1]);
    Quad_index base_p = no_quad, base_q = no_quad;
    if (r.circuits.decomposed && !r.circuits.decompositions.empty() && !r.circuits.decompositions[0].triples.empty()) {
      const Triple_circuit& t = r.circuits.decompositions[0].triples[0];
      base_p = t.p;
      base_q = t.q;
      pair = t.type;
    }
    for (const Self_intersection_point& p : r.points) {
      const Xy at = f(pic.point_xy(p.quad));
      const bool base = pair && (r.points.size() == 2 || p.quad == base_p || p.quad == base_q);
      if (base && *pair == Point_type::identical)
        out << fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"7\" fill=\"#2ca02c\"/>", at[0], at[1]);
      else if (base)
        out << fmt::format("<polygon points=\"{0:.2f},{1:.2f} {2:.2f},{3:.2f} {0:.2f},{4:.2f} {5:.2f},{3:.2f}\" fill=\"#d62728\"/>",
                           at[0], at[1] - 8, at[0] + 8, at[1], at[1] + 8, at[0] - 8);
      else
        out << fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4.5\" fill=\"white\"/>", at[0], at[1]);
      std::string label = fmt::format("i={}", p.minimum_order);
      if (r.points.size() > 2 && p.quad == base_p) label = "P " + label;
      if (r.points.size() > 2 && p.quad == base_q) label = "Q " + label;
      out << fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" stroke=\"none\" fill=\"black\">{}</text>\n", at[0] + 8, at[1] + 13,
                         label);
    }
  }
  out << "</g>\n";

  // Legend.
  out << "<g font-size=\"13\">\n";
  for (std::size_t c = 0; c < std::min<std::size_t>(chords, 12); ++c) {
    const Chord_report& r = a.reports[c];
    const double y = 40 + 22.0 * static_cast<double>(c);
    std::string what = to_string(r.surface_class);
    if (r.points.size() == 2) what += fmt::format(" ({} point types)", to_string(point_type(r.points[0], r.points[1])));
    out << fmt::format("<rect x=\"12\" y=\"{:.0f}\" width=\"22\" height=\"5\" fill=\"{}\"/>", y - 5,
                       palette[c % std::size(palette)]);
    out << fmt::format("<text x=\"42\" y=\"{:.0f}\">chord {}: length {}, {} self-intersections, {}{}</text>\n", y, c,
                       a.chords.length(c), r.points.size(), what, c == labelled ? "; numbers: its region orders" : "");
  }
  if (chords > 12) out << fmt::format("<text x=\"12\" y=\"{:.0f}\">... {} chords in all</text>\n", 40 + 22.0 * 12, chords);
  out << "</g>\n</svg>\n";
}

void write_chord_svg(const std::string& path, const Quad_surface& surface, const Chord_analysis& analysis,
                     const Chord_svg_options& options) {
  write_atomically(path, [&](std::ostream& out) { write_chord_svg(out, surface, analysis, options); });
}

}  // namespace hexcomb::io
