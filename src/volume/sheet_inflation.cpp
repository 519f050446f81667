#include "hexcomb/volume/sheet_inflation.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/kernel/union_find.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

namespace hexcomb {

namespace ref = reference_hex;

namespace {

int corner_of_vertex(const Hex& h, Vertex_id v) {
  for (int k = 0; k < 8; ++k)
    if (h[static_cast<std::size_t>(k)] == v) return k;
  return -1;
}

// True when b lists the corners of a in the same cyclic order (a shared face
// of two consistently oriented hexes is listed in opposite orders).
bool same_cyclic_order(const Quad& a, const Quad& b) {
  for (std::size_t i = 0; i < 4; ++i)
    if (b[i] == a[0]) return b[(i + 1) % 4] == a[1];
  return false;
}

std::array<Vertex_id, 4> sorted_key(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

}  // namespace

Sheet_cut::Sheet_cut(const Hex_mesh& mesh) : mesh_(&mesh) {
  const std::size_t n = mesh.hex_count();
  neighbour_.assign(6 * n, no_hex);
  face_index_.assign(6 * n, no_boundary_face);
  stars_.resize(mesh.vertex_count());
  vertex_edges_.resize(mesh.vertex_count());
  vertex_faces_.resize(mesh.vertex_count());
  for (Hex_index h : mesh.hex_indices())
    for (int f = 0; f < 6; ++f) {
      const Dart d = Hex_mesh::dart(h, 8 * f);
      const Dart e = mesh.map().alpha(d, 3);
      if (e != d) {
        neighbour_[Hex_mesh::face_use(h, f)] = Hex_mesh::hex_of(e);
        continue;
      }
      const auto b = static_cast<std::uint32_t>(boundary_faces_.size());
      face_index_[Hex_mesh::face_use(h, f)] = b;
      boundary_faces_.push_back({h, f});
      for (Vertex_id v : mesh.face(h, f)) vertex_faces_[v].push_back(b);
    }
  for (Hex_index h : mesh.hex_indices())
    for (Vertex_id v : mesh.hexes()[h])
      if (stars_[v].empty() || stars_[v].back() != h) stars_[v].push_back(h);

  // Edges: the ring around (a, b) walks from hex to hex through the faces
  // holding the edge; it is closed when it comes back, else it is walked
  // from both boundary ends.
  std::map<std::pair<Vertex_id, Vertex_id>, std::uint32_t> edge_id;
  hex_edges_.assign(12 * n, 0);
  for (Hex_index h : mesh.hex_indices()) {
    const Hex& hex = mesh.hexes()[h];
    for (int le = 0; le < 12; ++le) {
      Vertex_id a = hex[static_cast<std::size_t>(ref::edges[le][0])];
      Vertex_id b = hex[static_cast<std::size_t>(ref::edges[le][1])];
      if (a > b) std::swap(a, b);
      auto [it, fresh] = edge_id.try_emplace({a, b}, static_cast<std::uint32_t>(edges_.size()));
      hex_edges_[12 * h.index() + static_cast<std::size_t>(le)] = it->second;
      if (!fresh) continue;
      Edge e;
      e.a = a;
      e.b = b;
      // Walk out of hex h through one face of the edge until back at h or
      // off the boundary; returns the hexes met after h, and the boundary
      // quad the walk stops at.
      struct Walk {
        std::vector<Hex_index> path;
        bool closed = false;
        std::uint32_t end = no_boundary_face;
      };
      const auto walk = [&](int exit_face) {
        Walk w;
        Hex_index cur = h;
        int face = exit_face;
        for (std::size_t guard = 0; guard <= n; ++guard) {
          const Hex_index next = neighbour(cur, face);
          if (next == no_hex) {
            w.end = boundary_face_at(cur, face);
            return w;
          }
          if (next == h) {
            w.closed = true;
            return w;
          }
          const Hex& nh = mesh.hexes()[next];
          const int ca = corner_of_vertex(nh, a), cb = corner_of_vertex(nh, b);
          const int nle = ca < 0 || cb < 0 ? -1 : ref::edge_between(ca, cb);
          if (nle < 0) return w;
          // Leave next through its other face at the edge (not the one shared with cur).
          const auto faces = ref::faces_of_edge(nle);
          const int entry = neighbour(next, faces[0]) == cur ? 0 : 1;
          w.path.push_back(next);
          cur = next;
          face = faces[static_cast<std::size_t>(1 - entry)];
        }
        return w;
      };
      const auto faces = ref::faces_of_edge(le);
      const Walk forward = walk(faces[1]);
      if (forward.closed) {
        e.ring.push_back(h);
        e.ring.insert(e.ring.end(), forward.path.begin(), forward.path.end());
        e.closed = true;
      } else {
        const Walk backward = walk(faces[0]);
        e.ring.assign(backward.path.rbegin(), backward.path.rend());
        e.ring.push_back(h);
        e.ring.insert(e.ring.end(), forward.path.begin(), forward.path.end());
        e.ends = {backward.end, forward.end};
      }
      vertex_edges_[a].push_back(it->second);
      vertex_edges_[b].push_back(it->second);
      edges_.push_back(std::move(e));
    }
  }
}

std::int8_t Sheet_cut::face_side(std::size_t b, std::span<const std::int8_t> side) const {
  const std::size_t n = mesh_->hex_count();
  return side.size() > n ? side[n + b] : side_of(side, boundary_faces_[b].first);
}

int Sheet_cut::inner_changes(std::size_t e, std::span<const std::int8_t> side) const {
  const auto& r = edges_[e].ring;
  int c = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) c += side_of(side, r[i]) != side_of(side, r[i + 1]);
  if (edges_[e].closed && r.size() > 1) c += side_of(side, r.back()) != side_of(side, r.front());
  return c;
}

int Sheet_cut::changes(std::size_t e, std::span<const std::int8_t> side) const {
  const Edge& edge = edges_[e];
  int c = inner_changes(e, side);
  if (!edge.closed && edge.ends[0] != no_boundary_face && edge.ends[1] != no_boundary_face) {
    c += face_side(edge.ends[0], side) != side_of(side, edge.ring.front());
    c += face_side(edge.ends[1], side) != side_of(side, edge.ring.back());
  }
  return c;
}

std::optional<std::string> Sheet_cut::edge_problem(std::size_t e, std::span<const std::int8_t> side) const {
  const Edge& edge = edges_[e];
  if (!edge.closed) {
    if (edge.ends[0] == no_boundary_face || edge.ends[1] == no_boundary_face)
      return fmt::format("the hexes around boundary edge ({},{}) do not close up", edge.a, edge.b);
    if (inner_changes(e, side) > 1 || changes(e, side) > 2)
      return fmt::format("the surface folds onto the boundary along edge ({},{})", edge.a, edge.b);
    return std::nullopt;
  }
  const int c = changes(e, side);
  if (c == 0 || c == 2 || (c == 4 && edge.ring.size() == 4)) return std::nullopt;
  return fmt::format("{} parts of the surface meet at edge ({},{}) of degree {}", c, edge.a, edge.b, edge.ring.size());
}

std::size_t Sheet_cut::star_index(Vertex_id v, Hex_index h) const {
  const auto& s = stars_[v];
  return static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), h) - s.begin());
}

std::size_t Sheet_cut::face_node(Vertex_id v, std::uint32_t b) const {
  const auto& bf = vertex_faces_[v];
  return stars_[v].size() + static_cast<std::size_t>(std::lower_bound(bf.begin(), bf.end(), b) - bf.begin());
}

std::vector<std::uint32_t> Sheet_cut::regions(Vertex_id v, std::span<const std::int8_t> side, std::size_t* count) const {
  const auto& s = stars_[v];
  Union_find nodes(s.size() + vertex_faces_[v].size());
  const auto join = [&](std::size_t i, std::size_t j) {
    nodes.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  };
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int f : ref::faces_at_corner(corner_of_vertex(mesh_->hexes()[s[i]], v))) {
      const Hex_index nb = neighbour(s[i], f);
      if (nb == no_hex) {
        // Through its boundary quad to the outside there.
        const std::uint32_t b = boundary_face_at(s[i], f);
        if (face_side(b, side) == side_of(side, s[i])) join(i, face_node(v, b));
        continue;
      }
      if (side_of(side, nb) == side_of(side, s[i])) join(i, star_index(v, nb));
    }
  // Outside, boundary quads meet across the boundary edges at v.
  for (std::uint32_t e : vertex_edges_[v]) {
    const Edge& edge = edges_[e];
    if (edge.closed || edge.ends[0] == no_boundary_face || edge.ends[1] == no_boundary_face) continue;
    if (face_side(edge.ends[0], side) == face_side(edge.ends[1], side))
      join(face_node(v, edge.ends[0]), face_node(v, edge.ends[1]));
  }
  constexpr std::uint32_t unset = 0xFFFFFFFFu;
  std::vector<std::uint32_t> label(nodes.size(), unset), out(nodes.size());
  std::size_t next = 0;
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    const std::uint32_t r = nodes.find(i);
    if (label[r] == unset) label[r] = static_cast<std::uint32_t>(next++);
    out[i] = label[r];
  }
  *count = next;
  return out;
}

std::size_t Sheet_cut::crossing_edges_at(Vertex_id v, std::span<const std::int8_t> side) const {
  std::size_t x = 0;
  for (std::uint32_t e : vertex_edges_[v]) x += edges_[e].closed && changes(e, side) == 4;
  return x;
}

bool Sheet_cut::on_boundary(Vertex_id v) const {
  return std::any_of(vertex_edges_[v].begin(), vertex_edges_[v].end(), [&](std::uint32_t e) { return !edges_[e].closed; });
}

std::optional<std::string> Sheet_cut::vertex_problem(Vertex_id v, std::span<const std::int8_t> side) const {
  std::size_t r = 0;
  regions(v, side, &r);
  const std::size_t x = crossing_edges_at(v, side);
  const bool ok = on_boundary(v) ? (x == 0 && r <= 2) || (x == 1 && r == 4)
                                 : (x == 0 && r <= 2) || (x == 2 && r == 4) || (x == 6 && r == 8);
  if (ok) return std::nullopt;
  return fmt::format("the surface is not an immersion at vertex {}: {} crossing edges, {} regions", v, x, r);
}

// The construction of inflate_sheet, with the copy of every (hex, corner).
struct Sheet_inflator {
  const Sheet_cut& cut;
  std::span<const std::int8_t> side;
  Inflated_sheet out;
  Vertex_map<std::vector<std::uint32_t>> region_of;    // per vertex, per star hex
  Vertex_map<std::vector<Vertex_id>> copy_of_region;   // per vertex, per region
  std::map<std::array<Vertex_id, 4>, Quad> faces;      // faces of new hexes, outward

  Vertex_id copy(Hex_index hex, Vertex_id v) const { return copy_of_region[v][region_of[v][cut.star_index(v, hex)]]; }

  // The copy of v outside boundary quad b.
  Vertex_id outside_copy(std::uint32_t b, Vertex_id v) const { return copy_of_region[v][region_of[v][cut.face_node(v, b)]]; }

  void add_faces(const Hex& g) {
    for (const auto& f : ref::faces) {
      const Quad q{g[f[0]], g[f[1]], g[f[2]], g[f[3]]};
      faces[sorted_key(q)] = q;
    }
  }

  // Turns g inside out if it disagrees with a new hex it shares a face with;
  // false when it shares none.
  bool orient(Hex& g) {
    for (const auto& f : ref::faces) {
      const Quad q{g[f[0]], g[f[1]], g[f[2]], g[f[3]]};
      const auto it = faces.find(sorted_key(q));
      if (it == faces.end()) continue;
      if (same_cyclic_order(q, it->second)) g = inverted(g);
      return true;
    }
    return false;
  }

  std::optional<std::string> run() {
    const Hex_mesh& mesh = cut.mesh();
    const std::size_t nv = mesh.vertex_count();
    for (std::size_t e = 0; e < cut.edge_count(); ++e)
      if (auto p = cut.edge_problem(e, side)) return p;
    region_of.resize(nv);
    copy_of_region.resize(nv);
    out.original = identity_map<Vertex_id>(nv);
    for (Vertex_id v : vertices(nv)) {
      if (cut.stars_[v].empty()) continue;
      if (auto p = cut.vertex_problem(v, side)) return p;
      std::size_t r = 0;
      region_of[v] = cut.regions(v, side, &r);
      copy_of_region[v].resize(r);
      copy_of_region[v][0] = v;
      for (std::size_t k = 1; k < r; ++k) {
        copy_of_region[v][k] = vertex_at(out.original.size());
        out.original.push_back(v);
      }
    }
    out.vertex_count = out.original.size();
    if (mesh.has_points()) place_copies();
    for (Hex_index h : mesh.hex_indices()) {
      Hex g{};
      for (std::size_t k = 0; k < 8; ++k) g[k] = copy(h, mesh.hexes()[h][k]);
      out.hexes.push_back(g);
    }
    // One hex per quad of Σ, from the side-0 hex's copies (bottom, listed
    // outward from it, so pointing into the new hex) to the side-1 hex's.
    for (Hex_index h : mesh.hex_indices()) {
      if (Sheet_cut::side_of(side, h) != 0) continue;
      for (int f = 0; f < 6; ++f) {
        const Hex_index nb = cut.neighbour(h, f);
        if (nb == no_hex || Sheet_cut::side_of(side, nb) != 1) continue;
        const Quad q = mesh.face(h, f);
        Hex g{};
        for (std::size_t k = 0; k < 4; ++k) {
          g[k] = copy(h, q[k]);
          g[k + 4] = copy(nb, q[k]);
        }
        out.hexes.push_back(g);
        add_faces(g);
        ++out.sheet_hexes;
      }
    }
    // One hex over each boundary quad of Σ, from its hex's copies to the
    // copies outside it.
    for (std::uint32_t b = 0; b < cut.boundary_face_count(); ++b) {
      const auto [h, f] = cut.boundary_face(b);
      if (cut.face_side(b, side) == Sheet_cut::side_of(side, h)) continue;
      const Quad q = mesh.face(h, f);
      Hex g{};
      for (std::size_t k = 0; k < 4; ++k) {
        g[k] = copy(h, q[k]);
        g[k + 4] = outside_copy(b, q[k]);
      }
      out.hexes.push_back(g);
      add_faces(g);
      ++out.sheet_hexes;
    }
    // One hex per self-crossing edge: the four copies at each end.
    std::map<Vertex_id, std::vector<std::size_t>> crossings_at;
    for (std::size_t e = 0; e < cut.edge_count(); ++e) {
      const auto& edge = cut.edges_[e];
      if (!edge.closed || cut.changes(e, side) != 4) continue;
      Hex g{};
      for (std::size_t k = 0; k < 4; ++k) {
        g[k] = copy(edge.ring[k], edge.a);
        g[k + 4] = copy(edge.ring[k], edge.b);
      }
      Hex sorted = g;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        return fmt::format("the surface's self-intersection along edge ({},{}) does not split its ends in four", edge.a,
                           edge.b);
      if (!orient(g)) return fmt::format("no sheet hex next to the self-intersection along ({},{})", edge.a, edge.b);
      out.hexes.push_back(g);
      ++out.column_hexes;
      crossings_at[edge.a].push_back(out.hexes.size() - 1);
      crossings_at[edge.b].push_back(out.hexes.size() - 1);
    }
    for (const auto& [v, columns] : crossings_at) {
      if (columns.size() == 6)
        for (std::size_t c : columns) add_faces(out.hexes[c]);
    }
    // One hex per triple point: its eight regions are the corners of a cube
    // whose edges join regions separated by one quad of Σ at the vertex.
    for (const auto& [v, columns] : crossings_at) {
      if (columns.size() != 6) continue;
      if (auto p = add_triple_hex(v)) return p;
    }
    return std::nullopt;
  }

  void place_copies() {
    const Hex_mesh& mesh = cut.mesh();
    const auto& p = mesh.points();
    out.points.resize(out.vertex_count);
    for (Vertex_id c : vertices(out.vertex_count)) out.points[c] = p[out.original[c]];
    const auto centre = [&](const auto& vertices) {
      Point m{0, 0, 0};
      for (Vertex_id w : vertices)
        for (std::size_t k = 0; k < 3; ++k) m[k] += p[w][k] / static_cast<double>(vertices.size());
      return m;
    };
    for (Vertex_id v : mesh.vertices()) {
      if (copy_of_region[v].size() < 2) continue;
      const auto& s = cut.stars_[v];
      const auto& bf = cut.vertex_faces_[v];
      std::vector<Point> sum(copy_of_region[v].size(), Point{0, 0, 0});
      std::vector<double> weight(copy_of_region[v].size(), 0);
      const auto add = [&](std::uint32_t region, const Point& c, double w) {
        for (std::size_t k = 0; k < 3; ++k) sum[region][k] += w * c[k];
        weight[region] += w;
      };
      for (std::size_t i = 0; i < s.size(); ++i) add(region_of[v][i], centre(mesh.hexes()[s[i]]), 1.0);
      // A region outside the mesh only (under a boundary quad of Σ) has no hex.
      for (std::size_t i = 0; i < bf.size(); ++i) {
        const auto [h, f] = cut.boundary_face(bf[i]);
        add(region_of[v][s.size() + i], centre(mesh.face(h, f)), 1e-3);
      }
      for (std::size_t r = 0; r < sum.size(); ++r) {
        if (weight[r] == 0) continue;
        Point& q = out.points[copy_of_region[v][r]];
        for (std::size_t k = 0; k < 3; ++k) q[k] += (sum[r][k] / weight[r] - q[k]) / 3;
      }
    }
  }

  std::optional<std::string> add_triple_hex(Vertex_id v) {
    const Hex_mesh& mesh = cut.mesh();
    const auto& s = cut.stars_[v];
    std::array<std::array<bool, 8>, 8> adj{};
    for (std::size_t i = 0; i < s.size(); ++i)
      for (int f : ref::faces_at_corner(corner_of_vertex(mesh.hexes()[s[i]], v))) {
        const Hex_index nb = cut.neighbour(s[i], f);
        if (nb == no_hex || Sheet_cut::side_of(side, nb) == Sheet_cut::side_of(side, s[i])) continue;
        const std::size_t j = cut.star_index(v, nb);
        adj[region_of[v][i]][region_of[v][j]] = adj[region_of[v][j]][region_of[v][i]] = true;
      }
    const auto neighbours = [&](std::size_t r) {
      std::vector<std::size_t> n;
      for (std::size_t t = 0; t < 8; ++t)
        if (adj[r][t]) n.push_back(t);
      return n;
    };
    const auto common = [&](std::size_t a, std::size_t b, std::size_t except) -> int {
      for (std::size_t t = 0; t < 8; ++t)
        if (t != except && adj[a][t] && adj[b][t]) return static_cast<int>(t);
      return -1;
    };
    const auto problem = [&] { return fmt::format("the eight regions at the triple point {} are not a cube", v); };
    for (std::size_t r = 0; r < 8; ++r)
      if (neighbours(r).size() != 3) return problem();
    const auto n0 = neighbours(0);
    const int c2 = common(n0[0], n0[1], 0), c5 = common(n0[0], n0[2], 0), c7 = common(n0[1], n0[2], 0);
    if (c2 < 0 || c5 < 0 || c7 < 0) return problem();
    int c6 = -1;
    for (std::size_t t = 0; t < 8; ++t)
      if (adj[static_cast<std::size_t>(c2)][t] && adj[static_cast<std::size_t>(c5)][t] &&
          adj[static_cast<std::size_t>(c7)][t])
        c6 = static_cast<int>(t);
    if (c6 < 0) return problem();
    const std::array<std::size_t, 8> corner{0, n0[0], static_cast<std::size_t>(c2), n0[1], n0[2],
                                            static_cast<std::size_t>(c5), static_cast<std::size_t>(c6),
                                            static_cast<std::size_t>(c7)};
    Hex g{};
    for (std::size_t k = 0; k < 8; ++k) g[k] = copy_of_region[v][corner[k]];
    if (!orient(g)) return problem();
    out.hexes.push_back(g);
    ++out.triple_hexes;
    return std::nullopt;
  }
};

Sheet_inflation inflate_sheet(const Sheet_cut& cut, std::span<const std::int8_t> side) {
  Sheet_inflation result;
  const std::size_t n = cut.mesh().hex_count();
  if (side.size() != n && side.size() != n + cut.boundary_face_count()) {
    result.reason =
        fmt::format("{} sides for {} hexes and {} boundary quads", side.size(), n, cut.boundary_face_count());
    return result;
  }
  for (std::int8_t x : side)
    if (x != 0 && x != 1) {
      result.reason = fmt::format("a side is {}, not 0 or 1", static_cast<int>(x));
      return result;
    }
  Sheet_inflator inflator{cut, side, {}, {}, {}, {}};
  if (auto p = inflator.run())
    result.reason = std::move(*p);
  else result.sheet = std::move(inflator.out);
  return result;
}

std::vector<std::uint32_t> inflated_sheets(const Sheet_analysis& analysis, std::size_t old_hexes,
                                           std::size_t sheet_hexes) {
  int vertical = 0;  // a dart on edge 0-4: the sheet hex's bottom and top are the two sides of Σ
  while (ref::edge_of(vertical) != 8) ++vertical;
  std::vector<std::uint32_t> out;
  for (Hex_index h : Handle_range(hex_at(old_hexes), hex_at(old_hexes + sheet_hexes)))
    out.push_back(analysis.sheet_of_dart[Hex_mesh::dart(h, vertical)]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::optional<Collapsed_sheet> collapse_sheet(const Hex_mesh& mesh, std::size_t sheet) {
  const Sheet_analysis analysis = sheets(mesh);
  if (sheet >= analysis.sheets.size()) return std::nullopt;
  Union_find_of<Vertex_id> classes(mesh.vertex_count());
  const Gmap<3>& g = mesh.map();
  for (Dart d : g.darts())
    if (analysis.sheet_of_dart[d] == sheet) classes.unite(mesh.vertex(d), mesh.vertex(g.alpha(d, 0)));
  Collapsed_sheet out;
  out.vertex_count = mesh.vertex_count();
  out.representative.resize(mesh.vertex_count());
  for (Vertex_id v : mesh.vertices()) out.representative[v] = classes.find(v);
  const auto& gone = analysis.sheets[sheet].hexes;
  for (Hex_index h : mesh.hex_indices()) {
    if (std::binary_search(gone.begin(), gone.end(), h)) continue;
    Hex t = mesh.hexes()[h];
    for (Vertex_id& v : t) v = out.representative[v];
    Hex sorted = t;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return std::nullopt;
    out.hexes.push_back(t);
  }
  return out;
}

}  // namespace hexcomb
