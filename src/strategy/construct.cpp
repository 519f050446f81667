#include "hexcomb/strategy/construct.hpp"

#include "construct_core.hpp"
#include "hexcomb/strategy/buffer_templates.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

namespace hexcomb::construct {
namespace {

constexpr Vertex_id unused = no_vertex;

// The template and symmetry that give a cell with these walls.
struct Placement {
  const Buffer_template* cell = nullptr;
  std::array<std::uint8_t, slot_count> slot{};
  bool reflection = false;
};

const Buffer_template& pillowed_a16() {
  static const Buffer_template t = pillowed(template_a16());
  return t;
}

const Buffer_template& pillowed_b18() {
  static const Buffer_template t = pillowed(template_b18());
  return t;
}

Placement placement_for(const Wall_pattern& walls, bool bare) {
  for (const Buffer_template* t : {bare ? &template_a16() : &pillowed_a16(), bare ? &template_b18() : &pillowed_b18()})
    for (const Cell_symmetry& g : cell_symmetries)
      if (permuted_walls(t->walls, g) == walls) return {t, slot_permutation(g), g.reflection};
  throw std::logic_error("construct: a cell with an even number of three-quad walls");
}

// The cells to pillow against the certificate's violations of c.  A
// violation names the hexes that meet badly, usually two of different cells
// (or of a cell and the core), and a cell pair often breaks several rules.
// Pillowing one of those cells usually mends them all, as its hexes then
// meet the other side in single cells of their common boundary: so each
// violation pillows the cell of its last hex that is not pillowed yet,
// unless one of its cells was flagged in this round already.  A violation
// without a cell's hex pillows the cells holding its vertices.  Whether any
// cell was newly flagged.
bool flag_violating_cells(const Construction& c, const Certificate& cert, Quad_map<std::uint8_t>& pillowed) {
  auto cell_of = [&](std::size_t h) {
    return quad_at(
        static_cast<std::size_t>(std::upper_bound(c.cell_begin.begin(), c.cell_begin.end(), h) - c.cell_begin.begin()) -
        1);
  };
  const Quad_map<std::uint8_t> before = pillowed;
  bool flagged = false;
  Vertex_map<std::uint8_t> named(c.vertex_count, 0);
  bool any_named = false;
  for (const Hex_violation& v : cert.violations) {
    std::vector<Quad_index> cells;
    for (Hex_index h : v.hexes)
      if (h.index() >= c.core_hexes) cells.push_back(cell_of(h.index()));
    if (cells.empty()) {
      for (Vertex_id x : v.vertices) named[x] = 1;
      any_named = any_named || !v.vertices.empty();
      continue;
    }
    if (std::any_of(cells.begin(), cells.end(), [&](Quad_index q) { return pillowed[q] && !before[q]; })) continue;
    const auto open = std::find_if(cells.rbegin(), cells.rend(), [&](Quad_index q) { return !pillowed[q]; });
    if (open == cells.rend()) continue;
    pillowed[*open] = 1;
    flagged = true;
  }
  if (!any_named) return flagged;
  for (Quad_index q : pillowed.keys())
    for (std::size_t h = c.cell_begin[q.index()]; h < c.cell_begin[q.index() + 1] && !pillowed[q]; ++h)
      if (std::any_of(c.hexes[h].begin(), c.hexes[h].end(), [&](Vertex_id x) { return named[x] != 0; })) {
        pillowed[q] = 1;
        flagged = true;
      }
  return flagged;
}

Construction fitted(const Quad_surface& s) {
  Quad_soup boundary;
  boundary.vertex_count = s.vertex_count();
  boundary.quads = s.quads();
  Quad_map<std::uint8_t> pillowed(s.quad_count(), 0);
  for (std::size_t round = 1;; ++round) {
    Construction c = construct_hexes(s, pillowed);
    c.fitting_rounds = round;
    // All pillowed is valid by the gluing condition.
    if (c.pillowed_cells == s.quad_count()) return c;
    const Certificate cert =
        certify(Hex_mesh::from_hexes(c.hexes, c.vertex_count), &boundary, std::numeric_limits<std::size_t>::max());
    if (cert.valid()) return c;
    if (round + 1 == max_fitting_rounds || !flag_violating_cells(c, cert, pillowed))
      std::fill(pillowed.begin(), pillowed.end(), 1);
  }
}

}  // namespace

Construction construct_hexes(const Quad_surface& s, Templates templates) {
  if (templates == Templates::fitted) return fitted(s);
  return construct_hexes(s, Quad_map<std::uint8_t>(s.quad_count(), templates == Templates::pillowed));
}

Construction construct_hexes(const Quad_surface& s, const Quad_map<std::uint8_t>& pillowed_cells) {
  Core core = build_core(s);
  const std::vector<std::uint8_t> three = three_quad_walls(s, core.edge_of_dart);
  Construction out;
  out.core_hexes = core.hexes.size();
  out.hexes = std::move(core.hexes);
  auto next = static_cast<std::uint32_t>(core.vertex_count);
  // Shared buffer vertices: a vertical midpoint per white vertex, a wall
  // vertex per T-join edge.
  Vertex_map<Vertex_id> vertical(s.vertex_count(), unused);
  std::vector<Vertex_id> wall(three.size(), unused);
  for (Vertex_id v : s.vertices())
    if (core.colour[v] == 1) vertical[v] = vertex_at(next++);
  for (std::size_t e = 0; e < three.size(); ++e)
    if (three[e]) wall[e] = vertex_at(next++);

  // The wall patterns in use, bare or pillowed, map to at most sixteen
  // placements; cache them.
  std::array<std::optional<Placement>, 32> placements;
  Vertex_map<Vertex_id> id(slot_count);
  Vertex_map<Vertex_id> local;
  for (Quad_index q : s.quad_indices()) {
    out.cell_begin.push_back(out.hexes.size());
    Wall_pattern walls{};
    const bool bare = pillowed_cells[q] == 0;
    out.pillowed_cells += !bare;
    int pattern = bare ? 0 : 16;
    for (int i = 0; i < 4; ++i) {
      walls[static_cast<std::size_t>(i)] = three[core.edge(q, i)] != 0;
      pattern |= walls[static_cast<std::size_t>(i)] << i;
    }
    auto& cached = placements[static_cast<std::size_t>(pattern)];
    if (!cached) cached = placement_for(walls, bare);
    const Placement& p = *cached;
    (p.cell->walls == template_walls_a16 ? out.a16_cells : out.b18_cells)++;

    for (int i = 0; i < 4; ++i) {
      const Vertex_id v = core.corner(s, q, i);
      const std::uint32_t e = core.edge(q, i);
      id[shifted(vertex_of(slot_a), static_cast<std::size_t>(i))] = v;
      id[shifted(vertex_of(slot_a_in), static_cast<std::size_t>(i))] = core.copy(v);
      id[shifted(vertex_of(slot_m_ab), static_cast<std::size_t>(i))] = core.edge_mid(e);
      id[shifted(vertex_of(slot_w_ab), static_cast<std::size_t>(i))] = wall[e];
    }
    id[vertex_of(slot_x_b)] = vertical[core.corner(s, q, 1)];
    id[vertex_of(slot_x_d)] = vertical[core.corner(s, q, 3)];
    id[vertex_of(slot_m_q)] = core.diagonal_mid(q);
    id[vertex_of(slot_t1)] = core.centre(q, 0);
    id[vertex_of(slot_t2)] = core.centre(q, 1);

    local.resize(p.cell->vertex_count);  // every entry is set below
    for (Vertex_id k : local.keys())
      local[k] = k.index() < slot_count ? id[Vertex_id(p.slot[k.index()])] : vertex_at(next++);
    for (const Hex& h : p.cell->hexes) {
      Hex g;
      for (std::size_t c = 0; c < 8; ++c) g[c] = local[h[c]];
      out.hexes.push_back(p.reflection ? inverted(g) : g);
    }
  }
  out.cell_begin.push_back(out.hexes.size());
  out.vertex_count = next;
  return out;
}

}  // namespace hexcomb::construct
