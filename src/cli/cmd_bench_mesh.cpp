// hexcomb bench mesh SURFACE... [--strategy S] [--geometry]: `hexcomb mesh`
// on each surface in a process of its own, so that each has its own peak
// memory (the child's maximum resident set, from wait4) and a crash or a
// limit on one input leaves the others measured.  Per input: quads, chords
// and the longest one's self-intersections, hexes, the strategy and the path
// that meshed each part (for the arrangement: how many surfaces went in by
// each kind of insertion, and their sheet hexes), seconds, peak memory, and
// the hex target 4 (F/6)^1.5 + 4 F.
#include "command.hpp"
#include "report.hpp"
#include "strategy_option.hpp"
#include "surface_input.hpp"

#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/chords.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>

namespace hexcomb::cli {
namespace {

struct Bench_mesh_options {
  std::vector<std::string> paths;
  std::string strategy = "auto";
  bool geometry = false;
  Mesh_options mesh;
};

// One input, in the child: the JSON object of its run.
nlohmann::json mesh_one(const std::string& path, Mesh_options options) {
  nlohmann::json j{{"file", path}};
  try {
    const Quad_surface s = load_surface(path, 0);
    const double f = static_cast<double>(s.quad_count());
    j["quads"] = s.quad_count();
    j["target_hexes"] = std::llround(4 * std::pow(f / 6, 1.5) + 4 * f);
    const Chords chords(s);
    std::size_t longest = 0, crossings = 0;
    for (std::size_t c = 0; c < chords.size(); ++c)
      if (chords.length(c) > longest) {
        longest = chords.length(c);
        crossings = chords.self_intersections(c).size();
      }
    j["chords"] = chords.size();
    j["longest_chord"] = {{"length", longest}, {"self_intersections", crossings}};
    const Mesh_result r = mesh_surface(s, options);
    j["exit_code"] = exit_ok;
    j["strategy"] = r.strategy;
    j["source"] = source_of(r);
    j["hexes"] = r.mesh.hex_count();
    j["hexes_per_quad"] = static_cast<double>(r.mesh.hex_count()) / f;
    j["certified"] = r.certificate.valid();
    j["seconds"] = r.seconds;
    std::map<std::string, std::pair<std::size_t, std::size_t>> parts;  // kind: surfaces, sheet hexes
    for (const Surface_insertion& i : r.insertions) {
      auto& [surfaces, hexes] = parts[to_string(i.kind)];
      ++surfaces;
      hexes += i.layer_hexes;
    }
    nlohmann::json paths = nlohmann::json::object();
    for (const auto& [kind, p] : parts) paths[kind] = {{"surfaces", p.first}, {"sheet_hexes", p.second}};
    j["insertions"] = std::move(paths);
  } catch (const Mesh_failure& e) {
    j["exit_code"] = exit_code(e.kind());
    j["error"] = e.what();
  } catch (const Failure& e) {
    j["exit_code"] = e.code;
    j["error"] = e.message;
  } catch (const std::exception& e) {
    j["exit_code"] = exit_bad_input;
    j["error"] = e.what();
  }
  return j;
}

// Runs mesh_one in a child process and reads its JSON back through a pipe.
nlohmann::json mesh_in_child(const std::string& path, const Mesh_options& options) {
  int fd[2];
  if (pipe(fd) != 0) throw Failure{exit_usage, fmt::format("bench mesh: pipe failed: {}", std::strerror(errno))};
  const pid_t pid = fork();
  if (pid < 0) throw Failure{exit_usage, fmt::format("bench mesh: fork failed: {}", std::strerror(errno))};
  if (pid == 0) {
    close(fd[0]);
    const std::string out = mesh_one(path, options).dump();
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t n = write(fd[1], out.data() + done, out.size() - done);
      if (n <= 0) _exit(1);
      done += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buffer[1 << 16];
  for (ssize_t n; (n = read(fd[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    j = {{"file", path},
         {"exit_code", exit_check_failed},
         {"error", WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status)) : "no result"}};
  }
  j["peak_memory_bytes"] = static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
  return j;
}

int run(Bench_mesh_options o) {
  o.mesh.strategy = strategy_option(o.strategy);
  o.mesh.place_vertices = o.geometry;
  nlohmann::json runs = nlohmann::json::array();
  int code = exit_ok;
  for (const std::string& path : o.paths) {
    if (stderr_is_terminal()) fmt::print(stderr, "bench mesh: {}\n", path);
    nlohmann::json j = mesh_in_child(path, o.mesh);
    if (j.value("exit_code", exit_ok) != exit_ok) code = exit_check_failed;
    runs.push_back(std::move(j));
  }
  print_json(nlohmann::json{{"bench", "mesh"}, {"strategy", o.strategy}, {"geometry", o.geometry}, {"runs", runs}});
  return code;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_mesh_options>();
  auto* sub = bench_command(app)->add_subcommand(
      "mesh",
      "hexcomb mesh on each surface in a process of its own: hexes, the path of each part, seconds, peak memory");
  sub->add_option("SURFACE", o->paths, "Quad surfaces (any format the readers read; the first mesh of a file)")
      ->required();
  add_strategy_option(sub, o->strategy);
  sub->add_flag("--geometry", o->geometry, "Also place the interior vertices (timed with the rest)");
  sub->add_option("--time-limit", o->mesh.search.time_limit_seconds, "Seconds for the search")
      ->check(non_negative())
      ->capture_default_str();
  sub->add_option("--arrangement-time-limit", o->mesh.automatic_arrangement_seconds,
                  "Seconds for the arrangement's elimination under auto")
      ->check(non_negative())
      ->capture_default_str();
  sub->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
