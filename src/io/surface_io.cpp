#include "hexcomb/io/surface_io.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/corpus_text.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/msh.hpp"
#include "hexcomb/io/obj.hpp"
#include "hexcomb/io/off.hpp"
#include "hexcomb/io/vtk_legacy.hpp"
#include "hexcomb/io/vtu.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace hexcomb::io {

std::string format_of(const std::string& path) {
  std::filesystem::path p(path);
  std::string ext = p.extension().string();
  if (ext == ".gz" || ext == ".GZ") ext = p.stem().extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::vector<Quad_soup> read_surfaces(const std::string& path, const Read_options& options) {
  const std::string f = format_of(path);
  if (f == "txt" || f == "quads") return read_corpus_text(path, options);
  if (f == "obj") return {read_obj(path, options)};
  if (f == "off") return {read_off(path, options)};
  if (f == "vtk") return {read_vtk_surface(path, options)};
  if (f == "vtu") return {read_vtu_surface(path, options)};
  if (f == "msh") return {read_msh_surface(path, options)};
  throw Input_error(path, 0, "unknown format",
                    fmt::format("extension '.{}' (surfaces: .txt .obj .off .vtk .vtu .msh, optionally .gz)", f));
}

Quad_soup read_surface(const std::string& path, std::size_t index, const Read_options& options) {
  auto all = read_surfaces(path, options);
  if (all.empty()) throw Input_error(path, 0, "empty", "the file holds no mesh");
  if (index >= all.size())
    throw Input_error(path, 0, "no such mesh", fmt::format("mesh {} requested, the file holds {}", index, all.size()));
  return std::move(all[index]);
}

std::string writable_surface_format(const std::string& path) {
  if (path.ends_with(".gz") || path.ends_with(".GZ")) return {};
  const std::string f = format_of(path);
  return f == "txt" || f == "obj" || f == "off" ? f : std::string();
}

void write_surface(const std::string& path, const Quad_soup& soup) {
  const std::string f = writable_surface_format(path);
  if (f.empty()) throw Output_error(path, fmt::format("not a surface format (use {})", writable_surface_formats));
  write_atomically(path, [&](std::ostream& out) {
    if (f == "txt") write_corpus_text(out, soup);
    else if (f == "obj") write_obj(out, soup);
    else write_off(out, soup);
  });
}

}  // namespace hexcomb::io
