#include "hexcomb/volume/sheet_labels.hpp"

#include "hexcomb/kernel/union_find.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "reference_tables.hpp"

#include <algorithm>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

// The direction of the hex's local edge joining corners a and b.
int direction_between(int a, int b) {
  return ref::edge_direction[static_cast<std::size_t>(
      reference_tables::edge_between[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)])];
}

}  // namespace

std::vector<std::vector<Hex_index>> Sheet_labels::hexes_of_sheets() const {
  std::vector<std::vector<Hex_index>> out(count);
  for (Hex_index h : of_hex.keys())
    for (std::uint32_t s : of_hex[h])
      if (out[s].empty() || out[s].back() != h) out[s].push_back(h);
  return out;
}

Sheet_labels sheet_labels(const Hex_mesh& mesh) {
  // Inside a hex the four parallel edges of a direction are one sheet's
  // (opposite edges of a face, the two faces at an edge).  A glued face
  // carries the sheets of its two edge directions into the other hex, along
  // the edges with the same end vertices.
  const Hex_map<Hex>& hexes = mesh.hexes();
  const std::size_t n = hexes.size();
  Union_find sheet(3 * n);
  const auto at = [](Hex_index h, int direction) {
    return static_cast<std::uint32_t>(3 * h.index() + static_cast<std::size_t>(direction));
  };
  // The corner of face use w at vertex v (within the face: a broken hex may
  // repeat v elsewhere).
  auto corner_at = [&](Hex_mesh::Face_use w, Vertex_id v) {
    for (int c : ref::faces[static_cast<std::size_t>(Hex_mesh::face_of_use(w))])
      if (hexes[Hex_mesh::hex_of_use(w)][static_cast<std::size_t>(c)] == v) return c;
    return -1;
  };
  for (Hex_index h : mesh.hex_indices())
    for (int f = 0; f < 6; ++f) {
      const Hex_mesh::Face_use w = mesh.glued_face(h, f);
      if (w == Hex_mesh::no_face || w < Hex_mesh::face_use(h, f)) continue;
      const Hex_index h2 = Hex_mesh::hex_of_use(w);
      const auto& fc = ref::faces[static_cast<std::size_t>(f)];
      for (int side = 0; side < 2; ++side) {
        const int a = fc[static_cast<std::size_t>(side)], b = fc[static_cast<std::size_t>(side + 1)];
        const int a2 = corner_at(w, hexes[h][static_cast<std::size_t>(a)]);
        const int b2 = corner_at(w, hexes[h][static_cast<std::size_t>(b)]);
        sheet.unite(at(h, direction_between(a, b)), at(h2, direction_between(a2, b2)));
      }
    }
  // sheets() numbers sheets by their smallest dart, and the smallest dart of
  // (hex, direction) is ref::first_dart_in_direction's.
  std::array<int, 3> by_first_dart{0, 1, 2};
  std::sort(by_first_dart.begin(), by_first_dart.end(), [](int a, int b) {
    return ref::first_dart_in_direction[static_cast<std::size_t>(a)] <
           ref::first_dart_in_direction[static_cast<std::size_t>(b)];
  });
  constexpr std::uint32_t unset = 0xFFFFFFFFu;
  std::vector<std::uint32_t> label(3 * n, unset);
  Sheet_labels out;
  out.of_hex.resize(n);
  for (Hex_index h : mesh.hex_indices())
    for (int d : by_first_dart) {
      const std::uint32_t r = sheet.find(at(h, d));
      if (label[r] == unset) label[r] = static_cast<std::uint32_t>(out.count++);
      out.of_hex[h][static_cast<std::size_t>(d)] = label[r];
    }
  return out;
}

}  // namespace hexcomb
