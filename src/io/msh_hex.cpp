#include "hexcomb/io/msh_hex.hpp"

#include "binary_data.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/msh.hpp"
#include "text_out.hpp"

#include <fmt/format.h>

namespace hexcomb::io {

namespace {

bool is_volume_type(int type) { return type == 4 || type == 5 || type == 6 || type == 7 || type == 11 || type == 12 || type == 17; }

}  // namespace

Hex_list read_msh_hexes(const std::string& path, const Read_options& options) {
  Msh_data data = read_msh(path, options);
  Hex_list out;
  out.source = path;
  out.vertex_count = data.points.size();
  out.points = std::move(data.points);
  for (std::size_t tag : data.node_tags) out.node_ids.push_back(static_cast<std::int64_t>(tag));
  for (const Msh_element& e : data.elements) {
    if (!is_volume_type(e.type)) {
      ++out.skipped_cells;
      continue;
    }
    if (e.type != 5)
      throw Input_error(path, e.line, "not a hex",
                        fmt::format("element {} has Gmsh type {}; hex meshes need type 5 (8-node hexahedron)", e.tag,
                                    e.type));
    Hex h;
    for (std::size_t k = 0; k < 8; ++k) h[k] = Vertex_id(e.nodes[k]);
    out.hexes.push_back(h);
    out.element_ids.push_back(static_cast<std::int64_t>(e.tag));
    out.element_lines.push_back(e.line);
  }
  return out;
}

namespace {

// MSH 4.1 binary: the ASCII layout's numbers in the machine's byte order
// (the int 1 after the format line tells readers which), sizes and tags as
// 8-byte unsigned integers, ints as 4 bytes.
void write_binary(std::ostream& out, const Hex_mesh& mesh) {
  const std::uint64_t nv = mesh.vertex_count(), n = mesh.hex_count();
  detail::Binary_out b(out, std::endian::native);
  b.text("$MeshFormat\n4.1 1 8\n");
  b.put(std::int32_t{1});
  b.text("\n$EndMeshFormat\n$Nodes\n");
  for (std::uint64_t x : {std::uint64_t{1}, nv, std::uint64_t{1}, nv}) b.put(x);
  for (std::int32_t x : {3, 1, 0}) b.put(x);
  b.put(nv);
  for (std::uint64_t v = 0; v < nv; ++v) b.put(v + 1);
  for (Vertex_id v : mesh.vertices())
    for (double c : mesh.has_points() ? mesh.points()[v] : Point{0, 0, 0}) b.put(c);
  b.text("\n$EndNodes\n$Elements\n");
  for (std::uint64_t x : {std::uint64_t{1}, n, std::uint64_t{1}, n}) b.put(x);
  for (std::int32_t x : {3, 1, 5}) b.put(x);
  b.put(n);
  for (Hex_index c : mesh.hex_indices()) {
    b.put(std::uint64_t{c.index()} + 1);
    for (Vertex_id v : mesh.hexes()[c]) b.put(std::uint64_t{v.index()} + 1);
  }
  b.text("\n$EndElements\n");
}

}  // namespace

void write_msh_hexes(std::ostream& out, const Hex_mesh& mesh, double version, bool binary) {
  if (version != 2.2 && version != 4.1)
    throw std::invalid_argument(fmt::format("MSH version {} (write 2.2 or 4.1)", version));
  if (binary && version != 4.1)
    throw std::invalid_argument(fmt::format("binary MSH {} (binary is written as 4.1)", version));
  if (binary) return write_binary(out, mesh);
  const bool v4 = version == 4.1;
  const std::size_t nv = mesh.vertex_count(), n = mesh.hex_count();
  detail::Text_out t(out);
  auto point = [&](Vertex_id v) {
    const Point p = mesh.has_points() ? mesh.points()[v] : Point{0, 0, 0};
    t.print("{} {} {}\n", p[0], p[1], p[2]);
  };
  t.print("$MeshFormat\n{} 0 8\n$EndMeshFormat\n$Nodes\n", v4 ? "4.1" : "2.2");
  if (v4) {
    // One volume entity without an $Entities section: gmsh makes it a
    // discrete volume.
    t.print("1 {} 1 {}\n3 1 0 {}\n", nv, nv, nv);
    for (std::size_t v = 0; v < nv; ++v) t.print("{}\n", v + 1);
    for (Vertex_id v : mesh.vertices()) point(v);
  } else {
    t.print("{}\n", nv);
    for (Vertex_id v : mesh.vertices()) {
      t.print("{} ", v.index() + 1);
      point(v);
    }
  }
  t.print("$EndNodes\n$Elements\n");
  if (v4) t.print("1 {} 1 {}\n3 1 5 {}\n", n, n, n);
  else t.print("{}\n", n);
  for (Hex_index c : mesh.hex_indices()) {
    const Hex& h = mesh.hexes()[c];
    // MSH 2.2: physical group 1 and elementary entity 1, the two tags most
    // readers require.
    if (v4)
      t.print("{}", c.index() + 1);
    else
      t.print("{} 5 2 1 1", c.index() + 1);
    for (Vertex_id v : h) t.print(" {}", v.index() + 1);
    t.print("\n");
  }
  t.print("$EndElements\n");
}

}  // namespace hexcomb::io
