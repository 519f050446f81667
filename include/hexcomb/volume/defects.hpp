// Defects of a hex mesh in the terms of Suzuki, Takahashi and Shepherd
// ("convexity lost"): two faces of one hex sharing two edges, two hexes
// sharing two or more faces, self-adjacent hexes, and whether the dual face
// graph (a node per hex, an edge per interior face) is simple; with the
// edge valences (hexes around each edge) and the singular edges.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace hexcomb {

struct Hex_pair_defect {
  Hex_index first, second;  // first < second
  std::size_t shared_faces;
};

struct Face_pair_defect {
  Hex_index hex;
  int first_face, second_face;  // reference faces of the hex
  std::size_t shared_edges;
};

struct Defects {
  std::vector<Face_pair_defect> faces_sharing_two_edges;
  std::vector<Hex_pair_defect> hexes_sharing_faces;    // pairs sharing two or more faces
  std::vector<Hex_index> self_adjacent_hexes;          // a face shared with itself
  bool dual_graph_simple() const { return hexes_sharing_faces.empty() && self_adjacent_hexes.empty(); }

  // Edges as vertex pairs: valence -> number of edges, interior and boundary
  // (an edge in a boundary face) apart.
  std::map<std::size_t, std::size_t> interior_valence;
  std::map<std::size_t, std::size_t> boundary_valence;
  std::size_t edge_count = 0;
  // Singular edges: interior of valence != 4, boundary of valence != 2.
  std::vector<std::array<Vertex_id, 2>> singular_interior_edges;
  std::vector<std::array<Vertex_id, 2>> singular_boundary_edges;
};

// Works on any hex list, valid or not; hexes with repeated vertices are
// checked for faces sharing two edges and left out of the rest.
Defects defects(const Hex_mesh& mesh);

}  // namespace hexcomb
