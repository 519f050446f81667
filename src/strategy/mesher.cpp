#include "hexcomb/strategy/mesher.hpp"

#include "hexcomb/strategy/construct.hpp"

#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/strategy/arrangement.hpp"
#include "layer_peeling.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>

namespace hexcomb {

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::automatic: return "auto";
    case Strategy::search: return "search";
    case Strategy::construct: return "construct";
    case Strategy::arrangement: return "arrangement";
  }
  return "?";
}

Strategy strategy_from_string(const std::string& s) {
  if (s == "auto" || s == "automatic") return Strategy::automatic;
  if (s == "search") return Strategy::search;
  if (s == "construct") return Strategy::construct;
  if (s == "arrangement") return Strategy::arrangement;
  throw std::invalid_argument(fmt::format("unknown strategy '{}' (auto, search, construct, arrangement)", s));
}

namespace {

using Clock = std::chrono::steady_clock;

// The hexes of one strategy, with what it reports.
struct Hexes {
  std::vector<Hex> hexes;
  std::size_t vertex_count = 0;
  std::uint64_t nodes_explored = 0;
  std::vector<Surface_insertion> insertions;
  Mesh_store store = Mesh_store::none;
  std::size_t stored_hexes = 0;
  std::optional<Hex_mesh> certified;  // the hexes' mesh when the strategy certified it against the surface
};

// Certifies hexes against the input surface; never lets an invalid mesh out
// (a mesh the strategy itself certified against the surface is not certified
// twice: on a million hexes that is seconds).  Then places the interior vertices when asked (the certificate is
// combinatorial, so coordinates cannot change it).
Mesh_result certified(const Quad_surface& surface, Hexes h, const std::string& strategy, const Mesh_options& options,
                      Clock::time_point start) {
  Quad_soup boundary;
  boundary.name = surface.name();
  boundary.vertex_count = surface.vertex_count();
  boundary.quads = surface.quads();
  if (options.progress)
    options.progress(fmt::format("{}: {} hexes by {}{}", surface.name(),
                                 h.certified ? h.certified->hex_count() : h.hexes.size(), strategy,
                                 h.certified ? " (certified)" : ", certifying"));
  Hex_mesh mesh = h.certified ? std::move(*h.certified) : Hex_mesh::from_hexes(std::move(h.hexes), h.vertex_count);
  Certificate cert = h.certified ? Certificate{} : certify(mesh, &boundary);
  if (!cert.valid()) {
    const std::string first = cert.violations.empty() ? std::string() : cert.violations.front().detail;
    throw Mesh_failure(
        Mesh_failure::Kind::failed_check,
        fmt::format("{}: the {} strategy produced a mesh that fails the certificate ({} violations; first: {} {})",
                    surface.name(), strategy, cert.violation_count,
                    cert.violations.empty() ? "" : to_string(cert.violations.front().rule), first));
  }
  Mesh_result r{std::move(mesh), std::move(cert), strategy, h.vertex_count - surface.vertex_count(), h.nodes_explored,
                h.store, h.stored_hexes, 0, {}, std::move(h.insertions)};
  if (options.place_vertices) {
    if (surface.has_points()) {
      // Interior vertices start at the centroid of the boundary; they stay
      // there when the mesh is too large to place.
      std::vector<Point> points = surface.points();
      Point c{0, 0, 0};
      for (const Point& p : points)
        for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] += p[static_cast<std::size_t>(k)] / static_cast<double>(points.size());
      points.resize(r.mesh.vertex_count(), c);
      r.mesh.set_points(std::move(points));
    }
    if (r.mesh.hex_count() <= options.max_placement_hexes) {
      if (options.progress) options.progress(fmt::format("{}: certified, placing interior vertices", surface.name()));
      r.placement = geometry::place_interior_vertices(r.mesh, options.placement);
    }
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

// The search, or a limit Mesh_failure with how far it got.
Hexes run_search(const Quad_surface& surface, const Search_options& options) {
  Search_result s = search_hexes(surface, options);
  if (s.status == Search_result::Status::solved)
    return {std::move(s.hexes), s.vertex_count, s.nodes_explored, {}, s.store, s.stored_hexes, {}};
  throw Mesh_failure(
      Mesh_failure::Kind::limit,
      fmt::format("{}: search stopped by the {}: every budget up to {} {} exhausted, {} nodes in {:.1f} s",
                  surface.name(), s.limit_reason, s.best_depth_reached,
                  options.fewest_hexes ? "hexes" : "hexes placed before a database match", s.nodes_explored,
                  s.seconds));
}

// The arrangement strategy, or a limit Mesh_failure with why it did not mesh.
Hexes run_arrangement(const Quad_surface& surface, const Arrangement_options& options) {
  Arrangement_result a = arrange_surfaces(surface, options);
  if (a.ok()) return {{}, a.vertex_count, 0, std::move(a.insertions), Mesh_store::none, 0, std::move(a.mesh)};
  throw Mesh_failure(Mesh_failure::Kind::limit,
                     fmt::format("{}: the arrangement strategy did not mesh it: {}", surface.name(), a.reason));
}

Hexes run_construct(const Quad_surface& surface, construct::Templates templates) {
  construct::Construction c = construct::construct_hexes(surface, templates);
  return {std::move(c.hexes), c.vertex_count, 0, {}, Mesh_store::none, 0, {}};
}

// The linear construction, which meshes every even 3-connected sphere with
// the pillowed templates (valid by the gluing condition).  Small inputs try
// the bare templates first, whose assembly often certifies there.
Mesh_result constructed(const Quad_surface& surface, const Mesh_options& options, Clock::time_point start) {
  if (surface.quad_count() <= options.construct_bare_max_quads) {
    try {
      return certified(surface, run_construct(surface, construct::Templates::bare), "construct", options, start);
    } catch (const Mesh_failure& f) {
      if (f.kind() != Mesh_failure::Kind::failed_check) throw;
      if (options.progress)
        options.progress(fmt::format("{}: the bare templates do not fit here; pillowed ones", surface.name()));
    }
  }
  return certified(surface, run_construct(surface, construct::Templates::pillowed), "construct", options, start);
}

// auto's last step before the whole-surface construction: the layers
// peeling takes off (simple chords' disks under their thin sides) on the
// construction's mesh of the core they leave, which is smaller by their
// strips.  Nothing when no layer comes off, the core is not a hexable
// sphere or the whole does not certify.
std::optional<Mesh_result> peeled_and_constructed(const Quad_surface& surface, const Mesh_options& options,
                                                  Clock::time_point start) {
  Peeling_options po;
  po.max_hexes = options.arrangement.max_peeled_hexes;
  Layer_peeling p = peel_layers(surface, po);
  if (p.layers.empty() || p.reached_cube()) return std::nullopt;
  // Peeling keeps every vertex in three quads, but the core can still fail
  // to be 3-connected (two quads sharing opposite corners).
  std::optional<Quad_surface> core;
  try {
    core = Quad_surface::from_soup(p.left);
    if (!hexability_problems(*core).empty()) core.reset();
  } catch (const Surface_error&) {
  }
  if (!core) return std::nullopt;
  if (options.progress)
    options.progress(fmt::format("{}: {} layers peeled ({} hexes), construction of the {}-quad core", surface.name(),
                                 p.layers.size(), p.hexes.size(), core->quad_count()));
  std::vector<construct::Templates> templates{construct::Templates::pillowed};
  if (core->quad_count() <= options.construct_bare_max_quads)
    templates.insert(templates.begin(), construct::Templates::bare);
  for (construct::Templates t : templates) {
    construct::Construction c = construct::construct_hexes(*core, t);
    // The core's own vertices are the layers' innermost ones; its interior
    // vertices come after every vertex of the layers.
    Hexes h;
    h.hexes = p.hexes;
    h.vertex_count = p.vertex_count + c.vertex_count - core->vertex_count();
    for (Hex hex : c.hexes) {
      for (Vertex_id& v : hex)
        v = v < core->vertex_count() ? p.left_ids[v]
                                     : static_cast<Vertex_id>(p.vertex_count + (v - core->vertex_count()));
      h.hexes.push_back(hex);
    }
    h.insertions = insertions_of(p);
    try {
      return certified(surface, std::move(h), "construct", options, start);
    } catch (const Mesh_failure& f) {
      if (f.kind() != Mesh_failure::Kind::failed_check) throw;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string source_of(const Mesh_result& r) {
  if (r.strategy == "construct" && !r.insertions.empty()) return "peeled layers and construct";
  if (r.strategy != "search") return r.strategy;
  const bool all_stored = r.stored_hexes == r.mesh.hex_count();
  switch (r.store) {
    case Mesh_store::none: return "search";
    case Mesh_store::grown_database: return all_stored ? "grown database" : "search and grown database";
    case Mesh_store::known_meshes: return all_stored ? "known mesh" : "search and known mesh";
  }
  return r.strategy;
}

Mesh_result mesh_surface(const Quad_surface& surface, const Mesh_options& options) {
  const auto start = Clock::now();
  if (const auto problems = hexability_problems(surface); !problems.empty())
    throw Mesh_failure(Mesh_failure::Kind::no_mesh,
                       fmt::format("{}: no hex mesh exists: {}", surface.name(), problems.front().message()),
                       to_string(problems.front().rule));
  switch (options.strategy) {
    case Strategy::search: return certified(surface, run_search(surface, options.search), "search", options, start);
    case Strategy::construct: return constructed(surface, options, start);
    case Strategy::arrangement: return certified(surface, run_arrangement(surface, options.arrangement), "arrangement", options, start);
    case Strategy::automatic: {
      // The search first on small inputs (smallest meshes, within its budget),
      // then the arrangement of interior surfaces on mid-sized ones, then the
      // linear construction, which meshes every input that reaches it.
      if (surface.quad_count() <= options.automatic_search_max_quads) {
        try {
          return certified(surface, run_search(surface, options.search), "search", options, start);
        } catch (const Mesh_failure& f) {
          if (f.kind() != Mesh_failure::Kind::limit) throw;
        }
      }
      try {
        Arrangement_options a = options.arrangement;
        a.time_limit_seconds = std::min(a.time_limit_seconds, options.automatic_arrangement_seconds);
        // Larger inputs get the near-linear peeling alone.
        if (surface.quad_count() > options.automatic_arrangement_max_quads) a.eliminate = false;
        if (options.progress)
          options.progress(fmt::format("{}: arrangement{}", surface.name(), a.eliminate ? "" : " (peeling)"));
        return certified(surface, run_arrangement(surface, a), "arrangement", options, start);
      } catch (const Mesh_failure& f) {
        if (f.kind() != Mesh_failure::Kind::limit) throw;
      }
      if (std::optional<Mesh_result> r = peeled_and_constructed(surface, options, start)) return std::move(*r);
      if (options.progress) options.progress(fmt::format("{}: linear construction", surface.name()));
      return constructed(surface, options, start);
    }
  }
  throw Mesh_failure(Mesh_failure::Kind::unknown_strategy, "unknown strategy");
}

}  // namespace hexcomb
