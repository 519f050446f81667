// Sheet inflation: inserting one interior surface, given as a two-sided cut
// of the hexes, into a hex mesh (the inverse of collapsing a sheet).
//
// A side (0 or 1) for every hex picks a dual surface Σ: the interior quads
// whose two hexes lie on different sides.  Any immersed surface whose border
// is a closed curve of boundary edges is of this form, self-intersections
// included, because the complement of an immersed surface in a ball (and of
// a curve on the sphere) is two-coloured.  Inflation
//   - splits every vertex into one copy per region of its star (the hexes
//     around it joined through faces that do not cross Σ), each hex keeping
//     the copies of its regions;
//   - adds one hex per quad of Σ (the new sheet crosses it),
//   - one hex per edge where Σ crosses itself (four quads of Σ around an
//     edge of degree 4: the self-intersection column),
//   - one hex per vertex where three parts of Σ cross (eight regions around
//     it in the pattern of the corners of a cube: a triple point).
// Read in the dual arrangement this is the surface inserted into the complex:
// it splits the chambers (vertices) it runs through, meets every curve
// segment (quad) of Σ in a new triple point, and its own self-intersection
// curves and triple points become hexes too.  On the boundary the border of
// Σ opens into a new chord: each boundary edge of Σ becomes a quad of its
// strip, and each boundary vertex where Σ's border crosses itself becomes a
// quad the chord crosses twice.
//
// Local rules (checked by `Sheet_cut::edge_problem` and `vertex_problem`,
// which a search can call on partial cuts): around an interior edge the
// sides change 0 or 2 times, or 4 times at an edge of degree 4; around a
// boundary edge at most once; a vertex has 0 or 2 or 6 crossing edges with
// 1-2, 4 or 8 regions (at most 1 crossing edge, ending the border's
// self-crossing, on the boundary).  A cut that passes them inflates to a
// mesh whose validity the certificate still decides.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hexcomb {

class Sheet_cut {
 public:
  // Never throws for a broken mesh; hexes without 8 distinct vertices make
  // every cut through them fail the local rules.
  explicit Sheet_cut(const Hex_mesh& mesh);

  const Hex_mesh& mesh() const { return *mesh_; }
  std::size_t edge_count() const { return edges_.size(); }
  // Edges and vertices of a hex (12 and 8 ids), so that a search knows when
  // all hexes around one of them have a side.
  std::span<const std::uint32_t> edges_of(std::size_t hex) const { return {hex_edges_.data() + 12 * hex, 12}; }
  // The hexes around edge e: in cyclic order for an interior edge, from one
  // boundary quad to the other for a boundary edge.
  std::span<const std::uint32_t> ring(std::size_t e) const { return edges_[e].ring; }
  bool is_boundary_edge(std::size_t e) const { return !edges_[e].closed; }
  std::span<const std::uint32_t> star(Vertex_id v) const { return stars_[v]; }
  // The face neighbour of hex h across its face f, or -1 (max) on the boundary.
  std::uint32_t neighbour(std::size_t h, int f) const { return neighbour_[6 * h + static_cast<std::size_t>(f)]; }

  // Side changes around edge e (every hex of its ring must have a side).
  int changes(std::size_t e, std::span<const std::int8_t> side) const;
  // Why the sides around edge e or vertex v break the local rules, or nothing.
  std::optional<std::string> edge_problem(std::size_t e, std::span<const std::int8_t> side) const;
  std::optional<std::string> vertex_problem(Vertex_id v, std::span<const std::int8_t> side) const;

 private:
  struct Edge {
    Vertex_id a = 0, b = 0;
    std::vector<std::uint32_t> ring;
    bool closed = false;
  };
  // Regions of v's star: the region index of each star hex (same order as star(v)).
  std::vector<std::uint32_t> regions(Vertex_id v, std::span<const std::int8_t> side, std::size_t* count) const;
  std::size_t crossing_edges_at(Vertex_id v, std::span<const std::int8_t> side) const;
  bool on_boundary(Vertex_id v) const;

  friend struct Sheet_inflator;
  const Hex_mesh* mesh_;
  std::vector<std::uint32_t> neighbour_;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> hex_edges_;
  std::vector<std::vector<std::uint32_t>> stars_;
  std::vector<std::vector<std::uint32_t>> vertex_edges_;
};

struct Inflated_sheet {
  std::vector<Hex> hexes;            // the mesh's hexes on their copies (same order), then the new ones
  std::size_t vertex_count = 0;
  std::vector<Vertex_id> original;   // per vertex, the vertex of the mesh it is a copy of
  std::size_t sheet_hexes = 0;       // one per quad of Σ
  std::size_t column_hexes = 0;      // one per edge where Σ crosses itself
  std::size_t triple_hexes = 0;      // one per triple point of Σ
};

struct Sheet_inflation {
  std::optional<Inflated_sheet> sheet;
  std::string problem;  // why the cut does not inflate, when there is no sheet
};

// side: 0 or 1 per hex of cut.mesh().
Sheet_inflation inflate_sheet(const Sheet_cut& cut, std::span<const std::int8_t> side);

}  // namespace hexcomb
