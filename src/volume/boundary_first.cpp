#include "hexcomb/volume/boundary_first.hpp"

#include <algorithm>

namespace hexcomb {

Boundary_first boundary_first(const Hex_mesh& mesh) {
  const Quad_soup old_boundary = mesh.boundary();
  Vertex_map<bool> on_boundary(mesh.vertex_count(), false);
  for (const Quad& q : old_boundary.quads)
    for (Vertex_id v : q) on_boundary[v] = true;
  Vertex_map<Vertex_id> id(mesh.vertex_count());
  std::uint32_t next = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (Vertex_id v : mesh.vertices())
      if (on_boundary[v] == (pass == 0)) id[v] = vertex_at(next++);
  const std::size_t boundary_vertices =
      static_cast<std::size_t>(std::count(on_boundary.begin(), on_boundary.end(), true));
  std::vector<Hex> hexes = mesh.hexes().values();
  for (Hex& h : hexes)
    for (Vertex_id& v : h) v = id[v];
  Vertex_map<Point> points(mesh.points().size());
  for (Vertex_id v : mesh.points().keys()) points[id[v]] = mesh.points()[v];
  Quad_soup boundary;
  boundary.name = old_boundary.name;
  boundary.vertex_count = boundary_vertices;
  boundary.quads = old_boundary.quads;
  for (Quad& q : boundary.quads)
    for (Vertex_id& v : q) v = id[v];
  if (!points.empty())
    boundary.points =
        Vertex_map<Point>({points.begin(), points.begin() + static_cast<std::ptrdiff_t>(boundary_vertices)});
  return {Hex_mesh::from_hexes(std::move(hexes), mesh.vertex_count(), std::move(points)), std::move(boundary)};
}

}  // namespace hexcomb
