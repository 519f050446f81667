// The hexcomb command line: one file per subcommand, each registering itself
// here.  A subcommand parses its options with CLI11 and leaves an action that
// main() runs; the action returns the exit code of the CLI contract.
#pragma once

#include "hexcomb/strategy/mesh_failure.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <string>

namespace hexcomb::cli {

// Exit codes (see the README and ARCHITECTURE.md).
enum Exit : int {
  exit_ok = 0,
  exit_check_failed = 1,
  exit_usage = 2,
  exit_bad_input = 3,
  exit_no_mesh = 4,
  exit_limit = 5,
  exit_output = 6,  // the output could not be written (nothing was)
};

using Action = std::function<int()>;
using Setup = std::function<void(CLI::App& app, Action& action)>;

// Registers a subcommand; call from a static initializer in the command's file.
bool register_command(Setup setup);

// The "bench" subcommand, created on first use: every area adds its own
// benchmark as a subcommand of it ("hexcomb bench read", "bench certify", ...),
// each printing one JSON object with its timings and peak memory.
CLI::App* bench_command(CLI::App& app);
// The "generate" subcommand group, created on first use ("hexcomb generate
// grid", "generate random", "generate named", ...).
CLI::App* generate_command(CLI::App& app);
// Peak resident memory of this process so far, in bytes (from getrusage).
std::size_t peak_memory_bytes();
// Wall-clock seconds since t0, for the timings the commands report.
double seconds_since(std::chrono::steady_clock::time_point t0);
// The exit code of the CLI contract for a failure of mesh_surface().
int exit_code(Mesh_failure::Kind kind);
// The library's progress lines, one per line on stderr.
void print_progress(const std::string& line);
// Whether stderr is a terminal: long runs show their progress there only then.
bool stderr_is_terminal();

// For numeric options: a finite number of at least 0, or a plain message.
// CLI11 alone wraps -1 into an unsigned option, and strtod reads "nan" and
// "inf", which turn a limit off; CLI::NonNegativeNumber's message prints the
// largest double.
CLI::Validator non_negative();
// For numeric options of any sign: finite.
CLI::Validator finite_number();

// The --json flag of a command.
void add_json_flag(CLI::App* sub);
// The required input argument of a command: a hex mesh (MESH) or a quad
// surface (SURFACE) in any format the readers read.
void add_hex_mesh_argument(CLI::App* sub, std::string& path);
void add_surface_argument(CLI::App* sub, std::string& path);
// The optional grid size N of the benchmarks that run on the N x N x N grid
// unless given a mesh file (default 100: a million hexes), at most largest.
void add_grid_size_argument(CLI::App* sub, std::size_t& n, int largest);

// Options every command shares.
struct Common_options {
  bool json = false;
};
Common_options& common();

// A failure with its own exit code and message (printed by main); the rule
// names the kind of failure in the JSON error object (empty: the exit code's).
struct Failure {
  int code;
  std::string message;
  std::string rule = {};
};

}  // namespace hexcomb::cli
