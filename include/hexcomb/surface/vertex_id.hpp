// Vertices by type: a Vertex_id names a vertex of a quad surface or hex mesh
// as the file gave it, and does not mix with quad or hex indices, counts or
// the labels users know vertices by (Quad_soup::vertex_labels).
//
// Vertex_map<T> holds one T per vertex (points, degrees, ...); vertices(n) is
// the range of vertex ids 0..n-1.
#pragma once

#include "hexcomb/kernel/handle.hpp"

#include <cstddef>
#include <cstdint>

namespace hexcomb {

struct Vertex_tag;
using Vertex_id = Handle<Vertex_tag>;

// No vertex, as an unset entry of a per-vertex table.
inline constexpr Vertex_id no_vertex = Vertex_id::none();

template <typename T>
using Vertex_map = Handle_map<Vertex_id, T>;

// Vertex ids 0..n-1.
constexpr Handle_range<Vertex_id> vertices(std::size_t n) { return first_handles<Vertex_id>(n); }

// The id of the i-th vertex of a numbering that counts in std::size_t (the
// next new vertex gets the count so far).  Ids are 32-bit: the callers bound
// their counts (Quad_surface: 2^28 quads; Hex_mesh: 32-bit darts).
constexpr Vertex_id vertex_at(std::size_t i) { return Vertex_id(static_cast<std::uint32_t>(i)); }

// The id k places after first: the one way to add to an id, for numberings
// that hand out ids in blocks (a construction's copies, a cavity's new
// vertices).
constexpr Vertex_id shifted(Vertex_id first, std::size_t k) {
  return Vertex_id(static_cast<std::uint32_t>(first.index() + k));
}

// The number a user knows v by: its label when the table has one (a file's
// node tag, a mesh's vertex id), else v's own number.
inline std::size_t label_of(const Vertex_map<std::size_t>& labels, Vertex_id v) {
  return labels.contains(v) ? labels[v] : v.index();
}

// The pair (a, b) as one 64-bit key, for hash maps of directed edges.
constexpr std::uint64_t directed_key(Vertex_id a, Vertex_id b) { return (std::uint64_t{a.index()} << 32) | b.index(); }
// The same key for (a, b) and (b, a): undirected edges, quad diagonals.
constexpr std::uint64_t undirected_key(Vertex_id a, Vertex_id b) {
  return a < b ? directed_key(a, b) : directed_key(b, a);
}

}  // namespace hexcomb
