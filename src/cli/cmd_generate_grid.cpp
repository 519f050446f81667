// hexcomb generate grid N [-o FILE] [--surface FILE] [--json]: the N x N x N
// grid of unit cubes, certified, as a hex mesh (format by extension) and
// optionally its boundary quad surface.  Boundary vertices are numbered
// first, so the surface uses the mesh's vertex ids and no others: it is a
// valid surface file that `hexcomb mesh` reads, and `check --boundary` matches
// it vertex for vertex.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/boundary_first.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace hexcomb::cli {
namespace {

struct Grid_options {
  std::size_t n = 2;
  Hex_output output;
  std::string surface;
};

int run(const Grid_options& o) {
  if (!o.output.path.empty()) check_hex_output(o.output, {});
  if (!o.surface.empty()) check_surface_output(o.surface, {o.output.path});
  auto [grid, boundary] = boundary_first(hex_grid(o.n, o.n, o.n));
  boundary.name = fmt::format("grid_{}", o.n);
  // The generator is a producer of results like any strategy: certified first.
  const Certificate cert = certify(grid, &boundary, 1);
  if (!cert.valid()) throw Failure{exit_check_failed, "internal error: the grid does not certify: " + cert.violations.front().detail};
  if (!o.output.path.empty()) write_hex_output(o.output, grid);
  if (!o.surface.empty()) io::write_surface(o.surface, boundary);
  if (common().json) {
    print_json(nlohmann::json{{"n", o.n},
                              {"hexes", grid.hex_count()},
                              {"vertices", grid.vertex_count()},
                              {"boundary_quads", boundary.quads.size()},
                              {"valid", true},
                              {"output", o.output.path},
                              {"surface", o.surface}});
  } else if (o.output.path.empty()) {
    fmt::print("grid {0}x{0}x{0}: {1} hexes, {2} vertices, {3} boundary quads, certified (no -o given, nothing written)\n",
               o.n, grid.hex_count(), grid.vertex_count(), boundary.quads.size());
  } else {
    fmt::print("{0}: grid {2}x{2}x{2}, {1} hexes, certified\n", o.output.path, grid.hex_count(), o.n);
  }
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Grid_options>();
  CLI::App* cmd = generate_command(app)->add_subcommand("grid", "The N x N x N grid of unit cubes as a hex mesh");
  cmd->add_option("n", o->n, "Cubes along each axis")->required()->check(CLI::Range(1, 160));
  add_hex_output(cmd, o->output, "Hex mesh file", false);
  cmd->add_option("--surface", o->surface, "Also write the boundary quad surface (.txt .obj .off), on the mesh's vertex ids (boundary first)");
  cmd->add_option("--msh-version", o->output.msh_version, "MSH version for .msh output")
      ->check(CLI::IsMember({2.2, 4.1}))
      ->default_val(4.1);
  add_json_flag(cmd);
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
