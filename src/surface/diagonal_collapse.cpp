#include "hexcomb/surface/diagonal_collapse.hpp"

#include <algorithm>
#include <numeric>

namespace hexcomb {

std::optional<Chord_collapse> collapse_diagonals(const Quad_surface& s, std::span<const Diagonal> diagonals) {
  std::vector<Vertex_id> parent(s.vertex_count());
  std::iota(parent.begin(), parent.end(), Vertex_id{0});
  const auto root = [&](Vertex_id x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<bool> gone(s.quad_count(), false);
  for (const Diagonal& d : diagonals) {
    const Quad& q = s.quads()[d.quad];
    const Vertex_id a = root(q[static_cast<std::size_t>(d.corner)]), b = root(q[static_cast<std::size_t>(d.corner + 2)]);
    if (a == b) return std::nullopt;
    parent[std::max(a, b)] = std::min(a, b);
    gone[d.quad] = true;
  }
  Chord_collapse out;
  out.rep.resize(s.vertex_count());
  for (Vertex_id v = 0; v < s.vertex_count(); ++v) out.rep[v] = root(v);
  for (std::size_t q = 0; q < s.quad_count(); ++q) {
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
