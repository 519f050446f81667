// Pictures of a hex mesh for people without a viewer: an orthographic,
// flat-shaded drawing of the hexes, either exploded (every hex shrunk about
// its centroid and pushed away from the mesh's centre, so that inner hexes
// show between outer ones) or cut away (the quarter of the mesh facing the
// viewer removed over its whole height).  Each hex is coloured by a value: a
// group index such as a sheet id (categorical palette, grey for none) or its
// scaled Jacobian (magenta when not positive, then red, orange, yellow,
// green to teal at 1).  The same drawing is written as
// SVG or rasterised to PNG.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb::geometry {

enum class Render_view { exploded, cutaway };
enum class Render_coloring { group, quality };

struct Render_options {
  Render_view view = Render_view::exploded;
  int width = 900;
  int height = 900;
  double azimuth_degrees = 35;     // around the vertical (z) axis
  double elevation_degrees = 25;   // above the horizontal plane
  double shrink = 0.82;            // each hex scaled about its centroid
  double explode = 0.45;           // exploded view: centroids pushed out by this fraction
  std::string title;               // drawn at the top (SVG only)
};

// What each hex is coloured by: values.size() == mesh.hex_count().
struct Hex_colors {
  Render_coloring coloring = Render_coloring::quality;
  Hex_map<double> values;  // group index (negative: in no group, grey), or scaled Jacobian
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
};

// Both need mesh.has_points().
std::string render_svg(const Hex_mesh& mesh, const Hex_colors& colors, const Render_options& options = {});
Image render_image(const Hex_mesh& mesh, const Hex_colors& colors, const Render_options& options = {});
// A PNG file's bytes (8-bit RGB, zlib-compressed).
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace hexcomb::geometry
