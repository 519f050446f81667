// hexcomb bench write [N] [--mesh FILE] [--format F]... --dir DIR: seconds
// and bytes for writing a hex mesh in each format, on the N x N x N grid
// (default 100: a million hexes) or on a mesh file.  Per format: encoding
// the file into memory-less output (the writer's own cost), then the whole
// io::write_hex_mesh into DIR (temporary file, fsync, rename), whose file is
// measured and removed.
#include "command.hpp"
#include "report.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <streambuf>

namespace hexcomb::cli {
namespace {

struct Bench_write_options {
  std::size_t n = 100;
  std::string mesh;
  std::vector<std::string> formats{"vtk", "vtk-binary", "vtu", "msh", "msh-binary"};
  std::string dir;
};

// Counts what is written and keeps none of it.
class Counting_buffer : public std::streambuf {
 public:
  std::uint64_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::uint64_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof())) ++bytes;
    return traits_type::not_eof(c);
  }
};

struct Format {
  const char* name;
  const char* extension;
  const char* format;
  bool binary;
};
constexpr Format formats[] = {{"vtk", "vtk", "vtk", false},       {"vtk-binary", "vtk", "vtk", true},
                              {"vtu", "vtu", "vtu", true},        {"msh", "msh", "msh", false},
                              {"msh-binary", "msh", "msh", true}, {"nas", "nas", "nastran", false},
                              {"mesh", "mesh", "medit", false}};

int run(const Bench_write_options& o) {
  const Hex_mesh mesh = o.mesh.empty() ? hex_grid(o.n, o.n, o.n) : io::read_hex_mesh(o.mesh).mesh;
  nlohmann::json runs = nlohmann::json::array();
  for (const std::string& name : o.formats) {
    const Format* f = nullptr;
    for (const Format& x : formats)
      if (name == x.name) f = &x;
    if (!f)
      throw Failure{exit_usage,
                    fmt::format("--format {}: one of vtk, vtk-binary, vtu, msh, msh-binary, nas, mesh", name)};
    io::Hex_write_options options;
    options.binary = f->binary;
    Counting_buffer counter;
    std::ostream sink(&counter);
    const auto t0 = std::chrono::steady_clock::now();
    io::write_hex_mesh(sink, f->format, mesh, options);
    const double encode = seconds_since(t0);
    const std::string path = (std::filesystem::path(o.dir) / (std::string("bench_write.") + f->extension)).string();
    const auto t1 = std::chrono::steady_clock::now();
    io::write_hex_mesh(path, mesh, options);
    const double write = seconds_since(t1);
    const std::uintmax_t bytes = std::filesystem::file_size(path);
    std::filesystem::remove(path);
    runs.push_back({{"format", name}, {"bytes", bytes}, {"seconds_encode", encode}, {"seconds_write", write}});
  }
  print_json(nlohmann::json{{"bench", "write"},
                            {"mesh", o.mesh.empty() ? fmt::format("grid {0}x{0}x{0}", o.n) : o.mesh},
                            {"hexes", mesh.hex_count()},
                            {"vertices", mesh.vertex_count()},
                            {"runs", runs},
                            {"peak_memory_bytes", peak_memory_bytes()}});
  return exit_ok;
}

const bool registered = register_command([](CLI::App& app, Action& action) {
  auto o = std::make_shared<Bench_write_options>();
  CLI::App* cmd = bench_command(app)->add_subcommand("write", "Write a grid or a mesh file in each hex mesh format");
  add_grid_size_argument(cmd, o->n, 200);
  cmd->add_option("--mesh", o->mesh, "Write this hex mesh file instead of a grid");
  cmd->add_option("--format", o->formats,
                  "vtk, vtk-binary, vtu, msh, msh-binary, nas, mesh (repeatable; default: the first five)");
  cmd->add_option("--dir", o->dir, "Directory the files are written to (and removed from)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([o, &action] { action = [o] { return run(*o); }; });
});

}  // namespace
}  // namespace hexcomb::cli
