// The chord picture of a quad sphere through its window, as SVG: the Tutte
// (barycentric) drawing with the window quad as the outer face, quads as
// light polygons, each chord as a smooth coloured curve through the edge
// midpoints (the window's own segments run around the outside, leaving the
// point at infinity in the corner region of the window's infinity corner),
// self-intersecting points marked by type with their minimum orders, and the
// region orders of one chord written at the vertices.
#pragma once

#include "hexcomb/surface/chord_analysis.hpp"

#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace hexcomb::io {

// Tutte's barycentric drawing: the window's corners on a square, every other
// vertex at the mean of its neighbours.  Non-window quads are counter-
// clockwise (y up); for a 3-connected sphere the drawing is a convex planar
// embedding (Tutte 1963).  Solved by over-relaxed Gauss-Seidel.
Vertex_map<std::array<double, 2>> window_layout(const Quad_surface& surface, Quad_index window_quad);

struct Chord_svg_options {
  double size = 760;                       // picture width in pixels
  std::optional<std::size_t> order_chord;  // chord whose region orders are written (default: most self-intersections)
};

void write_chord_svg(std::ostream& out, const Quad_surface& surface, const Chord_analysis& analysis,
                     const Chord_svg_options& options = {});
// Through write_atomically: nothing is left behind on failure.  The analysis
// must have a window (a sphere).
void write_chord_svg(const std::string& path, const Quad_surface& surface, const Chord_analysis& analysis,
                     const Chord_svg_options& options = {});

}  // namespace hexcomb::io
