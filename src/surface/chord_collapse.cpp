#include "hexcomb/surface/chord_collapse.hpp"

#include "hexcomb/kernel/union_find.hpp"

#include <algorithm>
#include <map>

namespace hexcomb {

std::optional<Chord_collapse> collapse_chord(const Quad_surface& s, const Chords& chords, std::size_t c) {
  Quad_map<bool> strip(s.quad_count(), false);
  Union_find_of<Vertex_id> classes(s.vertex_count());
  for (Dart d : chords.darts(c)) {
    const Quad_index q = Quad_surface::quad_of(d);
    const auto e = static_cast<std::size_t>(Quad_surface::side_of(d));
    strip[q] = true;
    const Quad& quad = s.quads()[q];
    // The chord crosses the rungs (sides e and e+2): their ends are glued.
    for (auto [x, y] : {std::pair{quad[e], quad[(e + 1) % 4]}, std::pair{quad[(e + 3) % 4], quad[(e + 2) % 4]}})
      classes.unite(x, y);
  }
  Chord_collapse out;
  out.rep.resize(s.vertex_count());
  for (Vertex_id v : s.vertices()) out.rep[v] = classes.find(v);
  for (Quad_index q : s.quad_indices()) {
    if (strip[q]) continue;
    out.kept.push_back(q);
    Quad m = s.quads()[q];
    for (Vertex_id& v : m) v = out.rep[v];
    out.quads.push_back(m);
  }
  if (out.kept.empty()) return std::nullopt;
  // Two kept quads glued by the collapse met a strip quad in s, each on its
  // own side of the strip; kept quads adjacent in s are on the same side.
  // The collapsed surface is built (and checked) by the caller; here the
  // sides are propagated along its edges.
  std::map<std::pair<Vertex_id, Vertex_id>, std::vector<std::pair<std::size_t, bool>>> at_edge;
  for (std::size_t k = 0; k < out.kept.size(); ++k)
    for (int side = 0; side < 4; ++side) {
      const Quad_index q = out.kept[k];
      const bool on_loop = strip[Quad_surface::quad_of(s.map().alpha(Quad_surface::dart(q, 2 * side), 2))];
      Vertex_id a = out.quads[k][static_cast<std::size_t>(side)], b = out.quads[k][static_cast<std::size_t>((side + 1) % 4)];
      if (a > b) std::swap(a, b);
      at_edge[{a, b}].push_back({k, on_loop});
    }
  out.side.assign(out.kept.size(), -1);
  std::vector<std::vector<std::pair<std::size_t, bool>>> links(out.kept.size());
  for (const auto& [edge, uses] : at_edge) {
    if (uses.size() != 2 || uses[0].second != uses[1].second) return std::nullopt;  // not a closed surface
    links[uses[0].first].push_back({uses[1].first, uses[0].second});
    links[uses[1].first].push_back({uses[0].first, uses[0].second});
  }
  for (std::size_t start = 0; start < out.kept.size(); ++start) {
    if (out.side[start] != -1) continue;
    out.side[start] = 0;
    std::vector<std::size_t> queue{start};
    for (std::size_t i = 0; i < queue.size(); ++i)
      for (auto [other, flip] : links[queue[i]]) {
        const auto want = static_cast<std::int8_t>(out.side[queue[i]] ^ static_cast<std::int8_t>(flip));
        if (out.side[other] == -1) {
          out.side[other] = want;
          queue.push_back(other);
        } else if (out.side[other] != want) {
          return std::nullopt;
        }
      }
  }
  return out;
}

Compact_collapse compact(const Chord_collapse& collapse, std::size_t vertex_count, std::string name) {
  Compact_collapse out;
  out.soup.name = std::move(name);
  Vertex_map<Vertex_id> id(vertex_count, no_vertex);
  for (Quad q : collapse.quads) {
    for (Vertex_id& v : q) {
      if (id[v] == no_vertex) {
        id[v] = vertex_at(out.original.size());
        out.original.push_back(v);
      }
      v = id[v];
    }
    out.soup.quads.push_back(q);
  }
  out.soup.vertex_count = out.original.size();
  return out;
}

}  // namespace hexcomb
