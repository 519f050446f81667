// The arrangement complex: the ball cut by interior surfaces, as a 3-G-map
// (Suzuki, Takahashi & Shepherd 2005, section 2.1, the dual representation).
//
// Its cells are dual to the cells of a hex mesh, dart for dart: a triple
// point (0-cell) is a hex, an intersection-curve segment (1-cell) a quad, a
// surface patch (2-cell) an edge, a chamber (3-cell) a vertex.  Alpha_i of
// the complex is alpha_{3-i} of the mesh (Gmap::dual).  A curve segment that
// runs into the boundary sphere is alpha_0-free there; those ends, with the
// complex's alpha_1 (the mesh's alpha_2 across the boundary) and alpha_3, are
// the chord arrangement on the boundary sphere: each end is a crossing of two
// chords, i.e. a boundary quad.  Each chamber carries the vertex id it stands
// for, so dualizing back gives the same mesh, vertex for vertex.
#pragma once

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hexcomb {

class Arrangement_complex {
 public:
  static Arrangement_complex from_hex_mesh(const Hex_mesh& mesh);

  const Gmap<3>& map() const { return map_; }
  std::size_t triple_points() const { return map_.number_of_cells(0); }
  std::size_t curve_segments() const { return map_.number_of_cells(1); }
  // Curve segments ending on the boundary sphere (the boundary quads).
  std::size_t boundary_crossings() const;
  std::size_t patches() const { return map_.number_of_cells(2); }
  std::size_t chambers() const { return map_.number_of_cells(3); }
  // The vertex id of the chamber of dart d.
  Vertex_id chamber_vertex(Dart d) const { return chamber_vertex_[d]; }

  // The dual hex mesh: one hex per triple point, its corners the chambers
  // around it.  Throws std::invalid_argument when a triple point is not dual
  // to a hex (its star is not the 48 flags of a cube).
  Hex_mesh to_hex_mesh() const;

 private:
  Arrangement_complex() = default;
  Gmap<3> map_;
  Dart_map<Vertex_id> chamber_vertex_;
  std::size_t vertex_count_ = 0;
};

// The paper's convexity check (section 2.4.1) on the complex.  Labels are the
// cell numbers of Gmap::orbit_labels (in order of smallest dart, so for a
// complex from a Hex_mesh a triple point's label is its hex index).
struct Convexity_report {
  // Triple points joined by two or more curve segments: a double edge of the
  // dual graph G_V*, i.e. two hexes sharing two faces (a doublet).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> double_edges;
  // Curve segments sharing two or more patches: G_F* is not simple, i.e. two
  // quads share two edges (convexity lost).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments_sharing_patches;
  bool convex() const { return double_edges.empty() && segments_sharing_patches.empty(); }
};
Convexity_report convexity(const Arrangement_complex& complex);

}  // namespace hexcomb
