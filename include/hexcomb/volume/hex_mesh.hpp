// A combinatorial hexahedral mesh: hexes and their face adjacency, with the
// 3-G-map built from them on demand.
//
// Hexes are given by 8 vertex ids in the VTK / Gmsh / NASTRAN order: bottom
// face 0-1-2-3, top face 4-5-6-7, with 4 above 0.  Faces are glued where two
// hexes have the same vertex set on a face and it is the same 4-cycle;
// boundary faces are unglued.  Vertex ids and optional coordinates are kept
// as given.
//
// The mesh stores per hex its 8 vertex ids and, per face, the hex face glued
// to it (56 bytes a hex): alpha_0..alpha_2 are those of the reference hex and
// alpha_3 follows from the glued faces' vertex ids, so the 3-G-map (48 darts
// of 20 bytes a hex) is only built for callers that walk it.
#pragma once

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_index.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace hexcomb {

using Hex = std::array<Vertex_id, 8>;

// A hex from plain ids, for meshes written out in code:
// make_hex({0, 1, 2, 3, 4, 5, 6, 7}) is the one hex on vertices 0..7.
constexpr Hex make_hex(const std::array<std::uint32_t, 8>& ids) {
  Hex h{};
  for (std::size_t c = 0; c < 8; ++c) h[c] = Vertex_id(ids[c]);
  return h;
}

// The same hex with the opposite orientation: bottom and top face swapped.
inline Hex inverted(const Hex& h) { return {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]}; }

class Hex_mesh {
 public:
  // A hex face 6h + f (f in reference_hex::faces); no_face marks a face glued
  // to nothing.  face_use, hex_of_use and face_of_use are the only places
  // that number them.
  using Face_use = std::uint32_t;
  static constexpr Face_use no_face = 0xFFFFFFFFu;
  static Face_use face_use(Hex_index h, int f) {
    return static_cast<Face_use>(reference_hex::faces.size() * h.index() + static_cast<std::size_t>(f));
  }
  static Hex_index hex_of_use(Face_use u) { return Hex_index(u / static_cast<Face_use>(reference_hex::faces.size())); }
  static int face_of_use(Face_use u) { return static_cast<int>(u % reference_hex::faces.size()); }

  // Finds the face adjacency in linear time.  Never throws for topologically
  // broken input: of the faces with one vertex set, the first is glued to the
  // first later one that is the same 4-cycle and the rest stay free (certify()
  // reports them).  Throws std::invalid_argument only for a vertex id >=
  // vertex_count or more hexes than 32-bit darts can number.
  static Hex_mesh from_hexes(std::vector<Hex> hexes, std::size_t vertex_count, Vertex_map<Point> points = {});

  // The 3-G-map, built on the first call (about 1 KB a hex) and kept.
  const Gmap<3>& map() const;
  const Hex_map<Hex>& hexes() const { return hexes_; }
  std::size_t hex_count() const { return hexes_.size(); }
  Handle_range<Hex_index> hex_indices() const { return hexes_.keys(); }
  std::size_t vertex_count() const { return vertex_count_; }
  Handle_range<Vertex_id> vertices() const { return hexcomb::vertices(vertex_count_); }
  const Vertex_map<Point>& points() const { return points_; }
  bool has_points() const { return !points_.empty(); }
  void set_points(Vertex_map<Point> points);

  // The face glued to face f of hex h (alpha_3 on whole faces), or no_face.
  Face_use glued_face(Hex_index h, int f) const { return glued_[face_use(h, f)]; }
  bool is_boundary_face(Hex_index h, int f) const { return glued_face(h, f) == no_face; }
  // Every set of two or more faces with one vertex set that is not exactly a
  // glued pair (a face in three hexes, a twisted pair, ...), each group's
  // faces increasing; empty for a valid mesh.
  std::size_t face_clash_count() const { return clash_start_.empty() ? 0 : clash_start_.size() - 1; }
  std::vector<Face_use> face_clash(std::size_t i) const {
    return {clash_faces_.begin() + clash_start_[i], clash_faces_.begin() + clash_start_[i + 1]};
  }
  // Bytes of the hexes and the face adjacency (not the points, nor the
  // 3-G-map once built).
  std::size_t memory_bytes() const;

  // Dart navigation: hex h owns darts 48h..48h+47 (reference_hex::darts a
  // hex), numbered as in reference_hex.hpp.
  static Dart dart(Hex_index h, int k) {
    return Dart(static_cast<std::uint32_t>(reference_hex::darts * h.index() + static_cast<std::size_t>(k)));
  }
  static Hex_index hex_of(Dart d) { return Hex_index(static_cast<std::uint32_t>(d.index() / reference_hex::darts)); }
  static int local_dart(Dart d) { return static_cast<int>(d.index() % reference_hex::darts); }
  Vertex_id vertex(Dart d) const;
  // The hex face (0..5 in reference_hex::faces) of a dart, and its vertices
  // in the outward cyclic order of that face.
  static int face_of(Dart d) { return local_dart(d) / 8; }
  Quad face(Hex_index h, int f) const;

  // The boundary quads (unglued faces), oriented outward, as a soup that
  // keeps this mesh's vertex ids (vertices not on the boundary are unused).
  Quad_soup boundary() const;

 private:
  struct Map_cache;
  Hex_mesh() = default;
  Hex_map<Hex> hexes_;
  std::size_t vertex_count_ = 0;
  Vertex_map<Point> points_;
  std::vector<Face_use> glued_;  // by face use: the glued face or no_face
  std::vector<std::uint32_t> clash_start_;
  std::vector<Face_use> clash_faces_;
  // Shared by copies: the map depends on the hexes alone, which never change.
  std::shared_ptr<Map_cache> map_;
};

}  // namespace hexcomb
