#include "command.hpp"
#include "report.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/surface/surface_problem.hpp"

#include <fmt/format.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <optional>
#include <string_view>
#include <vector>

namespace hexcomb::cli {

namespace {
std::vector<Setup>& registry() {
  static std::vector<Setup> setups;
  return setups;
}
}  // namespace

bool register_command(Setup setup) {
  registry().push_back(std::move(setup));
  return true;
}

namespace {
CLI::App* group(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  CLI::App* g = app.add_subcommand(name, description);
  g->require_subcommand(1);
  return g;
}

// The number an option's text spells, if it spells one in full.
std::optional<double> number_in(const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  return x;
}
}  // namespace

CLI::Validator non_negative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::optional<double> x = number_in(s);
        if (!x || !std::isfinite(*x)) return "not a finite number: " + s;
        return *x < 0 ? "must be 0 or more, not " + s : std::string();
      },
      "NUMBER >= 0");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::optional<double> x = number_in(s);
        return x && std::isfinite(*x) ? std::string() : "not a finite number: " + s;
      },
      "NUMBER");
}

void add_json_flag(CLI::App* sub) { sub->add_flag("--json", common().json, "Print one JSON object on stdout"); }

void add_hex_mesh_argument(CLI::App* sub, std::string& path) {
  sub->add_option("MESH", path, "Hex mesh (.vtk .msh .nas .bdf .dat .mesh, optionally .gz)")->required();
}

void add_surface_argument(CLI::App* sub, std::string& path) {
  sub->add_option("SURFACE", path, "Quad surface (.txt .obj .off .vtk .msh, optionally .gz)")->required();
}

void add_grid_size_argument(CLI::App* sub, std::size_t& n, int largest) {
  sub->add_option("n", n, "Grid size N (N^3 hexes)")->check(CLI::Range(1, largest))->default_val(100);
}

CLI::App* bench_command(CLI::App& app) {
  return group(app, "bench", "Benchmarks with JSON output (seconds, peak memory)");
}

CLI::App* generate_command(CLI::App& app) {
  return group(app, "generate", "Generate inputs: grids, named meshes, random quad spheres");
}

std::size_t peak_memory_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int exit_code(Mesh_failure::Kind kind) {
  switch (kind) {
    case Mesh_failure::Kind::no_mesh: return exit_no_mesh;
    case Mesh_failure::Kind::limit: return exit_limit;
    case Mesh_failure::Kind::failed_check: return exit_check_failed;
    case Mesh_failure::Kind::unknown_strategy: return exit_usage;
  }
  return exit_check_failed;
}

void print_progress(const std::string& line) { fmt::print(stderr, "{}\n", line); }

bool stderr_is_terminal() { return isatty(STDERR_FILENO) != 0; }

Common_options& common() {
  static Common_options options;
  return options;
}

namespace {

// The rule of a failure that names none: its exit code's meaning.
std::string rule_of(int code) {
  switch (code) {
    case exit_usage: return "usage";
    case exit_bad_input: return "malformed input";
    case exit_no_mesh: return "no mesh";
    case exit_limit: return "limit";
    case exit_output: return "cannot write";
    default: return "check failed";
  }
}

// --json is looked for before parsing, so that a command line CLI11 refuses
// gets its error as JSON too.
bool asks_for_json(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") return false;
    if (arg == "--json") return true;
  }
  return false;
}

// Runs the parsed command; every exception becomes the one error report.
int run(const Action& action, bool json) {
  try {
    return action ? action() : exit_usage;
  } catch (const Failure& f) {
    return report({f.code, f.rule.empty() ? rule_of(f.code) : f.rule, f.message, {}, {}, {}, {}}, json);
  } catch (const io::Output_error& e) {
    return report({exit_output, "cannot write", e.what(), e.path(), {}, {}, e.detail()}, json);
  } catch (const io::Input_error& e) {
    return report({exit_bad_input, e.rule(), e.what(), e.file(), e.line() ? std::optional(e.line()) : std::nullopt,
                   {}, e.detail()},
                  json);
  } catch (const Surface_error& e) {
    const Surface_problem& p = e.problem();
    return report({means_no_mesh(p.rule) ? exit_no_mesh : exit_bad_input, to_string(p.rule), e.what(), {}, {},
                   p.where.empty() ? std::nullopt : std::optional(p.where), p.detail},
                  json);
  } catch (const std::bad_alloc&) {
    return report({exit_limit, "memory limit", "out of memory", {}, {}, {}, {}}, json);
  } catch (const std::exception& e) {
    return report({exit_check_failed, "internal error", fmt::format("internal error: {}", e.what()), {}, {}, {}, e.what()},
                  json);
  }
}

}  // namespace
}  // namespace hexcomb::cli

int main(int argc, char** argv) {
  using namespace hexcomb::cli;
  CLI::App app{"hexcomb: all-hexahedral meshing of quad surfaces by pure combinatorics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hexcomb 0.1.0");
  Action action;
  for (auto& setup : registry()) setup(app, action);
  const bool json = asks_for_json(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return report({exit_usage, "usage", e.what(), {}, {}, {}, {}}, json);
  }
  return run(action, json || common().json);
}
