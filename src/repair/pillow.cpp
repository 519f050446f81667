#include "hexcomb/repair/pillow.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/kernel/union_find.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace hexcomb {

namespace {

Hex_map<bool> membership(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set) {
  Hex_map<bool> in(mesh.hex_count(), false);
  for (Hex_index h : shrink_set)
    if (in.contains(h)) in[h] = true;
  return in;
}

int position(const Quad& q, Vertex_id v) {
  for (int i = 0; i < 4; ++i)
    if (q[static_cast<std::size_t>(i)] == v) return i;
  return -1;
}

}  // namespace

std::vector<Shrink_face> shrink_boundary(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set) {
  const Hex_map<bool> in = membership(mesh, shrink_set);
  std::vector<Shrink_face> out;
  std::vector<Hex_index> sorted_set(shrink_set.begin(), shrink_set.end());
  std::sort(sorted_set.begin(), sorted_set.end());
  sorted_set.erase(std::unique(sorted_set.begin(), sorted_set.end()), sorted_set.end());
  for (Hex_index h : sorted_set) {
    if (!in.contains(h)) continue;
    for (int f = 0; f < 6; ++f) {
      const Dart d = Hex_mesh::dart(h, 8 * f);
      const Dart e = mesh.map().alpha(d, 3);
      if (e != d && in[Hex_mesh::hex_of(e)]) continue;  // interior to S
      out.push_back({h, f, mesh.face(h, f)});
    }
  }
  return out;
}

std::optional<std::string> pillow_problem(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set) {
  if (shrink_set.empty()) return "the shrink set is empty";
  Hex_map<bool> seen(mesh.hex_count(), false);
  for (Hex_index h : shrink_set) {
    if (!seen.contains(h)) return fmt::format("hex {} is not in the mesh ({} hexes)", h, mesh.hex_count());
    if (seen[h]) return fmt::format("hex {} is listed twice in the shrink set", h);
    seen[h] = true;
    Hex sorted = mesh.hexes()[h];
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return fmt::format("hex {} does not have 8 distinct vertices (a malformed hex cannot be pillowed)", h);
  }

  const std::vector<Shrink_face> faces = shrink_boundary(mesh, shrink_set);
  if (faces.empty()) return "the shrink set has no boundary surface";

  // Every edge of dS in exactly two of its quads.
  std::map<std::pair<Vertex_id, Vertex_id>, std::vector<std::size_t>> quads_of_edge;
  for (std::size_t q = 0; q < faces.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      Vertex_id a = faces[q].vertices[static_cast<std::size_t>(i)];
      Vertex_id b = faces[q].vertices[static_cast<std::size_t>((i + 1) % 4)];
      if (a > b) std::swap(a, b);
      quads_of_edge[{a, b}].push_back(q);
    }
  for (const auto& [edge, quads] : quads_of_edge)
    if (quads.size() != 2)
      return fmt::format("the boundary surface of the shrink set is not a 2-manifold: edge ({},{}) is in {} of its quads",
                         edge.first, edge.second, quads.size());

  // No pinched vertex: the dS corners at a vertex form one fan, i.e. one class
  // when corners of two quads sharing an edge at that vertex are joined.
  Union_find fans(4 * faces.size());
  const auto corner = [&](std::size_t q, Vertex_id v) {
    return static_cast<std::uint32_t>(4 * q + static_cast<std::size_t>(position(faces[q].vertices, v)));
  };
  for (const auto& [edge, quads] : quads_of_edge)
    for (Vertex_id v : {edge.first, edge.second}) fans.unite(corner(quads[0], v), corner(quads[1], v));
  std::map<Vertex_id, std::size_t> fan_of_vertex;
  for (std::uint32_t c = 0; c < fans.size(); ++c) {
    const Vertex_id v = faces[c / 4].vertices[c % 4];
    const std::size_t root = fans.find(c);
    const auto [it, inserted] = fan_of_vertex.emplace(v, root);
    if (!inserted && it->second != root)
      return fmt::format("the boundary surface of the shrink set is pinched at vertex {} (its quads there form several fans)", v);
  }
  return std::nullopt;
}

Hex_mesh pillow(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set) {
  if (auto problem = pillow_problem(mesh, shrink_set))
    throw std::invalid_argument("pillow: " + *problem);
  const std::vector<Shrink_face> faces = shrink_boundary(mesh, shrink_set);

  Vertex_map<bool> on_faces(mesh.vertex_count(), false);
  for (const Shrink_face& f : faces)
    for (Vertex_id v : f.vertices) on_faces[v] = true;
  constexpr Vertex_id no_copy = no_vertex;
  Vertex_map<Vertex_id> copy(mesh.vertex_count(), no_copy);
  auto vertex_count = static_cast<std::uint32_t>(mesh.vertex_count());
  for (Vertex_id v : mesh.vertices())
    if (on_faces[v]) copy[v] = vertex_at(vertex_count++);

  Hex_map<Hex> hexes = mesh.hexes();
  hexes.reserve(hexes.size() + faces.size());
  for (Hex_index h : shrink_set)
    for (Vertex_id& v : hexes[h])
      if (copy[v] != no_copy) v = copy[v];
  // Layer hex on (a,b,c,d), outward from S: bottom = the copies (facing S),
  // top = the originals (facing the other side), which keeps the orientation
  // of the hex it grows from.
  for (const Shrink_face& f : faces) {
    const Quad& q = f.vertices;
    hexes.push_back({copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]], q[0], q[1], q[2], q[3]});
  }

  Vertex_map<Point> points;
  if (mesh.has_points()) {
    points = mesh.points();
    points.resize(vertex_count);
    Vertex_map<Point> centre_sum(mesh.vertex_count(), Point{0, 0, 0});
    Vertex_map<double> centre_count(mesh.vertex_count(), 0.0);
    for (Hex_index h : shrink_set) {
      Point c{0, 0, 0};
      for (Vertex_id v : mesh.hexes()[h])
        for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(k)] += mesh.points()[v][static_cast<std::size_t>(k)] / 8.0;
      for (Vertex_id v : mesh.hexes()[h]) {
        for (int k = 0; k < 3; ++k) centre_sum[v][static_cast<std::size_t>(k)] += c[static_cast<std::size_t>(k)];
        centre_count[v] += 1.0;
      }
    }
    for (Vertex_id v : mesh.vertices())
      if (copy[v] != no_copy)
        for (std::size_t k = 0; k < 3; ++k)
          points[copy[v]][k] = 0.5 * (mesh.points()[v][k] + centre_sum[v][k] / centre_count[v]);
  }
  return Hex_mesh::from_hexes(std::move(hexes).values(), vertex_count, std::move(points));
}

}  // namespace hexcomb
