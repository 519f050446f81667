#include "glued_stage.hpp"

#include <algorithm>

namespace hexcomb {

std::size_t cavity_vertex_count(const Quad_soup& surface, const std::vector<Hex>& placed) {
  std::size_t n = surface.vertex_count;
  for (const Hex& h : placed)
    for (Vertex_id v : h) n = std::max<std::size_t>(n, v.index() + 1);
  return n;
}

bool meets_surface_in_cells(const Cavity& cavity, const Move& m) {
  for (Vertex_id v : m.hex) {
    if (v >= Move::new_vertex) continue;
    for (const Cavity::Edge_out& e : cavity.edges_out(v)) {
      if (m.glues(e.face)) continue;
      const Quad& q = cavity.face(e.face);
      std::uint8_t in_hex = 0, in_quad = 0;
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 4; ++b)
          if (m.hex[static_cast<std::size_t>(a)] == q[static_cast<std::size_t>(b)]) {
            in_hex = static_cast<std::uint8_t>(in_hex | (1u << a));
            in_quad = static_cast<std::uint8_t>(in_quad | (1u << b));
          }
      if (!is_hex_cell_mask(in_hex)) return false;
      // One corner, or two that are a side of the quad.
      if (in_quad != 1 && in_quad != 2 && in_quad != 4 && in_quad != 8 && in_quad != 3 && in_quad != 6 &&
          in_quad != 12 && in_quad != 9)
        return false;
    }
  }
  return true;
}

Glued_stage glued_stage(const Cavity& cavity, const Quad_soup& surface, std::size_t placed, std::size_t vertex_count) {
  Glued_stage r;
  Quad_soup faces;
  faces.vertex_count = cavity.vertex_count();
  faces.quads = Quad_map<Quad>(cavity.alive_faces());
  r.left = compacted(faces);
  // The labels compacted() keeps are the cavity's ids.
  for (std::size_t label : r.left.vertex_labels) r.left_ids.push_back(vertex_at(label));
  r.left.vertex_labels.clear();
  r.left.name = surface.name;
  const std::size_t gap = vertex_count - surface.vertex_count;
  auto renumber = [&](Vertex_id& v) {
    if (v.index() >= vertex_count) v = vertex_at(v.index() - gap);
  };
  r.hexes.assign(cavity.hexes().begin() + static_cast<std::ptrdiff_t>(placed), cavity.hexes().end());
  for (Hex& h : r.hexes)
    for (Vertex_id& v : h) renumber(v);
  for (Vertex_id& v : r.left_ids) renumber(v);
  r.vertex_count = cavity.vertex_count() - gap;
  return r;
}

}  // namespace hexcomb
