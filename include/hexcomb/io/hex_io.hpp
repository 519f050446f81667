// Reading and writing hex meshes, the format chosen by the extension: .vtk,
// .vtu, .msh, .nas / .bdf / .dat, .mesh, each optionally .gz for reading.
// The readers tell ASCII from binary by the file's header (VTK's ASCII /
// BINARY line, MSH's file type); writing is ASCII unless asked for binary,
// except .vtu, always binary (appended raw).  Reading stops at the limits of
// Read_options (read_options.hpp).
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/hex_list.hpp"
#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/io/vtk_hex.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace hexcomb::io {

struct Hex_mesh_file {
  Hex_mesh mesh;
  std::string format;                      // "vtk", "vtu", "msh", "nastran", "medit"
  std::vector<std::int64_t> node_ids;      // the file's id of each vertex (see hex_list.hpp)
  std::vector<std::int64_t> element_ids;   // the file's id of each hex
  std::vector<std::size_t> element_lines;  // source line of each hex, 0 when unknown
  std::size_t skipped_cells = 0;           // cells of dimension 0 to 2 (hex_list.hpp)
};

// The raw hexes of a file by extension; throws Input_error.
Hex_list read_hex_list(const std::string& path, const Read_options& options = {});
// The mesh of a file by extension; throws Input_error.
Hex_mesh_file read_hex_mesh(const std::string& path, const Read_options& options = {});

struct Hex_write_options {
  double msh_version = 4.1;  // 2.2 or 4.1
  Vtk_fields vtk_fields{};   // cell and point data, .vtk and .vtu only
  // .vtk: BINARY (big-endian); .msh: 4.1 binary (this machine's byte order).
  // .vtu is binary either way; NASTRAN and MEDIT have no binary writer.
  bool binary = false;
};
// Writes by extension through io::write_atomically (nothing on failure);
// throws Output_error with hex_write_refusal's reason when there is one.
void write_hex_mesh(const std::string& path, const Hex_mesh& mesh, const Hex_write_options& options = {});
// Why write_hex_mesh writes nothing for path with these options (no hex
// format, compressed, binary NASTRAN or MEDIT, binary MSH 2.2), or "" when
// it writes it: one rule for the writer and the CLI's check before any work.
std::string hex_write_refusal(const std::string& path, const Hex_write_options& options);
// The same content on a stream, the format named as hex_format_of names it
// ("vtk", "vtu", "msh", "nastran", "medit"; std::invalid_argument otherwise).
void write_hex_mesh(std::ostream& out, const std::string& format, const Hex_mesh& mesh,
                    const Hex_write_options& options = {});

// How the vertex ids of a boundary surface given with a hex mesh are read.
enum class Surface_ids {
  automatic,  // node ids when the quads equal the mesh boundary through them but not as vertex ids
  vertex,     // the mesh's 0-based vertex ids (point i of a VTK file, node i + 1 elsewhere)
  node,       // the mesh file's node ids (GRID ids, MSH node tags, 1-based MEDIT indices)
};
// The surface's quads in the mesh's vertex ids, and which reading was used.
// The paper's Table 1 boundary lists NASTRAN node ids; a surface written by
// hexcomb next to a mesh uses vertex ids; automatic accepts both.  With
// Surface_ids::node, an id that is no node of the mesh is an Input_error
// (rule "unknown node", with the surface's file and line).
Quad_soup surface_in_mesh_ids(Quad_soup surface, const Hex_mesh_file& file, Surface_ids ids,
                              Surface_ids* used = nullptr);

// "vtk", "vtu", "msh", "nastran", "medit", or "" for an extension that is no hex format.
std::string hex_format_of(const std::string& path);
// The format write_hex_mesh writes for path, or "" where it writes none: no
// hex format, or a compressed name (hex meshes are written uncompressed).
std::string writable_hex_format(const std::string& path);
// What the formats write_hex_mesh writes are, for messages.
inline constexpr const char* writable_hex_formats = ".vtk, .vtu, .msh, .nas, .bdf, .dat or .mesh, uncompressed";

}  // namespace hexcomb::io
