// The unmeshed cavity of the hex-insertion search: a closed quad surface with
// the hexes placed so far, and the moves that glue one more hex onto it.
//
// Faces are oriented outward of the region still to be filled.  A hex glued
// onto a set S of cavity faces takes each of them as one of its own faces with
// the same orientation; its other 6 - |S| faces, reversed, replace S in the
// cavity (Verhetsel, Pellerin, Remacle 2019: hex insertion = quad flip).  Both
// S and its complement are disks on the hex, which leaves six move types
// (research-algorithms.md §3.2): one face (+4 quads), a domino (+2), a corner
// around a degree-3 vertex (0), a strip of three (0), a wedge of four around an
// edge whose two ends have degree 3 (-2), a cap of five (-4), and closing a
// cube-shaped cavity (-6).
//
// A move is offered only when it passes every check of research-algorithms.md
// §3.3, each done locally on the faces and hexes around the new hex:
//  (a) the hex has 8 distinct vertices;
//  (b) a vertex whose three hex faces all lie in S has cavity degree 3;
//  (c) the new cavity is again a polyhedral (3-connected) quadrangulation:
//      no directed edge twice, no two faces sharing 3 or more vertices, two
//      faces sharing 2 vertices only along a common edge;
//  (d) the hex meets every placed hex in nothing, a vertex, an edge or a face
//      of both, and that edge or face is on the cavity (an edge or face that
//      already lies inside the placed hexes cannot take one more hex).
// Pruning by (c) loses no mesh: every subset of a valid mesh is a valid mesh of
// its boundary, and a valid mesh's boundary is 3-connected (§3.3 lemma).
//
// Storage is derived from the quads: per vertex the directed edges leaving it
// (which give its faces and degree), per vertex the placed hexes through it.
// apply() and undo() touch only the faces and vertices of one hex.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace hexcomb {

enum class Move_type : std::uint8_t { face, domino, corner, strip, wedge, cap, close };
// Number of cavity faces the hex is glued onto (1..6).
int glued_face_count(Move_type t);
// Rotations of the first glued face worth embedding the pattern with
// (try_move's `rotation` below this): rotating that face about its centre
// is a symmetry of the face, cap and close patterns, so one does there.
int first_face_rotations(Move_type t);
const char* to_string(Move_type t);

struct Move {
  Move_type type = Move_type::face;
  std::uint8_t face_count = 0;       // = glued_face_count(type)
  std::array<std::uint32_t, 6> faces{};  // the glued cavity face ids, ascending
  // The hex in VTK order; vertices not yet on the cavity are new_vertex + j.
  Hex hex{};
  static constexpr Vertex_id new_vertex{0x80000000u};
  // Change of the cavity's face count.
  int face_delta() const { return 6 - 2 * face_count; }
  // The faces of the hex that the move puts on the cavity.
  int new_face_count() const { return 6 - face_count; }
  bool glues(std::uint32_t f) const {
    return std::find(faces.begin(), faces.begin() + face_count, f) != faces.begin() + face_count;
  }
  bool same_faces(const Move& o) const {
    return type == o.type && faces == o.faces;
  }
};

class Cavity {
 public:
  // faces: a closed polyhedral quad sphere, oriented outward of the region to
  // fill, on vertex ids 0..vertex_count-1.  placed: hexes already on the
  // other side of it, which every move is checked against (kept by undo()).
  Cavity(const std::vector<Quad>& faces, std::size_t vertex_count, const std::vector<Hex>& placed = {});

  std::size_t face_count() const { return alive_count_; }
  bool is_empty() const { return alive_count_ == 0; }
  // Ids given so far: the next new vertex gets this id.
  std::size_t vertex_count() const { return next_vertex_; }
  const std::vector<Hex>& hexes() const { return hexes_; }
  std::size_t depth() const { return history_.size(); }

  // Face ids 0..face_slots()-1; dead ids belong to faces already glued.
  std::size_t face_slots() const { return faces_.size(); }
  bool is_alive(std::uint32_t f) const { return alive_[f]; }
  const Quad& face(std::uint32_t f) const { return faces_[f]; }
  std::vector<Quad> alive_faces() const;
  std::vector<std::uint32_t> alive_face_ids() const;
  // Number of cavity faces at v (0 when v is not on the cavity).
  std::size_t degree(Vertex_id v) const { return out_.contains(v) ? out_[v].size() : 0; }
  // The face holding the directed edge u -> v, or none (npos).
  static constexpr std::uint32_t npos = 0xffffffffu;
  std::uint32_t face_of_edge(Vertex_id u, Vertex_id v) const;
  // The cavity's directed edges leaving v, each with the face that holds it:
  // one per edge at v, so also v's faces.
  struct Edge_out {
    Vertex_id to;
    std::uint32_t face;
  };
  const std::vector<Edge_out>& edges_out(Vertex_id v) const;

  // Every valid move (checks (a)-(d)), deduplicated, in no particular order;
  // only types whose face_delta() is at most max_face_delta.
  void moves(std::vector<Move>& out, int max_face_delta = 4) const;
  // One move: the pattern of type t with its first glued face on cavity face
  // seed, hex corner 0 on corner `rotation` of seed, when it passes every
  // check.  A caller that knows where it wants a hex (untangling.hpp) asks for
  // it here instead of enumerating all moves.
  bool try_move(Move_type t, std::uint32_t seed, int rotation, Move& m) const;
  void apply(const Move& m);
  void undo();

  // Placed hexes through v.
  const std::vector<std::uint32_t>& hexes_at(Vertex_id v) const;
  // Check (d) for a hex whose vertices are cavity vertices or new (ids at
  // or past vertex_count()); glued_mask has bit i set for each hex face i
  // (VTK face order, hex_face()) that lies on the cavity and is meant to be
  // shared.  Edges shared with a placed hex must be cavity edges.
  bool fits_placed_hexes(const Hex& h, std::uint8_t glued_mask) const;
  // Bit i set when hex face i (hex_faces() order, outward) is a cavity face
  // with the same orientation.
  std::uint8_t cavity_face_mask(const Hex& h) const;
  // Two valid moves of this cavity are independent when no cavity face holds
  // an old vertex of each: then both orders are valid and reach one state.
  bool are_independent(const Move& a, const Move& b) const;

 private:
  struct Step {
    std::uint8_t glued = 0;
    std::array<std::uint32_t, 6> faces{};
    std::uint8_t new_faces = 0;
    std::uint8_t new_vertices = 0;
  };
  bool embed(Move_type t, std::uint32_t seed, int rotation, Move& m) const;
  bool check_new_faces(const Move& m, const std::array<Quad, 5>& nf, int count) const;
  // Checks (c) and (d) on an embedded move.
  bool passes_checks(const Move& m) const;
  void add_face(const Quad& q);
  void remove_face(std::uint32_t f);
  void revive_face(std::uint32_t f);
  void touch_vertex(Vertex_id v);

  std::vector<Quad> faces_;
  std::vector<char> alive_;
  std::size_t alive_count_ = 0;
  Vertex_map<std::vector<Edge_out>> out_;
  Vertex_map<std::vector<std::uint32_t>> hexes_at_;
  std::vector<Hex> hexes_;
  std::vector<Step> history_;
  // check_new_faces' scratch: per face slot, the corners of a new face it
  // holds (zero between calls), and the slots set.
  mutable std::vector<std::uint8_t> corner_mask_;
  mutable std::vector<std::uint32_t> touched_;
  std::size_t next_vertex_ = 0;
};

// The 6 faces of a hex in VTK order, each oriented outward, as corner indices:
// (0,3,2,1) (4,5,6,7) (0,1,5,4) (1,2,6,5) (2,3,7,6) (3,0,4,7).
const std::array<std::array<int, 4>, 6>& hex_faces();
// Corner masks (bit i = corner i) of the vertices, edges and faces of a hex.
bool is_hex_cell_mask(std::uint8_t corner_mask);

}  // namespace hexcomb
