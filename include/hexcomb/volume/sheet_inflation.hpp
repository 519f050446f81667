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
// The surface may also run along the boundary: a side for every boundary
// quad (the outside of the mesh there) puts in Σ each boundary quad whose
// side differs from its hex's, and inflation lays a hex over it, the old
// quad's vertices going inside.  That is how a disk parallel to a region of
// the boundary (a layer under it) is a cut too.  Without boundary sides every
// boundary quad takes its hex's side.
//
// Local rules (checked by `Sheet_cut::edge_problem` and `vertex_problem`,
// which a search can call on partial cuts): around an interior edge the
// sides change 0 or 2 times, or 4 times at an edge of degree 4; around a
// boundary edge at most once between its hexes and at most twice counting
// the two boundary quads; a vertex has 0 or 2 or 6 crossing edges with 1-2,
// 4 or 8 regions (on the boundary, at most 1 crossing edge, ending the
// border's self-crossing, with 1-2 or 4 regions).  A cut that passes them
// inflates to a mesh whose validity the certificate still decides.
#pragma once

#include "hexcomb/volume/hex_mesh.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hexcomb {

// Sides are given as one span: hex h at index h, then, optionally, boundary
// quad b (in the order of boundary_face()) at index hex_count() + b.
class Sheet_cut {
 public:
  // Never throws for a broken mesh; hexes without 8 distinct vertices make
  // every cut through them fail the local rules.
  explicit Sheet_cut(const Hex_mesh& mesh);

  const Hex_mesh& mesh() const { return *mesh_; }
  std::size_t edge_count() const { return edges_.size(); }
  // Edges and vertices of a hex (12 and 8 ids), so that a search knows when
  // all hexes around one of them have a side.
  std::span<const std::uint32_t> edges_of(Hex_index hex) const { return {hex_edges_.data() + 12 * hex.index(), 12}; }
  // The hexes around edge e: in cyclic order for an interior edge, from one
  // boundary quad to the other for a boundary edge.
  std::span<const Hex_index> ring(std::size_t e) const { return edges_[e].ring; }
  bool is_boundary_edge(std::size_t e) const { return !edges_[e].closed; }
  std::span<const Hex_index> star(Vertex_id v) const { return stars_[v]; }
  // The face neighbour of hex h across its face f, or no_hex on the boundary.
  Hex_index neighbour(Hex_index h, int f) const { return neighbour_[Hex_mesh::face_use(h, f)]; }
  // Boundary quads, as (hex, face of the hex), in increasing order.
  std::size_t boundary_face_count() const { return boundary_faces_.size(); }
  std::pair<Hex_index, int> boundary_face(std::size_t b) const { return boundary_faces_[b]; }
  // The boundary quad on face f of hex h, or no_boundary_face when that face
  // is inside.
  static constexpr std::uint32_t no_boundary_face = 0xFFFFFFFFu;
  std::uint32_t boundary_face_at(Hex_index h, int f) const { return face_index_[Hex_mesh::face_use(h, f)]; }
  // The side of hex h in a span of sides.
  static std::int8_t side_of(std::span<const std::int8_t> side, Hex_index h) { return side[h.index()]; }

  // Side changes around edge e, the boundary quads at its ends included
  // (every hex of its ring must have a side).
  int changes(std::size_t e, std::span<const std::int8_t> side) const;
  // Why the sides around edge e or vertex v break the local rules, or nothing.
  std::optional<std::string> edge_problem(std::size_t e, std::span<const std::int8_t> side) const;
  std::optional<std::string> vertex_problem(Vertex_id v, std::span<const std::int8_t> side) const;

 private:
  struct Edge {
    Vertex_id a{0}, b{0};
    std::vector<Hex_index> ring;
    bool closed = false;
    std::array<std::uint32_t, 2> ends{};  // boundary quads before ring.front() and after ring.back()
  };
  std::int8_t face_side(std::size_t b, std::span<const std::int8_t> side) const;
  // The position of hex h in star(v), and of boundary quad b after the star
  // hexes in v's regions.
  std::size_t star_index(Vertex_id v, Hex_index h) const;
  std::size_t face_node(Vertex_id v, std::uint32_t b) const;
  int inner_changes(std::size_t e, std::span<const std::int8_t> side) const;
  // Regions around v: the region of each star hex (same order as star(v)),
  // then of each boundary quad at v (same order as vertex_faces_[v]).
  std::vector<std::uint32_t> regions(Vertex_id v, std::span<const std::int8_t> side, std::size_t* count) const;
  std::size_t crossing_edges_at(Vertex_id v, std::span<const std::int8_t> side) const;
  bool on_boundary(Vertex_id v) const;

  friend struct Sheet_inflator;
  const Hex_mesh* mesh_;
  std::vector<Hex_index> neighbour_;  // per face use: the hex across, or no_hex
  std::vector<std::pair<Hex_index, int>> boundary_faces_;
  std::vector<std::uint32_t> face_index_;  // per face use: its boundary quad, or no_boundary_face
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> hex_edges_;
  Vertex_map<std::vector<Hex_index>> stars_;
  Vertex_map<std::vector<std::uint32_t>> vertex_edges_;
  Vertex_map<std::vector<std::uint32_t>> vertex_faces_;
};

struct Inflated_sheet {
  std::vector<Hex> hexes;            // the mesh's hexes on their copies (same order), then the new ones
  std::size_t vertex_count = 0;
  Vertex_map<Vertex_id> original;  // per vertex, the vertex of the mesh it is a copy of
  // When the mesh has points: a vertex split in k > 1 copies puts each a
  // third of the way towards the centre of its region (the hexes, or the
  // boundary quads, of that region around it), so the new hexes have volume.
  Vertex_map<Point> points;
  std::size_t sheet_hexes = 0;       // one per quad of Σ, interior quads first, then boundary quads
  std::size_t column_hexes = 0;      // one per edge where Σ crosses itself
  std::size_t triple_hexes = 0;      // one per triple point of Σ
};

struct Sheet_inflation {
  std::optional<Inflated_sheet> sheet;
  std::string reason;  // why the cut does not inflate, when there is no sheet
};

// side: 0 or 1 per hex of cut.mesh(), then optionally per boundary quad.
Sheet_inflation inflate_sheet(const Sheet_cut& cut, std::span<const std::int8_t> side);

// The sheets of the inflated mesh through the hexes laid along Σ (they come
// right after the old hexes, sheet_hexes of them), read along each one's
// vertical edge, the new sheet's direction in it: increasing, without
// repeats.  `analysis` is sheets() of the inflated mesh.
std::vector<std::uint32_t> inflated_sheets(const Sheet_analysis& analysis, std::size_t old_hexes,
                                           std::size_t sheet_hexes);

// The inverse: sheet `sheet` of sheets(mesh) collapsed, every edge crossing
// it contracted.  Its hexes go (a hex crossed once becomes a quad, twice an
// edge, three times a vertex); the others stay, on the smallest id of each
// contracted class (the other ids are left unused).  Nothing when a hex that
// stays would lose one of its 8 distinct vertices.  On the boundary the
// sheet's chords collapse as in the arrangement strategy.
struct Collapsed_sheet {
  std::vector<Hex> hexes;
  std::size_t vertex_count = 0;
  Vertex_map<Vertex_id> representative;  // per vertex of the mesh
};
std::optional<Collapsed_sheet> collapse_sheet(const Hex_mesh& mesh, std::size_t sheet);

}  // namespace hexcomb
