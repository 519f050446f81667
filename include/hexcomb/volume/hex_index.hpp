// Hexes by type: a Hex_index is the position of a hex in a mesh's hex list
// (Hex_mesh::hexes()), and does not mix with vertex ids, quad indices, darts
// or counts.  The certificate's violations, sheets, columns and the placement
// name hexes by it.
//
// Hex_map<T> holds one T per hex; hex_indices(n) is the range 0..n-1.
#pragma once

#include "hexcomb/kernel/handle.hpp"

#include <cstddef>
#include <cstdint>

namespace hexcomb {

struct Hex_tag;
using Hex_index = Handle<Hex_tag>;

// No hex, as an unset entry (the hex behind a boundary face).
inline constexpr Hex_index no_hex = Hex_index::none();

template <typename T>
using Hex_map = Handle_map<Hex_index, T>;

// Hexes 0..n-1.
constexpr Handle_range<Hex_index> hex_indices(std::size_t n) { return first_handles<Hex_index>(n); }

// The i-th hex of a list counted in std::size_t.  Hex_mesh bounds its hexes
// so that their darts fit 32 bits, so every hex index does too.
constexpr Hex_index hex_at(std::size_t i) { return Hex_index(static_cast<std::uint32_t>(i)); }

}  // namespace hexcomb
