#include "hexcomb/volume/defects.hpp"

#include "hex_incidence.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "tuple_index.hpp"

#include <algorithm>

namespace hexcomb {

namespace {
namespace ref = reference_hex;
}

Defects defects(const Hex_mesh& mesh) {
  const auto& hexes = mesh.hexes();
  const detail::Hex_incidence cx(hexes, mesh.vertex_count());
  Defects out;

  // Two faces of one hex sharing two edges, by vertex pairs: only a hex with
  // repeated vertices can have them.
  for (Hex_index h : mesh.hex_indices()) {
    if (cx.proper[h]) continue;
    std::array<std::array<std::array<Vertex_id, 2>, 4>, 6> sides{};
    for (int f = 0; f < 6; ++f) {
      const Quad q = mesh.face(h, f);
      for (std::size_t i = 0; i < 4; ++i)
        sides[static_cast<std::size_t>(f)][i] = detail::sorted(std::array<Vertex_id, 2>{q[i], q[(i + 1) % 4]});
    }
    for (int a = 0; a < 6; ++a)
      for (int b = a + 1; b < 6; ++b) {
        std::size_t shared = 0;
        for (const auto& e : sides[static_cast<std::size_t>(a)])
          if (e[0] != e[1] && std::find(sides[static_cast<std::size_t>(b)].begin(), sides[static_cast<std::size_t>(b)].end(), e) !=
                                  sides[static_cast<std::size_t>(b)].end())
            ++shared;
        if (shared >= 2) out.faces_sharing_two_edges.push_back({h, a, b, shared});
      }
  }

  // The dual face graph: one edge per pair of hexes on an interior face.
  std::vector<std::pair<Hex_index, Hex_index>> dual_edges;
  for (std::uint32_t f = 0; f < cx.faces.size(); ++f) {
    const std::uint32_t* use = cx.face_uses.begin(f);
    for (std::size_t i = 0; i < cx.uses_of_face(f); ++i)
      for (std::size_t j = i + 1; j < cx.uses_of_face(f); ++j) {
        const Hex_index a = Hex_mesh::hex_of_use(use[i]), b = Hex_mesh::hex_of_use(use[j]);
        if (a == b) out.self_adjacent_hexes.push_back(a);
        else dual_edges.emplace_back(std::min(a, b), std::max(a, b));
      }
  }
  std::sort(dual_edges.begin(), dual_edges.end());
  for (std::size_t k = 0; k < dual_edges.size();) {
    std::size_t r = k;
    while (r < dual_edges.size() && dual_edges[r] == dual_edges[k]) ++r;
    if (r - k >= 2) out.hexes_sharing_faces.push_back({dual_edges[k].first, dual_edges[k].second, r - k});
    k = r;
  }
  std::sort(out.self_adjacent_hexes.begin(), out.self_adjacent_hexes.end());
  out.self_adjacent_hexes.erase(std::unique(out.self_adjacent_hexes.begin(), out.self_adjacent_hexes.end()),
                                out.self_adjacent_hexes.end());

  // Edge valences; an edge is on the boundary when a face through it is.
  out.edge_count = cx.edges.size();
  for (std::uint32_t e = 0; e < cx.edges.size(); ++e) {
    bool boundary = false;
    for (const std::uint32_t* u = cx.edge_uses.begin(e); u != cx.edge_uses.end(e) && !boundary; ++u)
      for (int f : ref::faces_of_edge(static_cast<int>(*u % 12)))
        boundary |= cx.uses_of_face(cx.face_id[6 * (*u / 12) + static_cast<std::size_t>(f)]) == 1;
    const std::size_t valence = cx.edge_uses.size(e);
    if (boundary) {
      ++out.boundary_valence[valence];
      if (valence != 2) out.singular_boundary_edges.push_back(cx.edges[e]);
    } else {
      ++out.interior_valence[valence];
      if (valence != 4) out.singular_interior_edges.push_back(cx.edges[e]);
    }
  }
  return out;
}

}  // namespace hexcomb
