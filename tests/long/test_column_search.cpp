// Long: composition through the constrained search.  On plantri-q-F14-000030
// (one chord crossing itself at all 14 quads) no order of chord collapses
// reaches the cube and no first mesh of a smoothed sphere has room for a
// column; searching the smoothed spheres through their meshes finds one.
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/strategy/arrangement_claim.hpp"
#include "hexcomb/strategy/column_composition.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <string>

using namespace hexcomb;

TEST_CASE("plantri-q-F14-000030 is composed only by searching the smoothed spheres through their meshes") {
  const Quad_surface s = Quad_surface::from_soup(io::read_surface(test::corpus("quadrangulations/q3c_F14.txt"), 29));
  REQUIRE(s.name() == "plantri-q-F14-000030");
  Composition_options o;
  o.time_limit_seconds = 120;
  const Composition_result first = compose_by_base_points(s, o);
  CHECK_FALSE(first.ok());
  CHECK(first.smoothings > 0);
  CHECK(first.ladders == 0);  // no first mesh has room: no wall at a glued corner
  o.column_search_seconds = 5;
  const Composition_result r = compose_by_base_points(s, o);
  REQUIRE(r.ok());
  Quad_soup target;
  target.vertex_count = s.vertex_count();
  target.quads = s.quads();
  CHECK(certify(*r.mesh, &target).valid());
  CHECK(r.ladders > 0);
  // The column joins two of the chord's 14 self-crossings that are not a
  // triple-circuit's base points.
  CHECK(r.step->chord_self_intersections == 14);
  CHECK_FALSE(r.step->triple_circuit);
  // The paper's claim holds on its sheets too.
  CHECK(check_sheet_claim(*r.mesh).counterexamples() == 0);
  CHECK(r.mesh->hex_count() ==
        r.step->inner_hexes + r.step->cylinder_hexes + r.step->column_hexes + r.step->recovery_hexes);
  MESSAGE(r.mesh->hex_count(), " hexes: ", r.step->inner_hexes, " + cylinder ", r.step->cylinder_hexes, " + column ",
          r.step->column_hexes, " + recovery ", r.step->recovery_hexes, "; the chord's sheet ",
          std::string(r.step->orientable ? "orientable" : "non-orientable"), ", Euler characteristic ", r.step->euler_characteristic,
          ", ", std::string(to_string(r.step->type)), " pair");
}
