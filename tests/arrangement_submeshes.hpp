// Test inputs for the sheet claim: the face-connected sub-meshes of a valid
// mesh (breadth-first prefixes from each seed hex) that certify on their own.
// They are valid meshes of other boundaries, and cut the sheets of the big
// mesh into surfaces with fewer self-intersections.
#pragma once

#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <algorithm>
#include <vector>

namespace hexcomb::test {

template <typename F>
void for_each_valid_submesh(const Hex_mesh& mesh, std::size_t seeds, F&& f) {
  for (Hex_index seed : hex_indices(std::min(seeds, mesh.hex_count()))) {
    std::vector<Hex_index> order{seed};
    Hex_map<bool> in(mesh.hex_count(), false);
    in[seed] = true;
    for (std::size_t i = 0; i < order.size(); ++i)
      for (int face = 0; face < 6; ++face) {
        const Dart d = Hex_mesh::dart(order[i], 8 * face);
        const Dart e = mesh.map().alpha(d, 3);
        if (e != d && !in[Hex_mesh::hex_of(e)]) {
          in[Hex_mesh::hex_of(e)] = true;
          order.push_back(Hex_mesh::hex_of(e));
        }
      }
    for (std::size_t k = 1; k <= order.size(); ++k) {
      Vertex_map<Vertex_id> id(mesh.vertex_count(), no_vertex);
      std::vector<Hex> hexes;
      std::uint32_t n = 0;
      for (std::size_t i = 0; i < k; ++i) {
        Hex h = mesh.hexes()[order[i]];
        for (Vertex_id& v : h) {
          if (id[v] == no_vertex) id[v] = vertex_at(n++);
          v = id[v];
        }
        hexes.push_back(h);
      }
      const Hex_mesh sub = Hex_mesh::from_hexes(std::move(hexes), n);
      if (certify(sub, nullptr, 1).valid()) f(sub);
    }
  }
}

}  // namespace hexcomb::test
