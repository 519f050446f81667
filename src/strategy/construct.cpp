#include "hexcomb/strategy/construct.hpp"

#include "construct_core.hpp"
#include "hexcomb/strategy/buffer_templates.hpp"

#include <optional>
#include <stdexcept>

namespace hexcomb::construct {
namespace {

constexpr Vertex_id unused = 0xffffffffu;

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

Placement placement_for(const Wall_pattern& walls, Templates templates) {
  const bool bare = templates == Templates::bare;
  for (const Buffer_template* t : {bare ? &template_a16() : &pillowed_a16(), bare ? &template_b18() : &pillowed_b18()})
    for (const Cell_symmetry& g : cell_symmetries)
      if (permuted_walls(t->walls, g) == walls) return {t, slot_permutation(g), g.reflection};
  throw std::logic_error("construct: a cell with an even number of three-quad walls");
}

}  // namespace

Construction construct_hexes(const Quad_surface& s, Templates templates) {
  Core core = build_core(s);
  const std::vector<std::uint8_t> three = three_quad_walls(s, core.edge_of_dart);
  Construction out;
  out.core_hexes = core.hexes.size();
  out.hexes = std::move(core.hexes);
  Vertex_id next = static_cast<Vertex_id>(core.vertex_count);
  // Shared buffer vertices: a vertical midpoint per white vertex, a wall
  // vertex per T-join edge.
  std::vector<Vertex_id> vertical(s.vertex_count(), unused), wall(three.size(), unused);
  for (std::size_t v = 0; v < s.vertex_count(); ++v)
    if (core.colour[v] == 1) vertical[v] = next++;
  for (std::size_t e = 0; e < three.size(); ++e)
    if (three[e]) wall[e] = next++;

  // The four wall patterns in use map to at most eight placements; cache them.
  std::array<std::optional<Placement>, 16> placements;
  std::array<Vertex_id, slot_count> id{};
  std::vector<Vertex_id> local;
  for (std::size_t q = 0; q < s.quad_count(); ++q) {
    Wall_pattern walls{};
    int pattern = 0;
    for (int i = 0; i < 4; ++i) {
      walls[static_cast<std::size_t>(i)] = three[core.edge(q, i)] != 0;
      pattern |= walls[static_cast<std::size_t>(i)] << i;
    }
    auto& cached = placements[static_cast<std::size_t>(pattern)];
    if (!cached) cached = placement_for(walls, templates);
    const Placement& p = *cached;
    (p.cell->walls == template_walls_a16 ? out.a16_cells : out.b18_cells)++;

    for (int i = 0; i < 4; ++i) {
      const Vertex_id v = core.corner(s, q, i);
      const std::uint32_t e = core.edge(q, i);
      id[static_cast<std::size_t>(slot_a + i)] = v;
      id[static_cast<std::size_t>(slot_a_in + i)] = core.copy(v);
      id[static_cast<std::size_t>(slot_m_ab + i)] = core.edge_mid(e);
      id[static_cast<std::size_t>(slot_w_ab + i)] = wall[e];
    }
    id[slot_x_b] = vertical[core.corner(s, q, 1)];
    id[slot_x_d] = vertical[core.corner(s, q, 3)];
    id[slot_m_q] = core.diagonal_mid(q);
    id[slot_t1] = core.centre(q, 0);
    id[slot_t2] = core.centre(q, 1);

    local.assign(p.cell->vertex_count, unused);
    for (std::size_t k = 0; k < slot_count; ++k) local[k] = id[p.slot[k]];
    for (std::size_t k = slot_count; k < local.size(); ++k) local[k] = next++;
    for (const Hex& h : p.cell->hexes) {
      Hex g;
      for (std::size_t c = 0; c < 8; ++c) g[c] = local[h[c]];
      out.hexes.push_back(p.reflection ? inverted(g) : g);
    }
  }
  out.vertex_count = next;
  return out;
}

}  // namespace hexcomb::construct
