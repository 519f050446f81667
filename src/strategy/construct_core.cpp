#include "construct_core.hpp"

namespace hexcomb::construct {
namespace {

// Black (0) / white (1) colouring of the vertices by depth-first search over
// the quads' sides; a closed quad sphere is bipartite.
Vertex_map<std::uint8_t> two_colour(const Quad_surface& s) {
  const std::size_t n = s.vertex_count();
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const Quad& q : s.quads())
    for (Vertex_id v : q) ++start[v.index() + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  // Quad corners 4q + k, by vertex.
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1), corner_of(4 * s.quad_count());
  for (Quad_index q : s.quad_indices())
    for (std::size_t k = 0; k < 4; ++k)
      corner_of[fill[s.quads()[q][k].index()]++] = static_cast<std::uint32_t>(4 * q.index() + k);
  Vertex_map<std::uint8_t> colour(n, 2);
  std::vector<Vertex_id> stack;
  for (Vertex_id root : vertices(n)) {
    if (colour[root] != 2) continue;
    colour[root] = 0;
    stack.push_back(root);
    while (!stack.empty()) {
      const Vertex_id v = stack.back();
      stack.pop_back();
      for (std::uint32_t i = start[v.index()]; i < start[v.index() + 1]; ++i) {
        const Quad& q = s.quads()[Quad_index(corner_of[i] / 4)];
        const std::size_t k = corner_of[i] % 4;
        for (std::size_t j : {(k + 1) % 4, (k + 3) % 4}) {
          const Vertex_id w = q[j];
          if (colour[w] == 2) {
            colour[w] = static_cast<std::uint8_t>(1 - colour[v]);
            stack.push_back(w);
          } else if (colour[w] == colour[v]) {
            throw Surface_error(Surface_problem{Surface_rule::not_a_sphere, "(its vertex graph is not bipartite)", s.name()});
          }
        }
      }
    }
  }
  return colour;
}

}  // namespace

void append_cone_hexes(const Cone_triangle& t, Vertex_id apex, std::vector<Hex>& out) {
  // Tetrahedron vertices 0, 1, 2 = the corners, 3 = the apex.  Barycentres of
  // its edges and triangles by vertex pair / by the vertex left out.
  const Vertex_id vertex[4] = {t.corner[0], t.corner[1], t.corner[2], apex};
  Vertex_id edge[4][4];
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    edge[k][j] = edge[j][k] = t.edge_mid[static_cast<std::size_t>(k)];
    edge[k][3] = edge[3][k] = t.corner_ray[static_cast<std::size_t>(k)];
  }
  Vertex_id without[4];  // triangle opposite vertex i
  without[3] = t.centre;
  without[2] = t.edge_fan[0];  // (p0, p1, apex)
  without[0] = t.edge_fan[1];  // (p1, p2, apex)
  without[1] = t.edge_fan[2];  // (p2, p0, apex)
  // The corners run counter-clockwise seen from outside and the apex is
  // inside, so (p0, p2, p1, apex) is positive; the hex at v takes the other
  // three vertices in an even permutation of that order.
  static constexpr int order[4][4] = {{0, 2, 1, 3}, {2, 0, 3, 1}, {1, 3, 0, 2}, {3, 1, 2, 0}};
  for (const auto& o : order) {
    const int v = o[0], a = o[1], b = o[2], c = o[3];
    out.push_back({vertex[v], edge[v][a], without[c], edge[v][b], edge[v][c], without[b], t.tet, without[a]});
  }
}

}  // namespace hexcomb::construct

namespace hexcomb::construct {

std::array<Quad, 6> Core::boundary_quads(const Quad_surface& s, Quad_index q) const {
  const Vertex_id a = copy(corner(s, q, 0)), b = copy(corner(s, q, 1)), c = copy(corner(s, q, 2)), d = copy(corner(s, q, 3));
  const Vertex_id ab = edge_mid(edge(q, 0)), bc = edge_mid(edge(q, 1)), cd = edge_mid(edge(q, 2)), da = edge_mid(edge(q, 3));
  const Vertex_id m = diagonal_mid(q), t1 = centre(q, 0), t2 = centre(q, 1);
  return {Quad{a, ab, t1, m}, Quad{b, bc, t1, ab}, Quad{c, m, t1, bc}, Quad{a, m, t2, da}, Quad{c, cd, t2, m}, Quad{d, da, t2, cd}};
}

Core build_core(const Quad_surface& s) {
  const std::size_t V = s.vertex_count(), n = s.quad_count(), E = s.edge_count();
  Core core;
  core.colour = two_colour(s);
  core.edge_of_dart = s.edge_labels();
  core.black_corner.resize(n);
  for (Quad_index q : s.quad_indices()) core.black_corner[q] = core.colour[s.quads()[q][0]] == 0 ? 0 : 1;
  std::size_t next = V;
  auto block = [&next](std::size_t size) {
    const std::size_t first = next;
    next += size;
    return vertex_at(first);
  };
  core.copy0 = block(V);
  core.mid0 = block(E);
  core.quad0 = block(3 * n);
  const Vertex_id apex = block(1), ray0 = block(V), fan0 = block(E), diagonal_fan0 = block(n), tet0 = block(2 * n);
  core.vertex_count = next;
  core.hexes.reserve(8 * n);
  for (Quad_index q : s.quad_indices()) {
    const Vertex_id a = core.corner(s, q, 0), b = core.corner(s, q, 1), c = core.corner(s, q, 2), d = core.corner(s, q, 3);
    const std::uint32_t ab = core.edge(q, 0), bc = core.edge(q, 1), cd = core.edge(q, 2), da = core.edge(q, 3);
    const Vertex_id m = core.diagonal_mid(q), diagonal_fan = shifted(diagonal_fan0, q.index());
    append_cone_hexes({{core.copy(a), core.copy(b), core.copy(c)},
                       {core.edge_mid(ab), core.edge_mid(bc), m},
                       core.centre(q, 0),
                       {shifted(ray0, a.index()), shifted(ray0, b.index()), shifted(ray0, c.index())},
                       {shifted(fan0, ab), shifted(fan0, bc), diagonal_fan},
                       shifted(tet0, 2 * q.index())},
                      apex, core.hexes);
    append_cone_hexes({{core.copy(a), core.copy(c), core.copy(d)},
                       {m, core.edge_mid(cd), core.edge_mid(da)},
                       core.centre(q, 1),
                       {shifted(ray0, a.index()), shifted(ray0, c.index()), shifted(ray0, d.index())},
                       {diagonal_fan, shifted(fan0, cd), shifted(fan0, da)},
                       shifted(tet0, 2 * q.index() + 1)},
                      apex, core.hexes);
  }
  return core;
}

}  // namespace hexcomb::construct
