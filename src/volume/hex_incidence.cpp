#include "hex_incidence.hpp"

#include "hexcomb/volume/reference_hex.hpp"
#include "tuple_index.hpp"

#include <algorithm>

namespace hexcomb::detail {

namespace {

namespace ref = reference_hex;

// Builds the lists item -> owner given owner(item) (absent items skipped).
Incidence invert(const std::vector<std::uint32_t>& owner, std::size_t owners) {
  Incidence inc;
  inc.start.assign(owners + 1, 0);
  for (std::uint32_t o : owner)
    if (o != Hex_incidence::absent) ++inc.start[o + 1];
  for (std::size_t i = 0; i < owners; ++i) inc.start[i + 1] += inc.start[i];
  inc.items.resize(inc.start[owners]);
  std::vector<std::uint32_t> next(inc.start.begin(), inc.start.end() - 1);
  for (std::size_t k = 0; k < owner.size(); ++k)
    if (owner[k] != Hex_incidence::absent) inc.items[next[owner[k]]++] = static_cast<std::uint32_t>(k);
  return inc;
}

}  // namespace

int same_cycle(const Quad& a, const Quad& b) {
  int start = -1;
  for (int j = 0; j < 4; ++j)
    if (b[static_cast<std::size_t>(j)] == a[0]) start = j;
  if (start < 0) return 0;
  auto at = [&](int j) { return b[static_cast<std::size_t>((start + j + 4) % 4)]; };
  if (at(1) == a[1] && at(2) == a[2] && at(3) == a[3]) return 1;
  if (at(-1) == a[1] && at(-2) == a[2] && at(-3) == a[3]) return -1;
  return 0;
}

Hex_incidence::Hex_incidence(const Hex_map<Hex>& hexes, std::size_t vertex_count) {
  const std::size_t n = hexes.size();
  proper.assign(n, false);
  face_id.assign(6 * n, absent);
  edge_id.assign(12 * n, absent);
  std::vector<std::uint32_t> vertex_of(8 * n, absent);
  Tuple_index<4> face_index(3 * n + 16);
  Tuple_index<2> edge_index(3 * n + 16);
  for (Hex_index h : hexes.keys()) {
    const Hex& hex = hexes[h];
    const Hex s = sorted(hex);
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) continue;
    proper[h] = true;
    ++proper_hexes;
    for (std::size_t f = 0; f < 6; ++f) {
      const auto& c = ref::faces[f];
      face_id[Hex_mesh::face_use(h, static_cast<int>(f))] =
          face_index.insert(sorted(Quad{hex[c[0]], hex[c[1]], hex[c[2]], hex[c[3]]}));
    }
    for (std::size_t e = 0; e < 12; ++e) {
      const auto& c = ref::edges[e];
      edge_id[12 * h.index() + e] = edge_index.insert(sorted(std::array<Vertex_id, 2>{hex[c[0]], hex[c[1]]}));
    }
    for (std::size_t c = 0; c < 8; ++c) vertex_of[8 * h.index() + c] = hex[c].index();
  }
  faces.resize(face_index.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) faces[f] = face_index.key(f);
  edges.resize(edge_index.size());
  for (std::uint32_t e = 0; e < edges.size(); ++e) edges[e] = edge_index.key(e);
  face_uses = invert(face_id, faces.size());
  edge_uses = invert(edge_id, edges.size());
  vertex_uses = invert(vertex_of, vertex_count);
}

}  // namespace hexcomb::detail
