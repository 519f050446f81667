// A closed quadrilateral surface as a 2-G-map.
//
// Dart numbering is canonical: quad q owns darts 8q..8q+7.  Dart 8q+2i lies
// at corner i on side i (corner i -> corner i+1), dart 8q+2i+1 at corner i+1
// on the same side.  alpha_0 swaps the two darts of a side, alpha_1 the two
// darts of a corner, alpha_2 glues a side to the side of the neighbouring
// quad at the same vertex.  Everything here is derived from the G-map.
#pragma once

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/surface/surface_problem.hpp"

#include <string>
#include <vector>

namespace hexcomb {

class Quad_surface {
 public:
  // Builds the G-map and checks every structural rule (closed, manifold,
  // consistently oriented, connected).  Throws Surface_error naming the rule,
  // the quad and its source line when one fails.  It does not require a
  // sphere, an even count or 3-connectivity: see hexability().
  static Quad_surface from_soup(const Quad_soup& soup);
  // Same, from quads alone (vertex count = 1 + largest id).
  static Quad_surface from_quads(Quad_map<Quad> quads, std::string name = {});

  const Gmap<2>& map() const { return map_; }
  const std::string& name() const { return name_; }
  const Quad_map<Quad>& quads() const { return quads_; }
  const Vertex_map<Point>& points() const { return points_; }
  bool has_points() const { return !points_.empty(); }
  // The id a user knows vertex v by (see Quad_soup::vertex_labels).
  std::size_t label(Vertex_id v) const { return label_of(labels_, v); }

  std::size_t quad_count() const { return quads_.size(); }
  Handle_range<Quad_index> quad_indices() const { return quads_.keys(); }
  std::size_t vertex_count() const { return vertex_count_; }
  Handle_range<Vertex_id> vertices() const { return hexcomb::vertices(vertex_count_); }
  std::size_t edge_count() const { return 2 * quads_.size(); }  // closed quad surface: 4F = 2E
  long euler_characteristic() const {
    return static_cast<long>(vertex_count()) - static_cast<long>(edge_count()) +
           static_cast<long>(quad_count());
  }
  // Genus of the closed orientable surface, (2 - chi) / 2.
  long genus() const { return (2 - euler_characteristic()) / 2; }

  // Dart navigation in the canonical numbering.
  static Dart dart(Quad_index q, int k) {
    return Dart(static_cast<std::uint32_t>(8 * q.index() + static_cast<std::size_t>(k)));
  }
  static Quad_index quad_of(Dart d) { return Quad_index(d.index() / 8); }
  // k of dart(q, k).
  static int local_dart(Dart d) { return static_cast<int>(d.index() % 8); }
  static int corner_of(Dart d) { return (local_dart(d) + 1) / 2 % 4; }
  static int side_of(Dart d) { return local_dart(d) / 2; }
  Vertex_id vertex(Dart d) const { return quads_[quad_of(d)][static_cast<std::size_t>(corner_of(d))]; }
  // The dart on the opposite side of the same quad, at the corresponding end:
  // alpha_1 alpha_0 alpha_1, the step a chord takes across a quad.
  Dart across(Dart d) const { return map_.alpha(d, 1, 0, 1); }

  // Vertex degrees (number of incident edges = incident quads on a closed surface).
  const Vertex_map<std::uint32_t>& degrees() const { return degree_; }
  std::uint32_t degree(Vertex_id v) const { return degree_[v]; }
  // The quads around v in cyclic order (one vertex orbit of the G-map).
  std::vector<Quad_index> quads_around(Vertex_id v) const;
  // One dart at each vertex (any dart whose vertex(d) == v).
  Dart dart_at(Vertex_id v) const { return vertex_dart_[v]; }

  // The edge index (0..E-1) of every dart.
  Dart_map<std::uint32_t> edge_labels() const;

 private:
  Quad_surface() = default;
  Gmap<2> map_;
  std::string name_;
  Quad_map<Quad> quads_;
  Vertex_map<Point> points_;
  Vertex_map<std::size_t> labels_;
  std::size_t vertex_count_ = 0;
  Vertex_map<std::uint32_t> degree_;
  Vertex_map<Dart> vertex_dart_;
};

// Reasons why no hex mesh with this boundary can exist, most basic first: not
// a sphere (with the genus), an odd number of quads, not 3-connected (the
// degree-2 vertex, or two quads sharing two opposite corners).  Empty when a
// mesh exists (every even 3-connected quad sphere has one).
std::vector<Surface_problem> hexability_problems(const Quad_surface& surface);

// True when the vertex-edge graph is 3-connected, by the quad-diagonal test:
// a closed quad sphere is 3-connected iff no two quads share a pair of
// opposite corners.  O(F) expected.
bool is_three_connected(const Quad_surface& surface);

}  // namespace hexcomb
