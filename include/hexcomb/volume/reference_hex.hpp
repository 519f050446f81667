// The reference hexahedron: its corners, edges and faces in the VTK / Gmsh /
// NASTRAN / MEDIT node order, and the 48 darts of one hex in a Hex_mesh.
//
// Corners 0-1-2-3 are the bottom face, 4-5-6-7 the top face, 4 above 0.  The
// faces are listed outward (counter-clockwise seen from outside) for a hex of
// positive volume, so a shared face appears in opposite cyclic orders in two
// consistently oriented hexes.
//
// Dart numbering inside a hex: face f owns darts 8f..8f+7 with the quad
// numbering of Quad_surface: dart 2i at face corner i on side i (corner i ->
// corner i+1), dart 2i+1 at corner i+1 on side i.
#pragma once

#include <array>
#include <cstdint>

namespace hexcomb::reference_hex {

inline constexpr std::array<std::array<int, 4>, 6> faces{{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
inline constexpr std::array<std::array<int, 2>, 12> edges{{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

inline constexpr int darts = 48;

constexpr int face_of(int dart) { return dart / 8; }
constexpr int side_of(int dart) { return (dart % 8) / 2; }
constexpr int face_corner_of(int dart) { return ((dart % 8) + 1) / 2 % 4; }
// The hex corner (0..7) of a dart.
constexpr int corner_of(int dart) { return faces[face_of(dart)][face_corner_of(dart)]; }

// The local edge (0..11) joining corners a and b, or -1.
constexpr int edge_between(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((edges[e][0] == a && edges[e][1] == b) || (edges[e][0] == b && edges[e][1] == a)) return e;
  return -1;
}
// The local edge of a dart (the side it lies on).
constexpr int edge_of(int dart) {
  const auto& f = faces[face_of(dart)];
  const int s = side_of(dart);
  return edge_between(f[s], f[(s + 1) % 4]);
}

// The two faces containing local edge e, in increasing order.
constexpr std::array<int, 2> faces_of_edge(int e) {
  std::array<int, 2> out{-1, -1};
  int n = 0;
  for (int f = 0; f < 6; ++f)
    for (int s = 0; s < 4; ++s)
      if (edge_between(faces[f][s], faces[f][(s + 1) % 4]) == e) out[n++] = f;
  return out;
}

// The three corners joined to corner c by an edge.
constexpr std::array<int, 3> neighbours(int c) {
  std::array<int, 3> out{};
  int n = 0;
  for (const auto& e : edges) {
    if (e[0] == c) out[n++] = e[1];
    else if (e[1] == c) out[n++] = e[0];
  }
  return out;
}

// The three faces holding corner c, in increasing order.
constexpr std::array<int, 3> faces_at_corner(int c) {
  std::array<int, 3> out{};
  int n = 0;
  for (int f = 0; f < 6; ++f)
    for (int k : faces[f])
      if (k == c) out[n++] = f;
  return out;
}

// The face (0..5) whose corners are the bits of mask, or -1.
constexpr int face_with_corners(unsigned mask) {
  for (int f = 0; f < 6; ++f) {
    unsigned m = 0;
    for (int c : faces[f]) m |= 1u << c;
    if (m == mask) return f;
  }
  return -1;
}

// The dart of face f at corner c on the edge from c to corner to, or -1.
constexpr int dart_at(int f, int c, int to) {
  const int e = edge_between(c, to);
  for (int k = 8 * f; k < 8 * f + 8; ++k)
    if (corner_of(k) == c && edge_of(k) == e) return k;
  return -1;
}

// The opposite face of f (the one sharing no corner).
constexpr int opposite_face(int f) {
  constexpr std::array<int, 6> opposite{1, 0, 4, 5, 2, 3};
  return opposite[f];
}

// The direction of each local edge (0, 1, 2 for the corner steps 0-1, 1-2,
// 0-4): parallel edges share it, and a sheet crosses a hex along one.
inline constexpr std::array<int, 12> edge_direction{0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2};
constexpr int direction_of(int dart) { return edge_direction[static_cast<std::size_t>(edge_of(dart))]; }
// The smallest dart on an edge of each direction: one dart per (hex,
// direction), whose sheet is the one crossing the hex that way.
inline constexpr std::array<int, 3> first_dart_in_direction = [] {
  std::array<int, 3> first{};
  for (int k = darts - 1; k >= 0; --k) first[static_cast<std::size_t>(direction_of(k))] = k;
  return first;
}();

// alpha_2 inside one hex: the dart of the other face on the same edge at the
// same corner.
constexpr int alpha2(int dart) {
  const int e = edge_of(dart);
  const int c = corner_of(dart);
  const auto fe = faces_of_edge(e);
  const int g = fe[0] == face_of(dart) ? fe[1] : fe[0];
  for (int k = 0; k < 8; ++k)
    if (edge_of(8 * g + k) == e && corner_of(8 * g + k) == c) return 8 * g + k;
  return -1;
}

// alpha_0 and alpha_1 inside one hex: the other end of the dart's side, and
// the other side of its face at the same corner.
constexpr int alpha0(int dart) { return dart - dart % 8 + ((dart % 8) ^ 1); }
constexpr int alpha1(int dart) {
  const int q = dart % 8;
  return dart - q + (q % 2 ? (q + 1) % 8 : (q + 7) % 8);
}
// The dart of the opposite face "above" a dart: to the side face at its
// edge, along the edge across, and back into the opposite face
// (alpha_2 alpha_1 alpha_0 alpha_1 alpha_2).
constexpr int opposite(int dart) { return alpha2(alpha1(alpha0(alpha1(alpha2(dart))))); }

// The same dart in the hex with bottom and top swapped (hexcomb::inverted):
// corner c becomes corner c +- 4, and the dart keeps its corner and edge.
constexpr int mirrored(int dart) {
  auto m = [](int c) { return (c + 4) % 8; };
  const int c = m(corner_of(dart));
  const auto& f = faces[face_of(dart)];
  const int s = side_of(dart);
  const int e = edge_between(m(f[s]), m(f[(s + 1) % 4]));
  unsigned mask = 0;
  for (int k : f) mask |= 1u << m(k);
  const int g = face_with_corners(mask);
  for (int k = 8 * g; k < 8 * g + 8; ++k)
    if (corner_of(k) == c && edge_of(k) == e) return k;
  return -1;
}

// alpha_0..alpha_2 of every local dart, tabulated once: hexes are built by
// the million in the search.
inline constexpr auto local_alpha = [] {
  std::array<std::array<int, 3>, darts> t{};
  for (int k = 0; k < darts; ++k) t[static_cast<std::size_t>(k)] = {alpha0(k), alpha1(k), alpha2(k)};
  return t;
}();

}  // namespace hexcomb::reference_hex
