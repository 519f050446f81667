#include "output.hpp"

#include "command.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"

#include <fmt/format.h>

#include <sys/stat.h>

namespace hexcomb::cli {

void check_output(const std::string& output, const std::vector<std::string>& inputs) {
  struct stat out {};
  if (stat(output.c_str(), &out) == 0)
    for (const std::string& input : inputs) {
      struct stat in {};
      if (stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
        throw Failure{exit_usage, fmt::format("{}: is the input file {}; write the output to another file", output, input)};
    }
  io::check_writable(output);
}

namespace {
io::Hex_write_options with_encoding(const Hex_output& output, io::Hex_write_options options) {
  options.binary = output.binary;
  options.msh_version = output.msh_version;
  return options;
}
}  // namespace

void add_hex_output(CLI::App* sub, Hex_output& output, const std::string& what, bool required) {
  sub->add_option("-o,--output", output.path, what + " (.vtk .vtu .msh .nas .bdf .dat .mesh)")->required(required);
  sub->add_flag("--binary", output.binary,
                "Write .vtk as VTK legacy BINARY and .msh as MSH 4.1 binary (.vtu is always binary; NASTRAN and "
                "MEDIT are text only)");
}

void check_hex_output(const Hex_output& output, const std::vector<std::string>& inputs) {
  if (const std::string refusal = io::hex_write_refusal(output.path, with_encoding(output, {})); !refusal.empty())
    throw Failure{exit_usage, fmt::format("{}: {}", output.path, refusal)};
  check_output(output.path, inputs);
}

void write_hex_output(const Hex_output& output, const Hex_mesh& mesh, io::Hex_write_options options) {
  io::write_hex_mesh(output.path, mesh, with_encoding(output, std::move(options)));
}

void check_surface_output(const std::string& output, const std::vector<std::string>& inputs) {
  if (io::writable_surface_format(output).empty())
    throw Failure{exit_usage, fmt::format("{}: not a surface format (use {})", output, io::writable_surface_formats)};
  check_output(output, inputs);
}

}  // namespace hexcomb::cli
