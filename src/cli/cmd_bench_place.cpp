// hexcomb bench place [N] [--mesh FILE]: seconds and memory of the interior
// vertex placement (geometry/embedding.hpp) with the options `hexcomb mesh`
// uses, and the scaled Jacobians it reaches, on the N x N x N grid (default
// 100: a million hexes) or on a hex mesh file.  Every interior vertex starts
// at the centroid of the boundary, as in a mesh fresh from a strategy, so
// the grid is the exact mesh of its boundary that the placement must find.
#include "command.hpp"
#include "report.hpp"

#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <optional>
#include <string>

namespace hexcomb::cli {
namespace {

struct Bench_place_options {
  std::size_t n = 100;
  std::string mesh;
  std::optional<double> time_limit;
};

nlohmann::json quality(const geometry::Quality_summary& q) {
  return {{"min_scaled_jacobian", q.min}, {"mean_scaled_jacobian", q.mean}, {"inverted_hexes", q.inverted}};
}

// Restarts the resident-memory high-water mark at the current use (Linux:
// /proc/self/clear_refs; getrusage follows it), so that the peak read after
// the placement is its own and not the G-map's; false where that fails.
bool restart_peak_memory() {
  std::ofstream clear("/proc/self/clear_refs");
  return clear && (clear << "5").flush();
}

// What `bench place` measures: the mesh placed, the memory before and
// during the placement, and the placement's own report.
struct Bench_place_report {
  std::string mesh;  // the file, or "grid NxNxN"
  std::size_t hexes = 0;
  std::size_t interior_vertices = 0;
  std::size_t input_peak_memory_bytes = 0;
  // true: peak_memory_bytes is the placement's (with the hexes and points it is given)
  bool peak_memory_restarted = false;
  geometry::Placement_report placement;
  std::size_t peak_memory_bytes = 0;
};

Hex_mesh mesh_to_place(const Bench_place_options& o) {
  if (o.mesh.empty()) return hex_grid(o.n, o.n, o.n);
  io::Hex_mesh_file file = io::read_hex_mesh(o.mesh);
  if (!file.mesh.has_points()) throw Failure{exit_bad_input, o.mesh + ": the mesh has no coordinates"};
  return std::move(file.mesh);
}

Bench_place_report bench_place(const Bench_place_options& o) {
  Bench_place_report r;
  r.mesh = o.mesh.empty() ? fmt::format("grid {0}x{0}x{0}", o.n) : o.mesh;
  std::optional<Hex_mesh> mesh = mesh_to_place(o);
  Vertex_map<bool> on_boundary(mesh->vertex_count(), false);
  for (const Quad& q : mesh->boundary().quads)
    for (Vertex_id v : q) on_boundary[v] = true;
  Vertex_map<Point> points = mesh->points();
  Point centroid{0, 0, 0};
  std::size_t boundary_vertices = 0;
  for (Vertex_id v : points.keys())
    if (on_boundary[v]) {
      ++boundary_vertices;
      for (std::size_t k = 0; k < 3; ++k) centroid[k] += points[v][k];
    }
  for (double& c : centroid) c /= double(std::max<std::size_t>(boundary_vertices, 1));
  for (Vertex_id v : points.keys())
    if (!on_boundary[v]) points[v] = centroid;
  r.hexes = mesh->hex_count();
  r.interior_vertices = points.size() - boundary_vertices;
  const Hex_map<Hex> hexes = mesh->hexes();
  mesh.reset();  // the G-map is not the placement's: its memory is given back first
  r.input_peak_memory_bytes = peak_memory_bytes();
  r.peak_memory_restarted = restart_peak_memory();

  geometry::Placement_options options = Mesh_options{}.placement;
  if (o.time_limit) options.time_limit_seconds = *o.time_limit;
  r.placement = geometry::place_interior_vertices(hexes, points, on_boundary, options);
  r.peak_memory_bytes = peak_memory_bytes();
  return r;
}

nlohmann::json to_json(const Bench_place_report& r) {
  const geometry::Placement_report& p = r.placement;
  return {{"mesh", r.mesh},
          {"hexes", r.hexes},
          {"interior_vertices", r.interior_vertices},
          {"input_peak_memory_bytes", r.input_peak_memory_bytes},
          {"peak_memory_restarted", r.peak_memory_restarted},
          {"seconds", p.seconds},
          {"harmonic_seconds", p.harmonic_seconds},
          {"harmonic", quality(p.harmonic)},
          {"final", quality(p.final)},
          {"placed_well", p.placed_well()},
          {"local_problems", p.local_problems},
          {"optimised_hexes", p.optimised_hexes},
          {"whole_mesh", p.whole_mesh},
          {"time_limit_reached", p.time_limit_reached},
          {"peak_memory_bytes", r.peak_memory_bytes}};
}

int run(const Bench_place_options& o) {
  print_json(to_json(bench_place(o)));
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_place_options>();
  CLI::App* cmd = bench_command(app)->add_subcommand(
      "place", "Place the interior vertices of a grid or a mesh file, started at the centroid");
  add_grid_size_argument(cmd, o->n, 160);
  cmd->add_option("--mesh", o->mesh, "Place this hex mesh file's interior instead of a grid's")
      ->check(CLI::ExistingFile);
  cmd->add_option("--time-limit", o->time_limit,
                  "Seconds for the optimisation after the harmonic solve (default: mesh's)")
      ->check(non_negative());
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
