// hexcomb bench construct SURFACE... [-o DIR] [--templates T]: seconds and
// peak memory of the linear construction's stages: read and validate,
// construct (the 8n-hex core and one buffer template per quad; fitted
// templates certify their assembly in rounds), the hex mesh (face adjacency), the
// certificate against the input surface, and writing the mesh as VTU.  Peak
// memory is the process's high-water mark after each stage, so run one
// surface per call to measure each alone.
#include "command.hpp"
#include "report.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/strategy/construct.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

namespace hexcomb::cli {
namespace {

struct Bench_construct_options {
  std::vector<std::string> paths;
  std::string output_dir;  // when set, each mesh is written there as VTU
  std::string templates = "pillowed";
};

const std::map<std::string, construct::Templates> template_names{{"bare", construct::Templates::bare},
                                                                 {"pillowed", construct::Templates::pillowed},
                                                                 {"fitted", construct::Templates::fitted}};

// One surface's run: what the construction built, and the seconds and the
// process's peak memory after each stage.
struct Construct_run {
  std::string file;
  std::size_t quads = 0;
  std::string templates;
  std::size_t hexes = 0, core_hexes = 0, a16_cells = 0, b18_cells = 0, pillowed_cells = 0, fitting_rounds = 0;
  bool certified = false;
  std::size_t violations = 0;
  double seconds_read = 0, seconds_construct = 0, seconds_mesh = 0, seconds_certify = 0, seconds_write = 0;
  std::size_t peak_read = 0, peak_construct = 0, peak_mesh = 0, peak_certify = 0, peak_write = 0;
  std::size_t mesh_bytes = 0;  // Hex_mesh::memory_bytes
};

Construct_run construct_run(const std::string& path, const Bench_construct_options& o) {
  Construct_run r;
  r.file = path;
  r.templates = o.templates;
  const auto t0 = std::chrono::steady_clock::now();
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(path));
  if (const auto problems = hexability_problems(s); !problems.empty())
    throw Failure{exit_no_mesh, fmt::format("{}: no hex mesh exists: {}", path, problems.front().message())};
  r.quads = s.quad_count();
  r.seconds_read = seconds_since(t0);
  r.peak_read = peak_memory_bytes();

  const auto t1 = std::chrono::steady_clock::now();
  construct::Construction c = construct::construct_hexes(s, template_names.at(o.templates));
  r.seconds_construct = seconds_since(t1);
  r.peak_construct = peak_memory_bytes();
  r.hexes = c.hexes.size();
  r.core_hexes = c.core_hexes;
  r.a16_cells = c.a16_cells;
  r.b18_cells = c.b18_cells;
  r.pillowed_cells = c.pillowed_cells;
  r.fitting_rounds = c.fitting_rounds;
  Quad_soup boundary;
  boundary.name = s.name();
  boundary.vertex_count = s.vertex_count();
  boundary.quads = s.quads();

  const auto t2 = std::chrono::steady_clock::now();
  const Hex_mesh mesh = Hex_mesh::from_hexes(std::move(c.hexes), c.vertex_count);
  r.seconds_mesh = seconds_since(t2);
  r.peak_mesh = peak_memory_bytes();
  r.mesh_bytes = mesh.memory_bytes();

  const auto t3 = std::chrono::steady_clock::now();
  const Certificate cert = certify(mesh, &boundary);
  r.seconds_certify = seconds_since(t3);
  r.certified = cert.valid();
  r.violations = cert.violation_count;
  r.peak_certify = peak_memory_bytes();

  if (!o.output_dir.empty()) {
    const auto t4 = std::chrono::steady_clock::now();
    io::write_hex_mesh(
        (std::filesystem::path(o.output_dir) / (std::filesystem::path(path).stem().string() + "_construct.vtu"))
            .string(),
        mesh);
    r.seconds_write = seconds_since(t4);
  }
  r.peak_write = peak_memory_bytes();
  return r;
}

nlohmann::json to_json(const Construct_run& r) {
  const auto per_hex = [&](std::size_t x) { return static_cast<double>(x) / static_cast<double>(r.hexes); };
  return {
      {"file", r.file},
      {"quads", r.quads},
      {"templates", r.templates},
      {"hexes", r.hexes},
      {"core_hexes", r.core_hexes},
      {"a16_cells", r.a16_cells},
      {"b18_cells", r.b18_cells},
      {"pillowed_cells", r.pillowed_cells},
      {"fitting_rounds", r.fitting_rounds},
      {"hexes_per_quad", static_cast<double>(r.hexes) / static_cast<double>(r.quads)},
      {"certified", r.certified},
      {"violations", r.violations},
      {"seconds_read", r.seconds_read},
      {"seconds_construct", r.seconds_construct},
      {"seconds_mesh", r.seconds_mesh},
      {"seconds_certify", r.seconds_certify},
      {"seconds_write", r.seconds_write},
      {"seconds_total", r.seconds_read + r.seconds_construct + r.seconds_mesh + r.seconds_certify + r.seconds_write},
      {"peak_memory_bytes_after",
       {{"read", r.peak_read},
        {"construct", r.peak_construct},
        {"mesh", r.peak_mesh},
        {"certify", r.peak_certify},
        {"write", r.peak_write}}},
      {"peak_memory_bytes_so_far", r.peak_write},
      {"peak_bytes_per_hex", per_hex(r.peak_write)},
      {"mesh_bytes_per_hex", per_hex(r.mesh_bytes)}};
}

int run(const Bench_construct_options& o) {
  nlohmann::json runs = nlohmann::json::array();
  bool certified = true;
  for (const std::string& path : o.paths) {
    const Construct_run r = construct_run(path, o);
    certified = certified && r.certified;
    runs.push_back(to_json(r));
  }
  print_json(nlohmann::json{{"bench", "construct"}, {"runs", runs}, {"peak_memory_bytes", peak_memory_bytes()}});
  return certified ? exit_ok : exit_check_failed;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_construct_options>();
  auto* sub = bench_command(app)->add_subcommand(
      "construct", "Time the linear construction: read, construct, hex mesh, certify, write");
  sub->add_option("SURFACE", o->paths, "Even 3-connected quad spheres")->required();
  sub->add_option("-o,--output-dir", o->output_dir, "Write each mesh there as VTU (timed)");
  sub->add_option("--templates", o->templates,
                  "Cell templates: pillowed (always valid), bare, or fitted (bare except around the bare assembly's "
                  "violations, as mesh uses)")
      ->check(CLI::IsMember(template_names))
      ->capture_default_str();
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
