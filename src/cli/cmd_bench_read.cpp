// hexcomb bench read SURFACE...: seconds and peak memory for reading and
// validating surfaces (parse, 2-G-map, every structural rule, hexability).
#include "command.hpp"
#include "report.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/quad_surface.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace hexcomb::cli {
namespace {

struct Bench_read_options {
  std::vector<std::string> paths;
  int repeat = 3;
};

int run(const Bench_read_options& o) {
  nlohmann::json runs = nlohmann::json::array();
  for (const std::string& path : o.paths) {
    double best_read = 1e300, best_validate = 1e300;
    std::size_t quads = 0;
    bool hexable = false;
    for (int k = 0; k < o.repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const Quad_soup soup = io::read_surface(path);
      const double read = seconds_since(t0);
      const auto t1 = std::chrono::steady_clock::now();
      const Quad_surface s = Quad_surface::from_soup(soup);
      hexable = hexability_problems(s).empty();
      const double validate = seconds_since(t1);
      best_read = std::min(best_read, read);
      best_validate = std::min(best_validate, validate);
      quads = s.quad_count();
    }
    runs.push_back({{"file", path},
                    {"quads", quads},
                    {"hexable", hexable},
                    {"seconds_read", best_read},
                    {"seconds_validate", best_validate},
                    {"seconds_total", best_read + best_validate}});
  }
  print_json(nlohmann::json{{"bench", "read"},
                              {"repeat", o.repeat},
                              {"runs", runs},
                              {"peak_memory_bytes", peak_memory_bytes()},
                              {"darts_bytes_per_dart", Gmap<2>::bytes_per_dart()}});
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_read_options>();
  auto* sub = bench_command(app)->add_subcommand("read", "Read and validate surfaces (best of --repeat runs)");
  sub->add_option("SURFACE", o->paths, "Surface files")->required();
  sub->add_option("--repeat", o->repeat, "Runs per file; the best is reported")->check(CLI::Range(1, 100));
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
