// A list of quads by vertex id, as read from a file, before any topology.
#pragma once

#include "hexcomb/surface/quad_index.hpp"
#include "hexcomb/surface/vertex_id.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

using Point = std::array<double, 3>;
using Quad = std::array<Vertex_id, 4>;

// A quad from plain ids, for surfaces written out in code (named surfaces,
// tests): make_quad({0, 1, 2, 3}).
constexpr Quad make_quad(const std::array<std::uint32_t, 4>& ids) {
  return {Vertex_id(ids[0]), Vertex_id(ids[1]), Vertex_id(ids[2]), Vertex_id(ids[3])};
}

struct Quad_soup {
  std::string name;                 // mesh name (file stem or corpus header)
  std::string source;               // file it came from, for messages
  std::size_t vertex_count = 0;     // vertex ids are 0..vertex_count-1
  Quad_map<Quad> quads;
  Vertex_map<Point> points;            // empty, or one per vertex
  Quad_map<std::size_t> quad_line;     // source line of each quad (0 = unknown)
  // The id a user knows each vertex by, used in messages: the hex mesh's
  // vertex id for an extracted boundary, the node tag of an MSH file.
  // Empty: vertex v is known as v.
  Vertex_map<std::size_t> vertex_labels;

  bool has_points() const { return !points.empty(); }
  std::size_t label(Vertex_id v) const { return label_of(vertex_labels, v); }
  // "file:line" of quad q when known, else "file".
  std::string where(Quad_index q) const;
};

// The soup with only the vertices its quads use, renumbered 0, 1, ... in
// order of first use (a hex mesh's boundary leaves the interior ids unused);
// points follow their vertices and vertex_labels keeps the label each had.
Quad_soup compacted(const Quad_soup& soup);

}  // namespace hexcomb
