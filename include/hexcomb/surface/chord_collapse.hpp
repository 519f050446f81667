// Collapsing a chord of a quad surface: the two rails of its strip glued, so
// that the quads on its two sides meet along one loop of edges (a quad the
// chord crosses twice becomes a vertex, where the loop crosses itself).  It
// is what taking the chord's interior surface out of a mesh does to the
// boundary (collapse_sheet in sheet_inflation.hpp, which contracts the same
// classes of vertices on the boundary and represents them by the same ids).
#pragma once

#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

struct Chord_collapse {
  Vertex_map<Vertex_id> rep;        // per vertex: the smallest id of its glued class
  std::vector<Quad_index> kept;     // the quads off the strip, in order
  std::vector<Quad> quads;          // the same quads on representatives
  std::vector<std::int8_t> side;    // per kept quad: its side of the loop (a two-colouring)
};

// Nothing when no quad is left, or when the glued quads do not close up
// into a surface whose sides alternate across the loop.  The result may still
// fail the rules of a closed surface (Quad_surface::from_soup decides).
std::optional<Chord_collapse> collapse_chord(const Quad_surface& s, const Chords& chords, std::size_t c);

// The kept quads in compact ids 0..n-1, numbered in order of first use, and
// the representative id each compact id stands for.
struct Compact_collapse {
  Quad_soup soup;
  Vertex_map<Vertex_id> original;  // per compact id
};
Compact_collapse compact(const Chord_collapse& collapse, std::size_t vertex_count, std::string name);

}  // namespace hexcomb
