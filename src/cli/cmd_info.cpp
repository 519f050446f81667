// hexcomb info SURFACE [--json] [--mesh K]: topology of a quad surface and
// whether a hex mesh can exist.
#include "command.hpp"
#include "report.hpp"
#include "surface_input.hpp"

#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/surface_summary.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>

namespace hexcomb::cli {
namespace {

struct Info_options {
  std::string path;
  std::optional<std::size_t> mesh;
};

nlohmann::json summary_json(const std::string& name, const Surface_summary& s) {
  nlohmann::json hist = nlohmann::json::object();
  for (auto [d, n] : s.degree_histogram) hist[std::to_string(d)] = n;
  nlohmann::json j{{"name", name},
                   {"vertices", s.vertices},
                   {"edges", s.edges},
                   {"quads", s.quads},
                   {"euler_characteristic", s.euler_characteristic},
                   {"genus", s.genus},
                   {"orientable", s.orientable},
                   {"components", s.components},
                   {"even", s.even},
                   {"three_connected", s.three_connected ? nlohmann::json(*s.three_connected) : nlohmann::json(nullptr)},
                   {"min_degree", s.min_degree},
                   {"max_degree", s.max_degree},
                   {"degree_histogram", hist},
                   {"has_points", s.has_points},
                   {"hexable", s.hexable()}};
  if (!s.hexable()) {
    j["reason"] = s.problems.front().message();
    nlohmann::json all = nlohmann::json::array();
    for (const auto& p : s.problems) all.push_back(to_json(p));
    j["reasons"] = all;
  }
  return j;
}

void print_text(const std::string& name, const Surface_summary& s) {
  std::string hist;
  for (auto [d, n] : s.degree_histogram) hist += fmt::format(" {}:{}", d, n);
  fmt::print("{}: {} vertices, {} edges, {} quads; Euler characteristic {} (genus {}), {}, {} quads\n", name,
             s.vertices, s.edges, s.quads, s.euler_characteristic, s.genus, !s.three_connected ? "3-connectivity not decided (not a sphere)" : *s.three_connected ? "3-connected" : "not 3-connected",
             s.even ? "even" : "odd");
  fmt::print("  degrees {}..{},{}\n", s.min_degree, s.max_degree, hist);
  if (s.hexable()) fmt::print("  hexable: yes\n");
  for (const auto& p : s.problems) fmt::print("  hexable: no ({})\n", p.message());
}

int run(const Info_options& o) {
  std::vector<Quad_soup> soups;
  if (o.mesh) soups.push_back(io::read_surface(o.path, *o.mesh));
  else soups = io::read_surfaces(o.path);
  if (soups.empty()) throw io::Input_error(o.path, 0, "empty", "the file holds no mesh");
  const bool single = soups.size() == 1;
  const bool json = common().json;
  // Multi-mesh files (plantri lists hold 10^5 meshes): the soups are all read,
  // but each mesh's JSON object is printed as soon as it is made, inside the
  // "meshes" array, so the output never has to be held whole.
  if (json && !single) std::cout << "{\"file\": " << json_text(o.path, -1) << ", \"meshes\": [\n";
  int code = exit_ok;
  std::size_t hexable = 0;
  for (std::size_t k = 0; k < soups.size(); ++k) {
    const Quad_soup& soup = soups[k];
    nlohmann::json entry;
    try {
      const Surface_summary sum = summarize(Quad_surface::from_soup(soup));
      if (sum.hexable()) ++hexable;
      else if (code == exit_ok) code = exit_no_mesh;
      if (json) entry = summary_json(soup.name, sum);
      else print_text(soup.name, sum);
      if (single && !sum.hexable())
        fmt::print(stderr, "hexcomb: {}: no hex mesh exists: {}\n", soup.where(no_quad),
                   sum.problems.front().message());
    } catch (const Surface_error& e) {
      // In a multi-mesh file one malformed mesh must not hide the others.
      if (single) throw;
      code = exit_bad_input;
      if (json) {
        const Surface_problem& p = e.problem();
        entry = to_json(Error_report{exit_bad_input, to_string(p.rule), e.what(), {}, {},
                                     p.where.empty() ? std::nullopt : std::optional(p.where), p.detail});
        entry["name"] = soup.name;
      }
      else fmt::print("{}: malformed: {}\n", soup.name, e.what());
    }
    if (json && single) print_json(entry);
    else if (json) std::cout << (k ? ",\n" : "") << json_text(entry, -1);
  }
  if (json && !single)
    std::cout << "\n], \"count\": " << soups.size() << ", \"hexable\": " << hexable << "}\n";
  else if (!single)
    fmt::print("{} meshes, {} hexable\n", soups.size(), hexable);
  return code;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Info_options>();
  auto* sub = app.add_subcommand("info", "Topology of a quad surface and whether a hex mesh can exist");
  add_surface_argument(sub, o->path);
  sub->add_option("--mesh", o->mesh, "Only the given mesh of a multi-mesh file (0-based)")->check(non_negative());
  add_json_flag(sub);
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
