// hexcomb bench certify [N] [--mesh FILE]: seconds (wall and CPU) and peak
// memory for building the 3-G-map of a hex mesh and certifying it, on the
// N x N x N grid (default 100: a million hexes) or on a mesh file.
#include "command.hpp"
#include "report.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <iostream>

namespace hexcomb::cli {
namespace {

struct Bench_certify_options {
  std::size_t n = 100;
  std::string mesh;
};

// Wall-clock and CPU time: on a shared machine the CPU time is the figure
// that does not depend on the other jobs.
struct Stopwatch {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu = cpu_seconds();
  static double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
  }
  nlohmann::json elapsed() const { return {{"seconds", seconds_since(wall)}, {"cpu_seconds", cpu_seconds() - cpu}}; }
};

int run(const Bench_certify_options& o) {
  nlohmann::json j;
  Stopwatch build;
  std::vector<Hex> hexes;
  std::size_t vertices = 0;
  if (o.mesh.empty()) {
    const Hex_mesh g = hex_grid(o.n, o.n, o.n);
    hexes = g.hexes().values();
    vertices = g.vertex_count();
    j["mesh"] = fmt::format("grid {0}x{0}x{0}", o.n);
  } else {
    io::Hex_list list = io::read_hex_list(o.mesh);
    hexes = std::move(list.hexes);
    vertices = list.vertex_count;
    j["mesh"] = o.mesh;
  }
  j["hexes"] = hexes.size();
  Stopwatch gmap;
  const Hex_mesh mesh = Hex_mesh::from_hexes(std::move(hexes), vertices);
  j["build_gmap"] = gmap.elapsed();
  j["darts"] = mesh.map().number_of_darts();
  j["gmap_bytes"] = mesh.map().number_of_darts() * Gmap<3>::bytes_per_dart();
  const Quad_soup boundary = mesh.boundary();
  Stopwatch check;
  const Certificate cert = certify(mesh, &boundary);
  j["certify"] = check.elapsed();
  j["valid"] = cert.valid();
  j["violation_count"] = cert.violation_count;
  j["peak_memory_bytes"] = peak_memory_bytes();
  print_json(j);
  return cert.valid() || !o.mesh.empty() ? exit_ok : exit_check_failed;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_certify_options>();
  CLI::App* cmd = bench_command(app)->add_subcommand("certify", "Build the 3-G-map and certify a grid or a mesh file");
  add_grid_size_argument(cmd, o->n, 160);
  cmd->add_option("--mesh", o->mesh, "Certify this hex mesh file instead of a grid");
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
