#include "hexcomb/surface/diagonal_collapse.hpp"

#include "hexcomb/kernel/union_find.hpp"

#include <algorithm>

namespace hexcomb {

std::optional<Chord_collapse> collapse_diagonals(const Quad_surface& s, std::span<const Diagonal> diagonals) {
  Union_find_of<Vertex_id> classes(s.vertex_count());
  Quad_map<bool> gone(s.quad_count(), false);
  for (const Diagonal& d : diagonals) {
    const Quad& q = s.quads()[d.quad];
    if (!classes.unite(q[static_cast<std::size_t>(d.corner)], q[static_cast<std::size_t>(d.corner + 2)]))
      return std::nullopt;
    gone[d.quad] = true;
  }
  Chord_collapse out;
  out.rep.resize(s.vertex_count());
  for (Vertex_id v : s.vertices()) out.rep[v] = classes.find(v);
  for (Quad_index q : s.quad_indices()) {
    if (gone[q]) continue;
    Quad m = s.quads()[q];
    for (Vertex_id& v : m) v = out.rep[v];
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
        if (m[i] == m[j]) return std::nullopt;
    out.kept.push_back(q);
    out.quads.push_back(m);
  }
  if (out.kept.empty()) return std::nullopt;
  return out;
}

}  // namespace hexcomb
