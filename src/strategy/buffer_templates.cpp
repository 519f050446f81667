#include "hexcomb/strategy/buffer_templates.hpp"

#include "hexcomb/repair/pillow.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace hexcomb::construct {
namespace {

struct Wall_ends {
  Slot u, v, u_in, v_in, x_v, m, w;  // u black, v white
};

Wall_ends wall_ends(int wall) {
  switch (wall) {
    case wall_ab: return {slot_a, slot_b, slot_a_in, slot_b_in, slot_x_b, slot_m_ab, slot_w_ab};
    case wall_bc: return {slot_c, slot_b, slot_c_in, slot_b_in, slot_x_b, slot_m_bc, slot_w_bc};
    case wall_cd: return {slot_c, slot_d, slot_c_in, slot_d_in, slot_x_d, slot_m_cd, slot_w_cd};
    default: return {slot_a, slot_d, slot_a_in, slot_d_in, slot_x_d, slot_m_da, slot_w_da};
  }
}

// The quads of one wall, in some orientation.  Both cells on an edge build
// the same wall from the same rule, so the wall is a function of the edge.
std::vector<Quad> wall_quads(int wall, bool three) {
  const Wall_ends e = wall_ends(wall);
  if (three)
    return {slot_quad(e.u, e.v, e.x_v, e.w), slot_quad(e.x_v, e.v_in, e.m, e.w), slot_quad(e.m, e.u_in, e.u, e.w)};
  return {slot_quad(e.u, e.v, e.x_v, e.u_in), slot_quad(e.x_v, e.v_in, e.m, e.u_in)};
}

// The six quads of the split triangles, oriented like the top quad.
std::vector<Quad> bottom_quads() {
  return {slot_quad(slot_a_in, slot_m_ab, slot_t1, slot_m_q), slot_quad(slot_b_in, slot_m_bc, slot_t1, slot_m_ab),
          slot_quad(slot_c_in, slot_m_q, slot_t1, slot_m_bc), slot_quad(slot_a_in, slot_m_q, slot_t2, slot_m_da),
          slot_quad(slot_c_in, slot_m_cd, slot_t2, slot_m_q), slot_quad(slot_d_in, slot_m_da, slot_t2, slot_m_cd)};
}

bool has_directed_edge(const Quad& q, Vertex_id x, Vertex_id y) {
  for (int i = 0; i < 4; ++i)
    if (q[i] == x && q[(i + 1) % 4] == y) return true;
  return false;
}

// Orients every wall quad consistently with the already oriented quads, by
// propagation across shared edges (a few dozen quads: quadratic is fine).
void orient_walls(std::vector<Quad>& quads, std::size_t oriented_prefix) {
  std::vector<bool> done(quads.size(), false);
  std::fill(done.begin(), done.begin() + static_cast<std::ptrdiff_t>(oriented_prefix), true);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < quads.size(); ++i) {
      if (done[i]) continue;
      for (std::size_t j = 0; j < quads.size() && !done[i]; ++j) {
        if (!done[j]) continue;
        for (int k = 0; k < 4; ++k) {
          const Vertex_id x = quads[i][k], y = quads[i][(k + 1) % 4];
          if (has_directed_edge(quads[j], x, y)) {  // same direction: flip
            std::reverse(quads[i].begin(), quads[i].end());
            done[i] = progress = true;
            break;
          }
          if (has_directed_edge(quads[j], y, x)) {
            done[i] = progress = true;
            break;
          }
        }
      }
    }
  }
  if (std::find(done.begin(), done.end(), false) != done.end())
    throw std::logic_error("buffer cell: a wall quad is not connected to the top or bottom");
}

std::vector<Vertex_id> sorted(std::vector<Vertex_id> v) {
  std::sort(v.begin(), v.end());
  return v;
}

Interface_piece piece_of_quads(const char* name, const std::vector<Quad>& quads) {
  Interface_piece p{name, {}};
  for (const Quad& q : quads) {
    p.cells.push_back(sorted({q.begin(), q.end()}));
    for (int i = 0; i < 4; ++i) {
      p.cells.push_back({q[i]});
      p.cells.push_back(sorted({q[i], q[(i + 1) % 4]}));
    }
  }
  std::sort(p.cells.begin(), p.cells.end());
  p.cells.erase(std::unique(p.cells.begin(), p.cells.end()), p.cells.end());
  return p;
}

Interface_piece piece_of_path(const char* name, const std::vector<Slot>& path) {
  Interface_piece p{name, {}};
  for (std::size_t i = 0; i < path.size(); ++i) {
    p.cells.push_back({vertex_of(path[i])});
    if (i + 1 < path.size()) p.cells.push_back(sorted({vertex_of(path[i]), vertex_of(path[i + 1])}));
  }
  std::sort(p.cells.begin(), p.cells.end());
  return p;
}

}  // namespace

std::vector<Quad> buffer_cell_boundary(const Wall_pattern& walls) {
  std::vector<Quad> quads{slot_quad(slot_a, slot_b, slot_c, slot_d)};
  for (Quad q : bottom_quads()) {
    std::reverse(q.begin(), q.end());  // the cell lies above the core
    quads.push_back(q);
  }
  const std::size_t oriented = quads.size();
  for (int w = 0; w < 4; ++w)
    for (const Quad& q : wall_quads(w, walls[static_cast<std::size_t>(w)])) quads.push_back(q);
  orient_walls(quads, oriented);
  return quads;
}

std::vector<Interface_piece> buffer_cell_pieces(const Wall_pattern& walls) {
  std::vector<Interface_piece> pieces;
  pieces.push_back(piece_of_quads("top", {slot_quad(slot_a, slot_b, slot_c, slot_d)}));
  pieces.push_back(piece_of_quads("bottom", bottom_quads()));
  static constexpr const char* wall_names[] = {"wall ab", "wall bc", "wall cd", "wall da"};
  for (int w = 0; w < 4; ++w)
    pieces.push_back(piece_of_quads(wall_names[w], wall_quads(w, walls[static_cast<std::size_t>(w)])));
  pieces.push_back(piece_of_path("vertical a", {slot_a, slot_a_in}));
  pieces.push_back(piece_of_path("vertical b", {slot_b, slot_x_b, slot_b_in}));
  pieces.push_back(piece_of_path("vertical c", {slot_c, slot_c_in}));
  pieces.push_back(piece_of_path("vertical d", {slot_d, slot_x_d, slot_d_in}));
  pieces.push_back(piece_of_path("bottom path ab", {slot_a_in, slot_m_ab, slot_b_in}));
  pieces.push_back(piece_of_path("bottom path bc", {slot_b_in, slot_m_bc, slot_c_in}));
  pieces.push_back(piece_of_path("bottom path cd", {slot_c_in, slot_m_cd, slot_d_in}));
  pieces.push_back(piece_of_path("bottom path da", {slot_d_in, slot_m_da, slot_a_in}));
  return pieces;
}

std::vector<std::uint8_t> three_quad_walls(const Quad_surface& s, const Dart_map<std::uint32_t>& edge_of_dart) {
  const std::size_t n = s.quad_count();
  std::vector<Quad_index> order;
  Quad_map<Quad_index> parent(n, Quad_index(0));
  Quad_map<std::uint32_t> parent_edge(n, 0), subtree(n, 1);
  Quad_map<std::uint8_t> seen(n, 0);
  std::vector<std::uint8_t> in_join(s.edge_count(), 0);
  if (n == 0) return in_join;
  order.reserve(n);
  order.push_back(Quad_index(0));
  seen[Quad_index(0)] = 1;
  for (std::size_t head = 0; head < order.size(); ++head) {
    const Quad_index q = order[head];
    for (int k = 0; k < 4; ++k) {
      const Dart d = Quad_surface::dart(q, 2 * k);
      const Quad_index r = Quad_surface::quad_of(s.map().alpha(d, 2));
      if (seen[r]) continue;
      seen[r] = 1;
      parent[r] = q;
      parent_edge[r] = edge_of_dart[d];
      order.push_back(r);
    }
  }
  for (std::size_t i = order.size(); i-- > 1;) {
    const Quad_index q = order[i];
    if (subtree[q] % 2 == 1) in_join[parent_edge[q]] = 1;
    subtree[parent[q]] += subtree[q];
  }
  return in_join;
}

namespace {

// The wall (edge of the quad) between corners i and j.
int wall_between(int i, int j) {
  if (i > j) std::swap(i, j);
  return i == 0 && j == 3 ? wall_da : i;  // ab = 0, bc = 1, cd = 2
}

}  // namespace

std::array<std::uint8_t, slot_count> slot_permutation(const Cell_symmetry& g) {
  std::array<std::uint8_t, slot_count> p{};
  for (int i = 0; i < 4; ++i) {
    const int gi = g.corners[static_cast<std::size_t>(i)];
    p[static_cast<std::size_t>(slot_a + i)] = static_cast<std::uint8_t>(slot_a + gi);
    p[static_cast<std::size_t>(slot_a_in + i)] = static_cast<std::uint8_t>(slot_a_in + gi);
    const int w = wall_between(gi, g.corners[static_cast<std::size_t>((i + 1) % 4)]);
    p[static_cast<std::size_t>(slot_m_ab + i)] = static_cast<std::uint8_t>(slot_m_ab + w);
    p[static_cast<std::size_t>(slot_w_ab + i)] = static_cast<std::uint8_t>(slot_w_ab + w);
  }
  const bool b_fixed = g.corners[1] == 1;
  p[slot_x_b] = b_fixed ? slot_x_b : slot_x_d;
  p[slot_x_d] = b_fixed ? slot_x_d : slot_x_b;
  p[slot_m_q] = slot_m_q;
  p[slot_t1] = b_fixed ? slot_t1 : slot_t2;  // t1 is the triangle holding b
  p[slot_t2] = b_fixed ? slot_t2 : slot_t1;
  return p;
}

Wall_pattern permuted_walls(const Wall_pattern& template_walls, const Cell_symmetry& g) {
  Wall_pattern w{};
  for (int i = 0; i < 4; ++i)
    w[static_cast<std::size_t>(wall_between(g.corners[static_cast<std::size_t>(i)], g.corners[static_cast<std::size_t>((i + 1) % 4)]))] =
        template_walls[static_cast<std::size_t>(i)];
  return w;
}

namespace {

#include "buffer_template_data.inc"

Buffer_template unpack(const Wall_pattern& walls, const std::uint32_t* data) {
  Buffer_template t{walls, data[0], {}};
  t.hexes.resize(data[1]);
  for (std::size_t i = 0; i < t.hexes.size(); ++i)
    for (std::size_t c = 0; c < 8; ++c) t.hexes[i][c] = Vertex_id(data[2 + 8 * i + c]);
  return t;
}

}  // namespace

const Buffer_template& template_a16() {
  static const Buffer_template t = unpack(template_walls_a16, a16_data);
  return t;
}

const Buffer_template& template_b18() {
  static const Buffer_template t = unpack(template_walls_b18, b18_data);
  return t;
}

Buffer_template pillowed(const Buffer_template& t) {
  const Hex_mesh bare = Hex_mesh::from_hexes(t.hexes, t.vertex_count);
  const Hex_mesh layered = pillow(bare, bare.hex_indices().to_vector());
  return {t.walls, layered.vertex_count(), layered.hexes().values()};
}

std::vector<Hex_index> hexes_touching_boundary_badly(const std::vector<Hex>& hexes, const std::vector<Quad>& boundary) {
  std::set<std::vector<Vertex_id>> cells;  // sorted vertex sets of the boundary's edges and quads
  std::set<Vertex_id> on_boundary;
  for (const Quad& q : boundary) {
    cells.insert(sorted({q.begin(), q.end()}));
    for (int i = 0; i < 4; ++i) {
      cells.insert(sorted({q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>((i + 1) % 4)]}));
      on_boundary.insert(q[static_cast<std::size_t>(i)]);
    }
  }
  std::vector<Hex_index> bad;
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    std::vector<Vertex_id> touch;
    for (Vertex_id v : hexes[h])
      if (on_boundary.count(v)) touch.push_back(v);
    if (touch.size() > 1 && !cells.count(sorted(touch))) bad.push_back(hex_at(h));
  }
  return bad;
}

}  // namespace hexcomb::construct
