// The hex scaled Jacobian (Verdict; Knupp, SAND2007-1751): at each of the 8
// corners, the determinant of the three unit edge vectors leaving it, and at
// the centre, of the three unit principal axes; the hex's value is the
// minimum of these 9.  1 for a cube, <= 0 for a hex that is inverted or
// degenerate somewhere; the range is [-1, 1].  Gmsh's IGE measure is the
// same quantity for linear hexes.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <array>
#include <vector>

namespace hexcomb::geometry {

using Hex_points = std::array<Point, 8>;  // in the VTK node order of Hex

Hex_points hex_points(const Hex& hex, const Vertex_map<Point>& points);

// A hex with a zero-length edge or principal axis gets 0, as in Verdict; so
// does one with an edge shorter than 1e-9 of its longest (collapsed).
double scaled_jacobian(const Hex_points& p);

// One value per hex; points holds one point per vertex id.
Hex_map<double> scaled_jacobians(const Hex_map<Hex>& hexes, const Vertex_map<Point>& points);

}  // namespace hexcomb::geometry
