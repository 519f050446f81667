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

void check_hex_output(const std::string& output, const std::vector<std::string>& inputs) {
  if (io::writable_hex_format(output).empty())
    throw Failure{exit_usage, fmt::format("{}: not a hex mesh format (use {})", output, io::writable_hex_formats)};
  check_output(output, inputs);
}

void check_surface_output(const std::string& output, const std::vector<std::string>& inputs) {
  if (io::writable_surface_format(output).empty())
    throw Failure{exit_usage, fmt::format("{}: not a surface format (use {})", output, io::writable_surface_formats)};
  check_output(output, inputs);
}

}  // namespace hexcomb::cli
