// The 9 frames of a linear hex whose determinants define its scaled
// Jacobian: one per corner (the edges towards three neighbours, ordered to be
// right-handed on the reference cube) and the centre (the principal axes).
// Each frame column is a linear combination of the 8 node positions, so the
// scaled Jacobian and the untangling energy share one table.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"

#include <array>
#include <cmath>

namespace hexcomb::geometry::detail {

using Vec = std::array<double, 3>;

inline Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec scale(const Vec& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
// The length without squaring: exact in scale where norm() overflows (edges
// of 1e155) or underflows (1e-155).
inline double length(const Vec& a) { return std::hypot(a[0], a[1], a[2]); }
inline double det(const Vec& a, const Vec& b, const Vec& c) { return dot(a, cross(b, c)); }

// Corner c's frame: edges c->a, c->b, c->e (Verdict's neighbour table for the
// VTK node order).
inline constexpr std::array<std::array<int, 3>, 8> corner_neighbours{{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

// Frame f (0..7 corners, 8 centre), column k, as weights on the 8 nodes.
using Frame_weights = std::array<std::array<std::array<double, 8>, 3>, 9>;

constexpr Frame_weights make_frame_weights() {
  Frame_weights w{};
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) {
      w[c][k][corner_neighbours[c][k]] += 1;
      w[c][k][c] -= 1;
    }
  // Principal axes: sums of the 4 parallel edges in each direction, over 4 so
  // that the centre frame of a hex equals the corner frame of a parallelepiped.
  constexpr int x[4][2] = {{0, 1}, {3, 2}, {4, 5}, {7, 6}};
  constexpr int y[4][2] = {{0, 3}, {1, 2}, {4, 7}, {5, 6}};
  constexpr int z[4][2] = {{0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int e = 0; e < 4; ++e) {
    w[8][0][x[e][1]] += 0.25, w[8][0][x[e][0]] -= 0.25;
    w[8][1][y[e][1]] += 0.25, w[8][1][y[e][0]] -= 0.25;
    w[8][2][z[e][1]] += 0.25, w[8][2][z[e][0]] -= 0.25;
  }
  return w;
}
inline constexpr Frame_weights frame_weights = make_frame_weights();

// The frame's columns from the hex's node positions.
inline std::array<Vec, 3> frame(const std::array<Point, 8>& p, int f) {
  std::array<Vec, 3> col{};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 8; ++i)
      if (double wi = frame_weights[f][k][i]; wi != 0) col[k] = add(col[k], scale(p[i], wi));
  return col;
}

// The frame's determinant over the product of its column lengths; 0 for a
// frame with a zero-length column.
inline double normalized_det(const std::array<Vec, 3>& col) {
  const double l = norm(col[0]) * norm(col[1]) * norm(col[2]);
  return l > 0 ? det(col[0], col[1], col[2]) / l : 0;
}

}  // namespace hexcomb::geometry::detail
