// A hex complex: hexahedra glued face to face in any way, as a 3-G-map of
// 48-dart blocks numbered as in reference_hex.hpp, with no vertex ids.
//
// It is the dual of an arrangement of interior surfaces whose chambers may
// have any shape, which a Hex_mesh cannot hold: two hexes sharing several
// faces (the paper's convexity lost), a face glued to another face of the
// same hex (a self-loop of the dual graph), a chamber whose dual vertex is
// pinched.  The stages of an arrangement built surface by surface are such
// complexes; only the last one, after recovery, has to be a valid mesh.
// A Hex_mesh's map is a hex complex, and to_hex_mesh() gives one back when
// the gluing is the one its vertex ids determine.
#pragma once

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

class Hex_complex {
 public:
  Hex_complex() = default;
  explicit Hex_complex(const Hex_mesh& mesh) : map_(mesh.map()) {}

  const Gmap<3>& map() const { return map_; }
  std::size_t hex_count() const { return map_.number_of_darts() / reference_hex::darts; }
  Handle_range<Hex_index> hex_indices() const { return hexcomb::hex_indices(hex_count()); }
  static Dart dart(Hex_index h, int k) { return Hex_mesh::dart(h, k); }
  // The dart of the opposite face above d in d's hex (reference_hex::opposite):
  // the step of a column through a hex.
  static Dart opposite(Dart d);

  // A new hex, glued to nothing; returns its index.
  Hex_index add_hex();
  // Glues the free faces of darts a and b, dart a onto dart b (the rest of
  // the two faces follows); false, and nothing changed, when they cannot be.
  bool glue(Dart a, Dart b);
  void unglue(Dart d) { map_.unsew(d, 3); }

  // The boundary surface: the alpha_3-free darts as a closed 2-G-map, with
  // alpha_2 turning around the edge inside the complex.  of_dart[k] is the
  // complex dart of boundary dart k.
  struct Boundary {
    Gmap<2> map;
    Dart_map<Dart> of_dart;
  };
  Boundary boundary() const;

  // Cells by label: per dart, the index of its face (orbit <a0, a1, a3>: one
  // or two hex faces) or edge (<a0, a2, a3>), with one dart of each (the
  // smallest) and whether the cell is on the boundary.
  struct Cells {
    Dart_map<std::uint32_t> of_dart;
    std::vector<Dart> dart;
    std::vector<bool> on_boundary;
    std::size_t size() const { return dart.size(); }
  };
  Cells faces() const;
  Cells edges() const;

  // Euler characteristic V - E + F - C of the complex, and the first vertex
  // whose link is not a sphere (interior) or a disk (boundary), as a reason.
  long euler_characteristic() const;
  std::optional<std::string> manifold_problem() const;

  // Vertex ids from the vertex orbits <a1, a2, a3>, mirrored hexes turned.
  // The Hex_mesh exists when the complex is orientable, every hex has 8
  // distinct vertices and gluing faces by vertex sets gives back exactly this
  // complex's alpha_3; otherwise `problem`, when given, names the first hex
  // that fails.
  struct Mesh_problem {
    Hex_index hex{};
    Hex_index across{};  // the hex glued to it at the face in question (hex itself when none)
    std::string reason;
  };
  std::optional<Hex_mesh> to_hex_mesh(Mesh_problem* problem = nullptr) const;
  // The mesh in the vertex ids of a surface its boundary is isomorphic to,
  // its hexes turned to the surface's orientation and interior vertices
  // numbered after the surface's.  Any isomorphism gives a mesh bounded by
  // the surface exactly; with an anchor (a boundary dart of the complex and
  // the surface dart it is to land on) it is the one that maps them.
  // Nothing when there is no mesh, the boundaries are not isomorphic (so),
  // or two surface vertices would be one vertex of the complex.
  struct Anchor {
    Dart complex_dart;
    Dart surface_dart;
  };
  std::optional<Hex_mesh> to_hex_mesh_bounded_by(const Quad_surface& surface,
                                                 std::optional<Anchor> anchor = std::nullopt) const;
  // A dart of a face glued to another face of its own hex (a self-loop of
  // the dual graph), if there is one.
  std::optional<Dart> face_glued_to_own_hex() const;

 private:
  Gmap<3> map_;
};

// Whether two connected complexes are the same up to relabelling of hexes
// and their darts (mirror images included).
bool isomorphic(const Hex_complex& a, const Hex_complex& b);

}  // namespace hexcomb
