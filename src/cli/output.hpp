// Checks on a command's output file, made before any work, so that a long
// run does not end in an output that cannot be written, or in the input
// overwritten.
#pragma once

#include "hexcomb/io/hex_io.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace hexcomb::cli {

// Throws Failure (exit_usage) when output names the same file as one of the
// inputs (by device and inode, so also through symbolic and hard links), and
// io::Output_error (exit_output) when it cannot be written
// (io::check_writable).  Inputs that do not exist are left to their readers.
void check_output(const std::string& output, const std::vector<std::string>& inputs);
// The hex mesh a command writes: -o and --binary, the same on every command
// that writes one (mesh, repair, sheet insert and collapse, generate grid).
struct Hex_output {
  std::string path;
  bool binary = false;       // .vtk BINARY, .msh 4.1 binary (.vtu is binary anyway)
  double msh_version = 4.1;  // generate grid's --msh-version
};
// Adds -o,--output (described by what, required unless optional) and --binary.
void add_hex_output(CLI::App* sub, Hex_output& output, const std::string& what, bool required = true);
// check_output, and the writers must write the output's name with its
// options (io::hex_write_refusal: a hex mesh format, not compressed, binary
// only for .vtk .msh .vtu); exit_usage otherwise.
void check_hex_output(const Hex_output& output, const std::vector<std::string>& inputs);
// io::write_hex_mesh with the output's encoding added to options.
void write_hex_output(const Hex_output& output, const Hex_mesh& mesh, io::Hex_write_options options = {});
// check_output, and output must end in a surface format the writers write
// (.txt .obj .off); exit_usage otherwise.
void check_surface_output(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace hexcomb::cli
