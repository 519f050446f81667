#include "hexcomb/surface/chord_analysis.hpp"

#include <cstdint>
#include <unordered_map>

namespace hexcomb {

Circuit_report report_circuits(Closed_curve curve, const Chord_analysis_options& options) {
  Circuit_report r;
  r.curve = std::move(curve);
  const std::size_t n = r.curve.minimum_order.size();
  if (n == 0 || n > options.max_points) return r;
  r.decomposed = true;
  r.circuits = circuits(r.curve);
  r.triple_circuits = triple_circuits(r.curve);
  r.decompositions = decompositions(r.curve, options.decomposition);
  return r;
}

namespace {

std::vector<int> orders_of(const std::map<Quad_index, int>& minimum_order) {
  std::vector<int> m;
  for (const auto& [quad, order] : minimum_order) m.push_back(order);
  return m;
}

}  // namespace

Chord_analysis analyze_chords(const Quad_surface& surface, std::optional<Quad_index> window, int corner,
                              const Chord_analysis_options& options) {
  Chord_analysis a{Chords(surface), std::nullopt, {}, {}};
  if (surface.euler_characteristic() != 2) return a;
  a.window.emplace(surface, a.chords, window ? *window : default_window_quad(a.chords), corner);
  a.reports.resize(a.chords.size());
  std::vector<std::size_t> odd;
  for (std::size_t c = 0; c < a.chords.size(); ++c) {
    Chord_report& r = a.reports[c];
    r.points = self_intersection_points(a.chords, *a.window, c);
    r.surface_class = surface_class(r.points);
    Closed_curve curve = chord_curve(a.chords, *a.window, c);
    r.pairing = pair_self_intersections(curve);
    if (r.points.size() >= 2 && r.points.size() <= options.max_points)
      r.circuits = report_circuits(std::move(curve), options);
    if (r.points.size() % 2 == 1) odd.push_back(c);
  }
  // Pairs whose connected cycle has at most max_points points: the others
  // could only be classified as needing a decomposition, which the counts
  // already say.  Crossing counts come from one pass over the quads.
  std::unordered_map<std::uint64_t, std::size_t> crossing_count;
  std::unordered_map<std::size_t, Vertex_map<int>> orders;  // region orders of the chords being connected
  for (const Chord_crossing& x : a.chords.pairwise_crossings())
    crossing_count[(static_cast<std::uint64_t>(x.first) << 32) | x.second] = x.quads.size();
  for (std::size_t i = 0; i < odd.size() && a.connected.size() < options.max_connected_pairs; ++i)
    for (std::size_t j = i + 1; j < odd.size() && a.connected.size() < options.max_connected_pairs; ++j) {
      const auto found = crossing_count.find((static_cast<std::uint64_t>(odd[i]) << 32) | odd[j]);
      const std::size_t points = a.reports[odd[i]].points.size() + a.reports[odd[j]].points.size() +
                                 (found == crossing_count.end() ? 0 : found->second);
      if (points > options.max_points) continue;
      for (std::size_t c : {odd[i], odd[j]})
        if (!orders.count(c)) orders[c] = a.window->region_orders(surface, a.chords, c);
      for (Connected_cycle& cc : connected_cycles(surface, a.chords, odd[i], odd[j], orders[odd[i]], orders[odd[j]])) {
        Connected_report r;
        const std::vector<int> m = orders_of(cc.curve.minimum_order);
        r.surface_class = surface_class(m);
        if (m.size() == 2) r.pair_type = point_type(m[0], m[1]);
        r.circuits = report_circuits(cc.curve, options);
        r.cycle = std::move(cc);
        a.connected.push_back(std::move(r));
      }
    }
  return a;
}

}  // namespace hexcomb
