// hexcomb generate random --quads N --seed S [--odd] [--not-3-connected] [--count K] [-o OUT]
// hexcomb generate named NAME [-o OUT]
// Random quad spheres (surface/random_surface.hpp) and the named test
// surfaces (surface/named_surfaces.hpp), written by extension (.txt .obj
// .off), or as corpus text on stdout without -o.
#include "command.hpp"
#include "output.hpp"
#include "report.hpp"

#include "hexcomb/geometry/sphere_embedding.hpp"
#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/corpus_text.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/named_surfaces.hpp"
#include "hexcomb/surface/random_surface.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>

namespace hexcomb::cli {
namespace {

struct Output_options {
  std::string path;  // empty: stdout
  bool embed = true;
};

nlohmann::json soup_json(const Quad_soup& s) {
  return {{"name", s.name}, {"quads", s.quads.size()}, {"vertices", s.vertex_count}};
}

// One surface to -o (atomically) or stdout.  OBJ and OFF carry coordinates:
// a surface without any gets the sphere embedding unless --no-embed.
// Before any surface is made: -o a surface file that can be written, or
// stdout without --json.
void check_output_options(const Output_options& o) {
  if (!o.path.empty()) check_surface_output(o.path, {});
  else if (common().json) throw Failure{exit_usage, "--json needs -o (stdout would hold both the surface and the JSON)"};
}

void emit(std::vector<Quad_soup>& soups, const Output_options& o) {
  if (o.path.empty()) {
    for (std::size_t k = 0; k < soups.size(); ++k) {
      if (k) std::cout << '\n';
      io::write_corpus_text(std::cout, soups[k]);
    }
    return;
  }
  const std::string format = io::format_of(o.path);
  if (format == "txt") {
    io::write_atomically(o.path, [&](std::ostream& out) {
      for (std::size_t k = 0; k < soups.size(); ++k) {
        if (k) out << '\n';
        io::write_corpus_text(out, soups[k]);
      }
    });
    return;
  }
  if (soups.size() != 1)
    throw Failure{exit_usage, fmt::format("{}: several surfaces need the .txt format (one mesh per block)", o.path)};
  Quad_soup& soup = soups.front();
  if (!soup.has_points() && o.embed && (format == "obj" || format == "off")) soup.points = geometry::sphere_embedding(soup);
  io::write_surface(o.path, soup);
}

void print_surfaces_json(const std::vector<Quad_soup>& soups, const Output_options& o, nlohmann::json extra) {
  if (!common().json) return;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : soups) list.push_back(soup_json(s));
  extra["file"] = o.path;
  extra["surfaces"] = list;
  print_json(extra);
}

void add_output_options(CLI::App* sub, Output_options& o) {
  sub->add_option("-o,--output", o.path, "Output file (.txt .obj .off); corpus text on stdout when omitted");
  sub->add_flag("!--no-embed", o.embed, "Leave OBJ/OFF points at the origin instead of embedding on the unit sphere");
  add_json_flag(sub);
}

struct Random_options {
  std::size_t quads = 0;
  std::uint64_t seed = 0;
  std::size_t count = 1;
  bool odd = false;
  bool not_three_connected = false;
  Output_options out;
};

int run_random(const Random_options& o) {
  check_output_options(o.out);
  Random_surface_options options;
  options.odd = o.odd;
  options.three_connected = !o.not_three_connected;
  std::vector<Quad_soup> soups;
  for (std::size_t k = 0; k < o.count; ++k) soups.push_back(random_quad_sphere(o.quads, o.seed + k, options));
  if (soups.front().quads.size() != o.quads)
    fmt::print(stderr, "hexcomb: {} quads requested, {} generated (the nearest achievable count)\n", o.quads,
               soups.front().quads.size());
  emit(soups, o.out);
  print_surfaces_json(soups, o.out,
             {{"seed", o.seed}, {"requested_quads", o.quads}, {"odd", o.odd}, {"three_connected", !o.not_three_connected}});
  return exit_ok;
}

struct Named_options {
  std::string name;
  Output_options out;
};

int run_named(const Named_options& o) {
  check_output_options(o.out);
  std::vector<Quad_soup> soups;
  try {
    soups.push_back(named_surface(o.name));
  } catch (const std::invalid_argument& e) {
    throw Failure{exit_usage, e.what()};
  }
  emit(soups, o.out);
  print_surfaces_json(soups, o.out, nlohmann::json::object());
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  CLI::App* generate = generate_command(app);
  {
    auto o = std::make_shared<Random_options>();
    auto* sub = generate->add_subcommand(
        "random", "Random quad sphere: a pseudo-double wheel grown by vertex splits and quad refinements "
                  "(3-connected and even unless asked otherwise; see surface/random_surface.hpp)");
    sub->add_option("--quads", o->quads, "Number of quads (rounded up to the nearest achievable count)")
        ->required()
        ->check(CLI::Range(std::size_t{1}, max_random_quads));
    sub->add_option("--seed", o->seed, "Random seed (same seed, same surface)")->check(non_negative());
    sub->add_option("--count", o->count, "Surfaces with seeds S, S+1, ... (several need .txt or stdout)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
    sub->add_flag("--odd", o->odd, "An odd number of quads (a valid sphere that bounds no hex mesh)");
    sub->add_flag("--not-3-connected", o->not_three_connected,
                  "A sphere that is not 3-connected (a degree-2 vertex or a 2-vertex cut; bounds no hex mesh)");
    add_output_options(sub, o->out);
    sub->callback([o, &action] { action = [o] { return run_random(*o); }; });
  }
  {
    auto o = std::make_shared<Named_options>();
    std::string names;
    for (const auto& n : named_surface_names()) names += (names.empty() ? "" : ", ") + n;
    auto* sub = generate->add_subcommand("named", "A named test surface built from its definition, with coordinates");
    sub->add_option("NAME", o->name, fmt::format("{}, or cube_NxNxN", names))->required();
    add_output_options(sub, o->out);
    sub->callback([o, &action] { action = [o] { return run_named(*o); }; });
  }
});

}  // namespace
}  // namespace hexcomb::cli
