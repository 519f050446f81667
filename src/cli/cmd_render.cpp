// hexcomb render MESH -o FILE.svg|png: a picture of a hex mesh, exploded or
// cut away, each hex coloured by its scaled Jacobian or by the sheets crossing it.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"
#include "quality_json.hpp"

#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/geometry/render.hpp"
#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <optional>

namespace hexcomb::cli {
namespace {

struct Render_cli_options {
  std::string path;
  std::string output;
  std::string view = "exploded";
  std::string color = "quality";
  std::vector<std::size_t> sheets;
  bool place = false;
  geometry::Render_options render;
};

// What `render` draws and reports, computed by render_report and, once the
// picture is written, printed as text or as JSON.
struct Render_report {
  Hex_mesh mesh;
  // A mesh without coordinates is drawn with its boundary on the sphere.
  std::optional<geometry::Placement_report> placement;  // when its interior was placed
  geometry::Hex_colors colors;
};

// The listed sheets in palette colours (the first listed wins in a hex two
// of them cross), every other hex grey; by default the largest sheet.
geometry::Hex_colors sheet_colors(const Hex_mesh& mesh, std::vector<std::size_t> shown, const std::string& path) {
  const Sheet_analysis sa = sheets(mesh);
  if (shown.empty() && !sa.sheets.empty()) {
    std::size_t largest = 0;
    for (std::size_t s = 1; s < sa.sheets.size(); ++s)
      if (sa.sheets[s].hexes.size() > sa.sheets[largest].hexes.size()) largest = s;
    shown.push_back(largest);
  }
  geometry::Hex_colors colors{geometry::Render_coloring::group, Hex_map<double>(mesh.hex_count(), -1.0)};
  for (std::size_t k = shown.size(); k-- > 0;) {
    if (shown[k] >= sa.sheets.size())
      throw Failure{exit_usage,
                    fmt::format("{}: there is no sheet {} (the mesh has {})", path, shown[k], sa.sheets.size())};
    for (Hex_index h : sa.sheets[shown[k]].hexes) colors.values[h] = double(k);
  }
  return colors;
}

Render_report render_report(const Render_cli_options& o) {
  Render_report r{io::read_hex_mesh(o.path).mesh, std::nullopt, {}};
  if (r.mesh.hex_count() == 0) throw Failure{exit_bad_input, fmt::format("{}: the file holds no hexahedron", o.path)};
  if (o.place || !r.mesh.has_points()) r.placement = geometry::place_interior_vertices(r.mesh);
  if (o.color == "sheet")
    r.colors = sheet_colors(r.mesh, o.sheets, o.path);
  else
    r.colors = {geometry::Render_coloring::quality, geometry::scaled_jacobians(r.mesh.hexes(), r.mesh.points())};
  return r;
}

void write_picture(const Render_report& r, const Render_cli_options& o, const std::string& ext) {
  geometry::Render_options options = o.render;
  options.view = o.view == "cutaway" ? geometry::Render_view::cutaway : geometry::Render_view::exploded;
  if (ext == ".svg") {
    const std::string svg = geometry::render_svg(r.mesh, r.colors, options);
    io::write_atomically(o.output, [&](std::ostream& out) { out << svg; });
  } else {
    const std::vector<std::uint8_t> png = geometry::encode_png(geometry::render_image(r.mesh, r.colors, options));
    io::write_atomically(o.output, [&](std::ostream& out) {
      out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    });
  }
}

nlohmann::json to_json(const Render_report& r, const Render_cli_options& o) {
  nlohmann::json placed = nullptr;
  if (r.placement)
    placed = {{"boundary_on_sphere", r.placement->boundary_on_sphere}, {"seconds", r.placement->seconds}};
  // The quality is computed here: the text does not print it.
  return {{"input", o.path},
          {"output", o.output},
          {"view", o.view},
          {"color", o.color},
          {"hexes", r.mesh.hex_count()},
          {"placed", placed},
          {"quality", quality_json(r.mesh)}};
}

int run(const Render_cli_options& o) {
  const std::string ext = std::filesystem::path(o.output).extension().string();
  if (ext != ".svg" && ext != ".png")
    throw Failure{exit_usage, fmt::format("{}: the output must end in .svg or .png", o.output)};
  check_output(o.output, {o.path});
  const Render_report r = render_report(o);
  write_picture(r, o, ext);
  if (common().json)
    print_json(to_json(r, o));
  else
    fmt::print("{}: {} hexes drawn to {}\n", o.path, r.mesh.hex_count(), o.output);
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Render_cli_options>();
  auto* sub = app.add_subcommand("render", "Draw a hex mesh (exploded or cut away) to SVG or PNG");
  add_hex_mesh_argument(sub, o->path);
  sub->add_option("-o,--output", o->output, "Picture to write (.svg or .png)")->required();
  sub->add_option("--view", o->view, "exploded (default) or cutaway (the quarter facing the viewer removed)")
      ->check(CLI::IsMember({"exploded", "cutaway"}));
  sub->add_option("--color", o->color, "What colours a hex: quality (scaled Jacobian) or sheet (the sheets of --sheets)")
      ->check(CLI::IsMember({"quality", "sheet"}));
  sub->add_option("--sheets", o->sheets, "Sheet ids to colour with --color sheet (default: the largest sheet)")
      ->delimiter(',')
      ->check(non_negative());
  sub->add_flag("--place", o->place, "Recompute the interior vertices' coordinates before drawing");
  sub->add_option("--width", o->render.width, "Picture width in pixels")->check(CLI::Range(64, 8192));
  sub->add_option("--height", o->render.height, "Picture height in pixels")->check(CLI::Range(64, 8192));
  sub->add_option("--azimuth", o->render.azimuth_degrees, "View direction around the z axis, degrees")->check(finite_number());
  sub->add_option("--elevation", o->render.elevation_degrees, "View direction above the xy plane, degrees")
      ->check(finite_number())
      ->check(CLI::Range(-90.0, 90.0));
  sub->add_option("--shrink", o->render.shrink, "Scale of each hex about its centroid")
      ->check(finite_number())
      ->check(CLI::Range(0.05, 1.0));
  sub->add_option("--explode", o->render.explode, "Exploded view: how far hexes move out")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 5.0));
  sub->add_option("--title", o->render.title, "Caption at the top (SVG)");
  add_json_flag(sub);
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
