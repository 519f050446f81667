// Quads by type: a Quad_index is the position of a quad in a surface's quad
// list (Quad_soup::quads, Quad_surface::quads()), and does not mix with
// vertex ids, hex indices, darts, chord numbers or counts.  Chords step from
// quad to quad, and messages name quads, by it.
//
// Quad_map<T> holds one T per quad; quad_indices(n) is the range 0..n-1.
#pragma once

#include "hexcomb/kernel/handle.hpp"

#include <cstddef>
#include <cstdint>

namespace hexcomb {

struct Quad_tag;
using Quad_index = Handle<Quad_tag>;

// No quad, as an unset entry.
inline constexpr Quad_index no_quad = Quad_index::none();

template <typename T>
using Quad_map = Handle_map<Quad_index, T>;

// Quads 0..n-1.
constexpr Handle_range<Quad_index> quad_indices(std::size_t n) { return first_handles<Quad_index>(n); }

// The i-th quad of a list counted in std::size_t.  Quad_surface bounds its
// quads so that their darts fit 32 bits, so every quad index does too.
constexpr Quad_index quad_at(std::size_t i) { return Quad_index(static_cast<std::uint32_t>(i)); }

}  // namespace hexcomb
