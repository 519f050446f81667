// Reading and writing quad surfaces, the format chosen by the extension: .txt
// (corpus, several meshes), .obj, .off, .vtk, .vtu, .msh, any of them with
// .gz.
// Reading stops at the limits of Read_options (read_options.hpp).
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <string>
#include <vector>

namespace hexcomb::io {

std::vector<Quad_soup> read_surfaces(const std::string& path, const Read_options& options = {});
// The index-th mesh of the file; throws Input_error when out of range.
Quad_soup read_surface(const std::string& path, std::size_t index = 0, const Read_options& options = {});
// Writes by extension (.txt, .obj, .off), through a temporary file renamed
// into place so that a failed write leaves nothing behind; a name it writes
// no format for is an Output_error.
void write_surface(const std::string& path, const Quad_soup& soup);
// The format write_surface writes for path ("txt", "obj", "off"), or "" where
// it writes none: another extension, or a compressed name.
std::string writable_surface_format(const std::string& path);
// What the formats write_surface writes are, for messages.
inline constexpr const char* writable_surface_formats = ".txt, .obj or .off, uncompressed";

// The extension of path, lower case and without a trailing .gz ("obj", "txt").
std::string format_of(const std::string& path);

}  // namespace hexcomb::io
