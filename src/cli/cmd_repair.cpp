// hexcomb repair MESH [--boundary SURFACE] -o OUT [--json]: pillow an invalid
// hex mesh (cylinder insertion) until it certifies, keeping its boundary quads.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/repair/repair.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hexcomb::cli {
namespace {

struct Repair_cli_options {
  std::string mesh_path;
  std::string boundary_path;
  Hex_output output;
  Repair_options repair;
};

// The boundary surface in the mesh's vertex ids.  For formats that number
// their nodes (NASTRAN, Gmsh, MEDIT) the surface's vertex ids are those node
// ids, as in the paper's Table 1; for VTK they are the 0-based point indices.
Quad_soup boundary_in_mesh_ids(const std::string& path, const io::Hex_mesh_file& file) {
  const bool numbered_nodes = file.format != "vtk" && file.format != "vtu";
  return io::surface_in_mesh_ids(io::read_surface(path, 0), file,
                                 numbered_nodes ? io::Surface_ids::node : io::Surface_ids::vertex);
}

int exit_code(Repair_status status) {
  switch (status) {
    case Repair_status::valid: return exit_ok;
    case Repair_status::no_boundary_mesh: return exit_no_mesh;
    case Repair_status::limit: return exit_limit;
    default: return exit_check_failed;
  }
}

// Violations of the input: before the first pillow, or all there were.
std::size_t violations_before(const Repair_result& r) {
  return r.steps.empty() ? r.certificate.violation_count : r.steps.front().violations_before;
}

nlohmann::json to_json(const Repair_result& r, const Repair_cli_options& o) {
  nlohmann::json steps = nlohmann::json::array();
  for (const Pillow_step& s : r.steps)
    steps.push_back({{"shrink_set", s.shrink_set},
                     {"hexes_added", s.hexes_added},
                     {"violations_before", s.violations_before},
                     {"violations_after", s.violations_after}});
  nlohmann::json j{{"input", o.mesh_path},
                   {"status", to_string(r.status)},
                   {"valid", r.ok()},
                   {"hexes_before", r.hexes_before},
                   {"violations_before", violations_before(r)},
                   {"pillows", steps}};
  if (r.ok()) {
    j["hexes"] = r.mesh->hex_count();
    j["vertices"] = r.mesh->vertex_count();
    j["boundary_quads"] = r.mesh->boundary().quads.size();
    j["output"] = o.output.path;
  } else {
    j["reason"] = r.reason;
    j["violations"] = r.certificate.violation_count;
  }
  return j;
}

// A repaired mesh in one line on stdout (a failure goes to stderr, see run).
void print_text(const Repair_result& r, const Repair_cli_options& o) {
  fmt::print("{}: {} hexes -> {} hexes after {} pillows, certified, {} boundary quads; written to {}\n", o.mesh_path,
             r.hexes_before, r.mesh->hex_count(), r.steps.size(), r.mesh->boundary().quads.size(), o.output.path);
}

int run(Repair_cli_options o) {
  check_hex_output(o.output, {o.mesh_path, o.boundary_path});
  const io::Hex_mesh_file file = io::read_hex_mesh(o.mesh_path);
  std::optional<Quad_soup> boundary;
  if (!o.boundary_path.empty()) boundary = boundary_in_mesh_ids(o.boundary_path, file);
  if (stderr_is_terminal())
    o.repair.on_step = [](const Pillow_step& s) {
      fmt::print(stderr, "pillow: {} hexes in the shrink set, +{} hexes, violations {} -> {}\n", s.shrink_set.size(),
                 s.hexes_added, s.violations_before, s.violations_after);
    };
  const Repair_result r = repair(file.mesh, boundary ? &*boundary : nullptr, o.repair);
  if (r.ok()) write_hex_output(o.output, *r.mesh);
  if (common().json)
    print_json(to_json(r, o));
  else if (r.ok())
    print_text(r, o);
  if (!r.ok()) fmt::print(stderr, "hexcomb: {}: cannot repair: {}\n", o.mesh_path, r.reason);
  return exit_code(r.status);
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Repair_cli_options>();
  auto* sub = app.add_subcommand(
      "repair", "Pillow an invalid hex mesh (cylinder insertion) until it certifies, keeping its boundary quads");
  add_hex_mesh_argument(sub, o->mesh_path);
  sub->add_option("--boundary", o->boundary_path,
                  "Quad surface the result must be bounded by (ids: NASTRAN/Gmsh/MEDIT node ids, VTK point indices)");
  add_hex_output(sub, o->output, "Output hex mesh, written only when the repaired mesh certifies");
  sub->add_option("--max-pillows", o->repair.max_pillows, "Pillow layers inserted at most")->capture_default_str()->check(non_negative());
  sub->add_option("--max-hexes", o->repair.max_hexes, "Largest repaired mesh allowed")->capture_default_str()->check(non_negative());
  sub->add_option("--time-limit", o->repair.time_limit_seconds, "Seconds")->capture_default_str()->check(non_negative());
  add_json_flag(sub);
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
