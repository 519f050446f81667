// A glued stage's hexes (untangling, quad reduction), a pillow on the
// surface they leave (one hex per quad, on a copy of it) and the
// construction's mesh of the copy, certified against the input: the stage
// is a valid partial mesh whose surface anything that meshes a sphere can
// take over.
#pragma once

#include "strategy/glued_stage.hpp"

#include "hexcomb/strategy/construct.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <vector>

namespace hexcomb::test {

inline Certificate stage_and_constructed(const Quad_soup& input, const Glued_stage& u) {
  const Quad_surface left = Quad_surface::from_soup(u.left);
  const construct::Construction c = construct::construct_hexes(left);
  std::vector<Hex> hexes = u.hexes;
  // Copy vertex v of the left surface is u.vertex_count + v; the
  // construction's own vertices come after the copies.
  const auto copy = [&](Vertex_id v) { return shifted(v, u.vertex_count); };
  for (const Quad& q : u.left.quads)
    hexes.push_back({copy(q[0]), copy(q[1]), copy(q[2]), copy(q[3]), u.left_ids[q[0]], u.left_ids[q[1]],
                     u.left_ids[q[2]], u.left_ids[q[3]]});
  for (Hex h : c.hexes) {
    for (Vertex_id& v : h) v = copy(v);
    hexes.push_back(h);
  }
  const Hex_mesh mesh = Hex_mesh::from_hexes(std::move(hexes), u.vertex_count + c.vertex_count);
  return certify(mesh, &input);
}

}  // namespace hexcomb::test
