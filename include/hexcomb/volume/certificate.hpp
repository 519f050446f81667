// The certificate: every rule a valid hex mesh of a ball must satisfy
// (Verhetsel, Pellerin, Remacle 2019), checked in time linear in the mesh.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <string>
#include <vector>

namespace hexcomb {

enum class Hex_rule {
  hex_structure,        // 1: a hex without 8 distinct vertices, 12 edges, 6 faces
  intersection,         // 2: two hexes meet in something that is not a face of both
  face_multiplicity,    // 3: a face in three or more hexes
  boundary_mismatch,    // 3: the one-hex faces are not exactly the given surface
  edge_link,            // 4: hexes around an edge form neither one cycle nor one path
  vertex_link,          // 4: a vertex link is neither a sphere nor a disk
  euler,                // 5: V - E + F - C != 1, or boundary Euler characteristic != 2
  orientation,          // the hexes are not consistently oriented
};
const char* to_string(Hex_rule rule);

struct Hex_violation {
  Hex_rule rule;
  std::vector<Hex_index> hexes;       // 0-based hex indices involved
  std::vector<Vertex_id> vertices;    // vertex ids involved
  std::string detail;
};

struct Certificate {
  std::vector<Hex_violation> violations;  // at most the requested cap
  std::size_t violation_count = 0;        // all violations found
  bool valid() const { return violation_count == 0; }
};

// Checks every rule; when boundary is given, the one-hex faces must equal its
// quads vertex for vertex (same ids, either orientation reported separately).
Certificate certify(const Hex_mesh& mesh, const Quad_soup* boundary = nullptr, std::size_t max_violations = 100);

}  // namespace hexcomb
