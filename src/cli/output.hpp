// Checks on a command's output file, made before any work, so that a long
// run does not end in an output that cannot be written, or in the input
// overwritten.
#pragma once

#include <string>
#include <vector>

namespace hexcomb::cli {

// Throws Failure (exit_usage) when output names the same file as one of the
// inputs (by device and inode, so also through symbolic and hard links), and
// io::Output_error (exit_output) when it cannot be written
// (io::check_writable).  Inputs that do not exist are left to their readers.
void check_output(const std::string& output, const std::vector<std::string>& inputs);
// check_output, and output must end in a hex mesh format the writers write
// (.vtk .msh .nas .bdf .dat .mesh, not compressed); exit_usage otherwise.
void check_hex_output(const std::string& output, const std::vector<std::string>& inputs);
// check_output, and output must end in a surface format the writers write
// (.txt .obj .off); exit_usage otherwise.
void check_surface_output(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace hexcomb::cli
