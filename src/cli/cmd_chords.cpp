// hexcomb chords SURFACE [--window Q] [--json] [--svg FILE]: the chords (dual
// cycles) of a quad surface, their self-intersections and crossings, the
// window orders and point types, circuits and triple-circuits (Suzuki,
// Takahashi & Shepherd §2-5.1); hexcomb bench chords: the same analysis timed.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"
#include "surface_input.hpp"

#include "hexcomb/io/chord_svg.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/random_surface.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>
#include <optional>

namespace hexcomb::cli {
namespace {

struct Chords_options {
  std::string path;
  std::size_t mesh = 0;
  std::optional<std::size_t> window;
  int corner = 0;
  std::string svg;
  std::optional<std::size_t> svg_chord;
  Chord_analysis_options analysis;
};

nlohmann::json circuit_json(const Circuit& c) {
  return {{"base", c.base}, {"steps", c.visits}, {"crossings", c.crossings}};
}

nlohmann::json triple_json(const Triple_circuit& t) {
  return {{"base_points", {t.p, t.q}},
          {"type", to_string(t.type)},
          {"orientable", t.orientable()},
          {"left", circuit_json(t.left)},
          {"right", circuit_json(t.right)},
          {"middle_steps", t.middle},
          {"middle_is_circuit", t.middle_is_circuit},
          {"crossings", t.crossings}};
}

nlohmann::json decomposition_json(const Circuit_report& r) {
  nlohmann::json j{{"self_intersections", r.curve.minimum_order.size()}, {"decomposed", r.decomposed}};
  if (!r.decomposed) return j;
  nlohmann::json circuits = nlohmann::json::array(), triples = nlohmann::json::array(),
                 decompositions = nlohmann::json::array();
  for (const Circuit& c : r.circuits) circuits.push_back(circuit_json(c));
  for (const Triple_circuit& t : r.triple_circuits) triples.push_back(triple_json(t));
  for (const Decomposition& d : r.decompositions) {
    nlohmann::json pairs = nlohmann::json::array();
    for (const Triple_circuit& t : d.triples)
      pairs.push_back({{"base_points", {t.p, t.q}}, {"type", to_string(t.type)}, {"orientable", t.orientable()}});
    decompositions.push_back({{"triple_circuits", pairs},
                              {"orientable", d.orientable_count() == d.triples.size()},
                              {"unpaired", d.unpaired}});
  }
  j["circuits"] = circuits;
  j["triple_circuits"] = triples;
  j["decompositions"] = decompositions;
  return j;
}

// The greedy pairing of self_intersection_pairing.hpp: every pair with its
// kind, type and pieces, and the point left for a partner chord.
nlohmann::json pairing_json(const Self_intersection_pairing& p) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const Point_pair& x : p.pairs)
    pairs.push_back({{"kind", to_string(x.kind)},
                     {"points", {x.p, x.q}},
                     {"type", to_string(x.type)},
                     {"pieces", {x.piece_a, x.piece_b}}});
  nlohmann::json j{{"pairs", pairs}, {"pieces", p.pieces}, {"rounds", p.rounds}};
  j["unpaired"] = p.unpaired ? nlohmann::json(*p.unpaired) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json analysis_json(const Quad_surface& s, const Chord_analysis& a) {
  nlohmann::json chords = nlohmann::json::array();
  for (std::size_t c = 0; c < a.chords.size(); ++c) {
    std::vector<Quad_index> quads;
    std::vector<std::size_t> edges;
    for (std::size_t k = 0; k < a.chords.length(c); ++k) {
      quads.push_back(a.chords.quad(c, k));
      edges.push_back(a.chords.entry_edge(c, k));
    }
    nlohmann::json j{{"index", c},
                     {"length", a.chords.length(c)},
                     {"self_intersections", a.chords.self_intersections(c)},
                     {"quads", quads},
                     {"entry_edges", edges}};
    if (a.window) {
      const Chord_report& r = a.reports[c];
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : r.points)
        points.push_back({{"quad", p.quad}, {"steps", p.steps}, {"orders", p.orders}, {"minimum_order", p.minimum_order}});
      j["points"] = points;
      if (r.points.size() == 2) j["pair_type"] = to_string(point_type(r.points[0], r.points[1]));
      j["surface_class"] = to_string(r.surface_class);
      if (r.points.size() >= 2) j["decomposition"] = decomposition_json(r.circuits);
      if (!r.points.empty()) j["pairing"] = pairing_json(r.pairing);
    }
    chords.push_back(j);
  }
  nlohmann::json crossings = nlohmann::json::array();
  for (const auto& x : a.chords.pairwise_crossings()) crossings.push_back({{"chords", {x.first, x.second}}, {"quads", x.quads}});
  nlohmann::json out{{"name", s.name()},
                     {"quads", s.quad_count()},
                     {"chord_count", a.chords.size()},
                     {"chords", chords},
                     {"crossings", crossings}};
  if (a.window) {
    out["window"] = {{"quad", a.window->window_quad()},
                     {"infinity_corner", a.window->infinity_corner()},
                     {"infinity_vertex", a.window->infinity_vertex()}};
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& cc : a.connected) {
      nlohmann::json j{{"chords", {cc.cycle.first, cc.cycle.second}},
                       {"orientation", cc.cycle.orientation},
                       {"band_vertex", cc.cycle.band_vertex},
                       {"surface_class", to_string(cc.surface_class)}};
      if (cc.pair_type) j["pair_type"] = to_string(*cc.pair_type);
      if (cc.circuits.curve.minimum_order.size() >= 2) j["decomposition"] = decomposition_json(cc.circuits);
      pairs.push_back(j);
    }
    out["connected_cycles"] = pairs;
  } else {
    out["window"] = nullptr;
    out["note"] = "window orders and point types need a sphere";
  }
  return out;
}

void print_text(const Quad_surface& s, const Chord_analysis& a) {
  fmt::print("{}: {} quads, {} chords", s.name(), s.quad_count(), a.chords.size());
  if (a.window) fmt::print(", window quad {} (infinity at vertex {})", a.window->window_quad(), a.window->infinity_vertex());
  fmt::print("\n");
  for (std::size_t c = 0; c < a.chords.size(); ++c) {
    fmt::print("  chord {}: length {}, {} self-intersections", c, a.chords.length(c),
               a.chords.self_intersections(c).size());
    if (a.window) {
      const Chord_report& r = a.reports[c];
      fmt::print(", {}", to_string(r.surface_class));
      if (!r.points.empty()) {
        fmt::print(" (minimum orders");
        for (const auto& p : r.points) fmt::print(" q{}:{}", p.quad, p.minimum_order);
        fmt::print(")");
      }
      if (r.circuits.decomposed && !r.circuits.decompositions.empty()) {
        const Decomposition& d = r.circuits.decompositions.front();
        fmt::print("; best decomposition:");
        for (const auto& t : d.triples) fmt::print(" (P=q{}, Q=q{}, {})", t.p, t.q, to_string(t.type));
        if (!d.unpaired.empty()) fmt::print(", {} points unpaired", d.unpaired.size());
      }
      if (!r.points.empty()) {
        std::array<std::size_t, 3> kinds{};
        for (const Point_pair& x : r.pairing.pairs) ++kinds[static_cast<std::size_t>(x.kind)];
        fmt::print("; paired: {} triple-circuit, {} interleaved and {} crossing pairs{}", kinds[0], kinds[1], kinds[2],
                   r.pairing.unpaired ? fmt::format(", q{} left for a partner chord", *r.pairing.unpaired) : "");
      }
    }
    fmt::print("\n");
  }
  for (const auto& x : a.chords.pairwise_crossings())
    fmt::print("  chords {} and {} cross in {} quads\n", x.first, x.second, x.quads.size());
  for (const auto& cc : a.connected)
    fmt::print("  chords {} and {} connected (orientation {:+d}): {}\n", cc.cycle.first, cc.cycle.second,
               cc.cycle.orientation, to_string(cc.surface_class));
}

int run(const Chords_options& o) {
  if (!o.svg.empty()) check_output(o.svg, {o.path});
  const Quad_surface s = load_surface(o.path, o.mesh);
  if (o.window && *o.window >= s.quad_count())
    throw Failure{exit_usage, fmt::format("--window {}: the surface has quads 0..{}", *o.window, s.quad_count() - 1)};
  const Chord_analysis a =
      analyze_chords(s, o.window ? std::optional<Quad_index>(quad_at(*o.window)) : std::nullopt, o.corner, o.analysis);
  if (!o.svg.empty()) {
    if (!a.window) throw Failure{exit_no_mesh, "--svg: the window picture needs a sphere"};
    io::Chord_svg_options svg;
    svg.order_chord = o.svg_chord;
    if (svg.order_chord && *svg.order_chord >= a.chords.size())
      throw Failure{exit_usage, fmt::format("--svg-chord {}: the surface has chords 0..{}", *svg.order_chord, a.chords.size() - 1)};
    io::write_chord_svg(o.svg, s, a, svg);
  }
  if (common().json) print_json(analysis_json(s, a));
  else print_text(s, a);
  return exit_ok;
}

struct Bench_chords_options {
  std::string path;
  std::size_t quads = 100000;
  std::uint64_t seed = 1;
  int repeat = 3;
};

// Best of o.repeat runs of f, in seconds.
template <typename F>
double best_seconds(int repeat, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

int run_bench(const Bench_chords_options& o) {
  const Quad_surface s = o.path.empty() ? Quad_surface::from_soup(random_quad_sphere(o.quads, o.seed))
                                        : load_surface(o.path, 0);
  std::size_t chord_count = 0, points = 0, longest = 0, decomposed = 0, connected = 0;
  const double chords_only = best_seconds(o.repeat, [&] { chord_count = Chords(s).size(); });
  // Chords, window orders, every self-intersecting point and surface class.
  Chord_analysis_options types_only;
  types_only.max_points = 0;
  types_only.max_connected_pairs = 0;
  const double types = best_seconds(o.repeat, [&] {
    const Chord_analysis a = analyze_chords(s, std::nullopt, 0, types_only);
    points = 0;
    for (std::size_t c = 0; c < a.chords.size(); ++c) {
      points += a.reports[c].points.size();
      longest = std::max(longest, a.chords.length(c));
    }
  });
  // What `hexcomb chords` computes: also circuits and connected cycles.
  const double full = best_seconds(o.repeat, [&] {
    const Chord_analysis a = analyze_chords(s);
    decomposed = 0;
    for (const Chord_report& r : a.reports) decomposed += r.circuits.decomposed;
    connected = a.connected.size();
  });
  print_json(nlohmann::json{{"bench", "chords"},
                              {"surface", o.path.empty() ? fmt::format("random_quad_sphere({}, seed {})", o.quads, o.seed)
                                                         : o.path},
                              {"quads", s.quad_count()},
                              {"chords", chord_count},
                              {"longest_chord", longest},
                              {"self_intersections", points},
                              {"decomposed_chords", decomposed},
                              {"connected_cycles", connected},
                              {"repeat", o.repeat},
                              {"seconds_chords", chords_only},
                              {"seconds_window_and_types", types},
                              {"seconds_full_analysis", full},
                              {"peak_memory_bytes", peak_memory_bytes()}});
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Chords_options>();
  auto* sub = app.add_subcommand("chords", "Chords (dual cycles), window orders, point types, circuits");
  add_surface_argument(sub, o->path);
  add_mesh_option(sub, o->mesh);
  sub->add_option("--window", o->window, "Window quad (default: the first quad that is no self-intersection)")
      ->check(non_negative());
  sub->add_option("--window-corner", o->corner, "Corner of the window holding the point at infinity")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  sub->add_option("--svg", o->svg, "Write the window picture as SVG");
  sub->add_option("--svg-chord", o->svg_chord, "Chord whose region orders the picture labels (default: most self-intersections)")
      ->check(non_negative());
  sub->add_option("--max-points", o->analysis.max_points,
                  "Decompose chords with at most this many self-intersections into circuits")
      ->capture_default_str()
      ->check(non_negative());
  sub->add_option("--max-decompositions", o->analysis.decomposition.max_decompositions, "Decompositions listed per chord")
      ->capture_default_str()
      ->check(non_negative());
  add_json_flag(sub);
  sub->callback([o, &action] { action = [o] { return run(*o); }; });

  auto b = std::make_shared<Bench_chords_options>();
  auto* bench = bench_command(app)->add_subcommand("chords", "Chord analysis of a large surface (best of --repeat runs)");
  bench->add_option("SURFACE", b->path, "Surface file (default: a random quad sphere)");
  bench->add_option("--quads", b->quads, "Quads of the random sphere")->capture_default_str()->check(non_negative());
  bench->add_option("--seed", b->seed, "Seed of the random sphere")->capture_default_str()->check(non_negative());
  bench->add_option("--repeat", b->repeat, "Runs; the best is reported")->check(CLI::Range(1, 100))->capture_default_str();
  bench->callback([b, &action] { action = [b] { return run_bench(*b); }; });
});

}  // namespace
}  // namespace hexcomb::cli
