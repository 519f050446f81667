#include "hexcomb/io/hex_io.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/medit.hpp"
#include "hexcomb/io/msh_hex.hpp"
#include "hexcomb/io/nastran.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/io/vtk_hex.hpp"
#include "hexcomb/io/vtu.hpp"
#include "hexcomb/kernel/handle_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

namespace hexcomb::io {

std::string hex_format_of(const std::string& path) {
  const std::string ext = format_of(path);
  if (ext == "vtk") return "vtk";
  if (ext == "vtu") return "vtu";
  if (ext == "msh") return "msh";
  if (ext == "nas" || ext == "bdf" || ext == "dat") return "nastran";
  if (ext == "mesh") return "medit";
  return {};
}

Hex_list read_hex_list(const std::string& path, const Read_options& options) {
  const std::string f = hex_format_of(path);
  if (f == "vtk") return read_vtk_hexes(path, options);
  if (f == "vtu") return read_vtu_hexes(path, options);
  if (f == "msh") return read_msh_hexes(path, options);
  if (f == "nastran") return read_nastran(path, options);
  if (f == "medit") return read_medit(path, options);
  throw Input_error(path, 0, "unknown format",
                    fmt::format("extension '.{}' (hex meshes: .vtk .vtu .msh .nas .bdf .dat .mesh, optionally .gz)",
                                format_of(path)));
}

Hex_mesh_file read_hex_mesh(const std::string& path, const Read_options& options) {
  Hex_list list = read_hex_list(path, options);
  if (list.hexes.empty()) throw Input_error(path, 0, "empty", "the file holds no hexahedron");
  return {Hex_mesh::from_hexes(std::move(list.hexes), list.vertex_count, std::move(list.points)), hex_format_of(path),
          std::move(list.node_ids), std::move(list.element_ids), std::move(list.element_lines), list.skipped_cells};
}

namespace {

// The quads as sorted vertex sets, sorted: equal lists mean the same faces.
std::vector<Quad> face_sets(const Quad_map<Quad>& quads) {
  std::vector<Quad> out = quads.values();
  for (Quad& q : out) std::sort(q.begin(), q.end());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Quad_soup surface_in_mesh_ids(Quad_soup surface, const Hex_mesh_file& file, Surface_ids ids, Surface_ids* used) {
  std::unordered_map<std::int64_t, Vertex_id> vertex_of_node;
  for (std::size_t v = 0; v < file.node_ids.size(); ++v) vertex_of_node.emplace(file.node_ids[v], vertex_at(v));
  // Node ids mapped to vertex ids; false at the first unknown node.
  auto through_nodes = [&](Quad_map<Quad>& quads, bool strict) {
    for (Quad_index q : quads.keys())
      for (Vertex_id& v : quads[q]) {
        const auto it = vertex_of_node.find(static_cast<std::int64_t>(v.index()));
        if (it != vertex_of_node.end()) {
          v = it->second;
          continue;
        }
        if (!strict) return false;
        throw Input_error(surface.source, surface.quad_line.contains(q) ? surface.quad_line[q] : 0, "unknown node",
                          fmt::format("quad {} uses node {}, which is no node of the mesh", q, v));
      }
    return true;
  };
  Surface_ids choice = ids;
  if (ids == Surface_ids::automatic) {
    choice = Surface_ids::vertex;
    const std::vector<Quad> boundary = face_sets(file.mesh.boundary().quads);
    Quad_map<Quad> mapped = surface.quads;
    if (face_sets(surface.quads) != boundary && through_nodes(mapped, false) && face_sets(mapped) == boundary)
      choice = Surface_ids::node;
  }
  if (choice == Surface_ids::node) {
    through_nodes(surface.quads, true);
    surface.vertex_count = file.mesh.vertex_count();
    surface.points.clear();
  }
  if (used) *used = choice;
  return surface;
}

std::string writable_hex_format(const std::string& path) {
  if (path.ends_with(".gz") || path.ends_with(".GZ")) return {};
  return hex_format_of(path);
}

std::string hex_write_refusal(const std::string& path, const Hex_write_options& options) {
  const std::string f = writable_hex_format(path);
  if (f.empty()) return fmt::format("not a hex mesh format (use {})", writable_hex_formats);
  if (f == "msh" && options.msh_version != 2.2 && options.msh_version != 4.1)
    return fmt::format("MSH version {} (2.2 or 4.1)", options.msh_version);
  if (!options.binary) return {};
  if (f == "nastran" || f == "medit")
    return fmt::format("{} is written as text only (binary: .vtk, .msh or .vtu)", f == "nastran" ? "NASTRAN" : "MEDIT");
  if (f == "msh" && options.msh_version != 4.1) return "binary MSH is written as version 4.1";
  return {};
}

void write_hex_mesh(const std::string& path, const Hex_mesh& mesh, const Hex_write_options& options) {
  if (const std::string refusal = hex_write_refusal(path, options); !refusal.empty()) throw Output_error(path, refusal);
  const std::string f = writable_hex_format(path);
  write_atomically(path, [&](std::ostream& out) { write_hex_mesh(out, f, mesh, options); });
}

void write_hex_mesh(std::ostream& out, const std::string& format, const Hex_mesh& mesh,
                    const Hex_write_options& options) {
  if (format == "vtk")
    write_vtk_hexes(out, mesh, options.vtk_fields, options.binary);
  else if (format == "vtu")
    write_vtu_hexes(out, mesh, options.vtk_fields);
  else if (format == "msh")
    write_msh_hexes(out, mesh, options.msh_version, options.binary);
  else if (format == "nastran")
    write_nastran(out, mesh);
  else if (format == "medit")
    write_medit(out, mesh);
  else
    throw std::invalid_argument(fmt::format("no hex mesh format '{}'", format));
}

}  // namespace hexcomb::io
