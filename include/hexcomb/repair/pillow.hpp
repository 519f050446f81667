// Pillowing (Mitchell & Tautges 1995): insert one layer of hexes around a
// shrink set S.  The vertices of the boundary surface dS of S are duplicated,
// the hexes of S are re-attached to the copies, and one hex is inserted per
// quad of dS between the quad and its copy.  The new layer is one closed sheet
// parallel to dS (the paper's "closed cylinder"); because dS is kept complete,
// including the part of it on the domain boundary, the boundary quads of the
// mesh are unchanged, vertex for vertex.
//
// Pillowing is a mesh operation, not a result: the returned mesh is not
// certified here (repair() certifies what it returns).
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hexcomb {

// A quad of dS: the face `face` (0..5, as in reference_hex::faces) of hex
// `hex` of S, with its vertex ids oriented outward from that hex.
struct Shrink_face {
  Hex_index hex;
  int face;
  Quad vertices;
};

// The faces of the hexes of S not glued (alpha_3) to another hex of S: a face
// glued to a hex outside S, or free (on the domain boundary), is on dS.
std::vector<Shrink_face> shrink_boundary(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set);

// Why S cannot be pillowed, or nothing when it can: S empty or with an index
// out of range or repeated; a hex of S without 8 distinct vertices; a face in
// three or more hexes of S; dS not a closed 2-manifold (an edge of dS not in
// exactly two of its quads, or a pinched vertex whose dS quads form several
// fans).
std::optional<std::string> pillow_problem(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set);
inline bool is_pillowable(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set) {
  return !pillow_problem(mesh, shrink_set).has_value();
}

// The mesh with one pillow layer around S: |dS| more hexes, one new vertex per
// vertex of dS (ids from mesh.vertex_count() on, in increasing order of the
// vertex they copy).  Existing hexes keep their indices.  With coordinates,
// each copy lies halfway between its vertex and the centre of the hexes of S
// around it.  Throws std::invalid_argument with pillow_problem() when S is not
// pillowable.
Hex_mesh pillow(const Hex_mesh& mesh, std::span<const Hex_index> shrink_set);

}  // namespace hexcomb
