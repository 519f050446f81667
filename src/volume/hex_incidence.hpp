// The cell complex of a list of hexes by vertex tuples: every face and edge
// numbered by its vertex set (hashing, linear time) with its incidences.
// The certificate and the defect analysis read the mesh through this; the
// G-map is not needed for rules stated on vertex sets.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <vector>

namespace hexcomb::detail {

// Compressed incidence lists: the items of list i are items[start[i] .. start[i+1]).
struct Incidence {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> items;
  std::size_t size(std::size_t i) const { return start[i + 1] - start[i]; }
  const std::uint32_t* begin(std::size_t i) const { return items.data() + start[i]; }
  const std::uint32_t* end(std::size_t i) const { return items.data() + start[i + 1]; }
};

struct Hex_incidence {
  static constexpr std::uint32_t absent = 0xFFFFFFFFu;

  // Hexes with 8 distinct vertices take part; the others are left out
  // (face_id and edge_id absent) and reported by certify().
  Hex_map<bool> proper;
  std::vector<std::uint32_t> face_id;            // 6h + f -> face
  std::vector<std::uint32_t> edge_id;            // 12h + e -> edge
  std::vector<std::array<Vertex_id, 4>> faces;   // sorted vertex set of each face
  std::vector<std::array<Vertex_id, 2>> edges;   // sorted end vertices of each edge
  Incidence face_uses;                           // face -> 6h + f
  Incidence edge_uses;                           // edge -> 12h + e
  Incidence vertex_uses;                         // vertex -> 8h + c
  std::size_t proper_hexes = 0;

  explicit Hex_incidence(const Hex_map<Hex>& hexes, std::size_t vertex_count);
  std::size_t uses_of_face(std::uint32_t f) const { return face_uses.size(f); }
};

// True when a and b are the same 4-cycle; orientation is +1 when they run
// the same way, -1 when reversed, 0 when they are not the same cycle.
int same_cycle(const Quad& a, const Quad& b);

}  // namespace hexcomb::detail
