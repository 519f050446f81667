// The cubical subdivision of a cone over a triangulated sphere
// (research-algorithms §4.2): every tetrahedron (triangle, apex) splits into
// four hexes, one per tetrahedron vertex, whose corners are the barycentres of
// the tetrahedron's faces containing that vertex.  Two such cubes [v, s] and
// [v', s'] meet in [v v', s ^ s'], a face of both, so the hexes of a cone over
// a simplicial sphere form a valid mesh whose boundary is the sphere with every
// triangle split into three quads, each hex meeting it in nothing or one quad.
#pragma once

#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hexcomb::construct {

// One triangle (p0, p1, p2) of the sphere, oriented outward, with the ids of
// the barycentres the subdivision needs.  Edge k joins corner k and k + 1.
struct Cone_triangle {
  std::array<Vertex_id, 3> corner;
  std::array<Vertex_id, 3> edge_mid;     // on the sphere
  Vertex_id centre;                      // on the sphere
  std::array<Vertex_id, 3> corner_ray;   // barycentre of (corner k, apex)
  std::array<Vertex_id, 3> edge_fan;     // barycentre of (edge k, apex)
  Vertex_id tet;                         // barycentre of the tetrahedron
};

// Appends the four hexes of the tetrahedron (t, apex), positively oriented
// (VTK order), so that the boundary quad (corner k, edge_mid k, centre,
// edge_mid k-1) keeps the triangle's orientation.
void append_cone_hexes(const Cone_triangle& t, Vertex_id apex, std::vector<Hex>& out);

// The core of the linear construction for an even 3-connected quad sphere Q
// with V vertices and n quads: the vertices two-coloured, every quad
// (a, b, c, d) with a and c black split along a c, the triangulated sphere
// coned from one apex: 8n hexes, none touching Q.  Ids: Q's own 0..V-1 are
// left for Q; copy(v) = V + v is v's copy on the core boundary R, then the
// midpoints of Q's edges on R, per quad its diagonal midpoint and the centres
// of its triangles (a'b'c') and (a'c'd'), then the interior barycentres.
struct Core {
  std::vector<Hex> hexes;
  Vertex_map<std::uint8_t> colour;         // per input vertex: 0 black, 1 white
  Quad_map<std::uint8_t> black_corner;     // per quad: 0 or 1, the index of a black corner
  Dart_map<std::uint32_t> edge_of_dart;    // Quad_surface::edge_labels()
  Vertex_id copy0{0}, mid0{0}, quad0{0};
  std::size_t vertex_count = 0;           // ids used so far

  Vertex_id copy(Vertex_id v) const { return shifted(copy0, v.index()); }
  Vertex_id edge_mid(std::uint32_t e) const { return shifted(mid0, e); }
  Vertex_id diagonal_mid(Quad_index q) const { return shifted(quad0, 3 * q.index()); }
  Vertex_id centre(Quad_index q, int triangle) const {
    return shifted(diagonal_mid(q), 1 + static_cast<std::size_t>(triangle));
  }
  // Corner i of quad q counted from its black corner a (a, b, c, d), and the
  // edge from corner i to corner i + 1.
  Vertex_id corner(const Quad_surface& s, Quad_index q, int i) const {
    return s.quads()[q][static_cast<std::size_t>((black_corner[q] + i) % 4)];
  }
  std::uint32_t edge(Quad_index q, int i) const {
    return edge_of_dart[Quad_surface::dart(q, 2 * ((black_corner[q] + i) % 4))];
  }
  // The six quads of R inside quad q, oriented like q.
  std::array<Quad, 6> boundary_quads(const Quad_surface& s, Quad_index q) const;
};

// Builds the core in O(n); the surface must be an even 3-connected sphere.
Core build_core(const Quad_surface& s);

}  // namespace hexcomb::construct
