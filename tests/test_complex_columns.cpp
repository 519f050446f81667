// Column surgery (collapse along a diagonal, insertion along a ladder), the
// diagonal collapse of quads it does to the boundary, and the composition by
// base points built on them (the paper's §5, one pair of base points).
#include <doctest/doctest.h>

#include "corpus_path.hpp"

#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/strategy/arrangement.hpp"
#include "hexcomb/strategy/column_composition.hpp"
#include "hexcomb/strategy/search.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/surface/surface_problem.hpp"
#include "hexcomb/surface/diagonal_collapse.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/complex_columns.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <algorithm>

using namespace hexcomb;

namespace {

// A mesh's boundary in compact ids (interior ids are unused there), with
// the compact id of every mesh vertex.
struct Boundary_surface {
  Quad_surface surface;
  Vertex_map<Vertex_id> id;
};
Boundary_surface surface_of(const Hex_mesh& m) {
  const Quad_soup c = compacted(m.boundary());
  Vertex_map<Vertex_id> id(m.vertex_count(), no_vertex);
  for (Vertex_id v : vertices(c.vertex_count)) id[vertex_at(c.label(v))] = v;
  return {Quad_surface::from_soup(c), id};
}

// The quad of s with the given corners, and where corner v is in it.
std::pair<Quad_index, int> find_quad(const Quad_surface& s, Quad corners, Vertex_id v) {
  std::sort(corners.begin(), corners.end());
  for (Quad_index i : s.quad_indices()) {
    Quad t = s.quads()[i];
    const auto at = static_cast<int>(std::find(t.begin(), t.end(), v) - t.begin());
    std::sort(t.begin(), t.end());
    if (t == corners) return {i, at};
  }
  FAIL("no such quad");
  return {Quad_index(0), 0};
}

// Turning around a rung from a fin face on side 0 until the boundary: the
// boundary dart a ladder search starts from.
Dart to_boundary(const Gmap<3>& g, Dart d) {
  for (;;) {
    const Dart e = g.alpha(d, 2);
    if (g.is_free(e, 3)) return e;
    d = g.alpha(e, 3);
  }
}

Ladder_ends ends_of(const Hex_complex& k, const Ladder& l) {
  const Gmap<3>& g = k.map();
  const Hex_complex::Cells edges = k.edges();
  return {{to_boundary(g, g.alpha(l.fin0.front(), 1)), to_boundary(g, g.alpha(l.fin1.front(), 1))},
          {edges.of_dart[g.alpha(l.fin0.back(), 0, 1)], edges.of_dart[g.alpha(l.fin1.back(), 0, 1)]}};
}

std::size_t self_intersection_columns(const Gmap<3>& g) {
  std::size_t n = 0;
  for (const Sheet& s : sheets(g).sheets) n += s.self_intersection_chords.size();
  return n;
}

struct Round_trips {
  std::size_t columns = 0, collapses = 0, back = 0, found = 0, smoothed = 0;
  // Collapses of columns that meet the boundary only in their end quads;
  // of those, the ones whose end quads' diagonal collapse is a surface, and
  // the ones whose boundary is that surface.
  std::size_t clear = 0, smoothed_surface = 0, boundary_is_diagonal_collapse = 0;
};

// Whether the column's hexes meet the boundary only in its two end quads.
bool meets_boundary_at_ends_only(const Hex_mesh& m, const Hex_chord& chord) {
  Vertex_map<bool> on_boundary(m.vertex_count(), false);
  for (const Quad& q : m.boundary().quads)
    for (Vertex_id v : q) on_boundary[v] = true;
  std::vector<Vertex_id> ends;
  for (auto [h, f] : chord.ends)
    for (Vertex_id v : m.face(h, f)) ends.push_back(v);
  for (Hex_index h : chord.hexes)
    for (Vertex_id v : m.hexes()[h])
      if (on_boundary[v] && std::find(ends.begin(), ends.end(), v) == ends.end()) return false;
  return true;
}

// Every open self-intersection column of every sheet, from each of the 8
// darts of its first end face: collapsed, searched for, and put back.
Round_trips round_trips(const Hex_mesh& m) {
  Round_trips r;
  const Hex_complex k(m);
  const Hex_chord_analysis ca = hex_chords(m);
  const Boundary_surface bs = surface_of(m);
  const std::size_t before = self_intersection_columns(m.map());
  for (const Sheet& sheet : sheets(m).sheets)
    for (std::size_t c : sheet.self_intersection_chords) {
      const Hex_chord& chord = ca.chords[c];
      if (chord.closed) continue;
      ++r.columns;
      for (int j = 0; j < 8; ++j) {
        const Dart start = Hex_complex::dart(chord.ends[0].first, 8 * chord.ends[0].second + j);
        const auto collapsed = collapse_column(k, start);
        if (!collapsed) continue;
        ++r.collapses;
        const Ladder& l = collapsed->ladder;
        const auto back = insert_column(collapsed->complex, l);
        if (back && isomorphic(*back, k)) ++r.back;
        Ladder_options lo;
        lo.max_length = l.length();
        lo.max_ladders = 100000;
        for (const Ladder& x : ladders(collapsed->complex, ends_of(collapsed->complex, l), lo))
          if (x.fin0 == l.fin0 && x.fin1 == l.fin1) {
            ++r.found;
            break;
          }
        if (self_intersection_columns(collapsed->complex.map()) < before) ++r.smoothed;
        // On the boundary: the end quads collapsed along the column's diagonal.
        if (!meets_boundary_at_ends_only(m, chord)) continue;
        ++r.clear;
        Quad pq = m.face(chord.ends[0].first, chord.ends[0].second), qq = m.face(chord.ends[1].first, chord.ends[1].second);
        for (Vertex_id& v : pq) v = bs.id[v];
        for (Vertex_id& v : qq) v = bs.id[v];
        const auto [p, pc] = find_quad(bs.surface, pq, bs.id[m.vertex(start)]);
        // Q's glued corner: where the column's line from the start's corner ends.
        Dart top = start;
        while (true) {
          const Dart up = Hex_complex::opposite(top);
          if (m.map().is_free(up, 3)) {
            top = up;
            break;
          }
          top = m.map().alpha(up, 3);
        }
        const auto [q, qc] = find_quad(bs.surface, qq, bs.id[m.vertex(top)]);
        const Hex_complex::Boundary cb = collapsed->complex.boundary();
        const Diagonal d[2] = {{p, pc % 2}, {q, qc % 2}};
        const auto glued = collapse_diagonals(bs.surface, d);  // none: a quad would repeat a corner
        bool surface = false, matched = false;
        try {
          if (glued) {
            const Quad_surface smoothed =
                Quad_surface::from_soup(compact(*glued, bs.surface.vertex_count(), "smoothed").soup);
            surface = true;
            matched = isomorphism(cb.map, smoothed.map()).has_value();
          }
        } catch (const Surface_error&) {
          // Glued sides at a corner of degree 3 make an edge of 4 quads,
          // which the complex's boundary map keeps apart as two edges.
        }
        if (surface) ++r.smoothed_surface;
        if (matched) ++r.boundary_is_diagonal_collapse;
      }
    }
  return r;
}

}  // namespace

TEST_CASE("a column opened along a straight ladder in a grid is a certified mesh with two more boundary quads") {
  // 2x2x2 grid, vertex (i, j, k) = i + 3 (j + 3 k): the ladder up the middle
  // from the bottom face's centre to the top face's, fins along x.
  const Hex_mesh grid = hex_grid(2, 2, 2);
  const Hex_complex k(grid);
  const auto id = [](int i, int j, int l) { return vertex_at(i + 3 * (j + 3 * l)); };
  const Gmap<3>& g = k.map();
  const Hex_complex::Cells edges = k.edges();
  Ladder_ends ends;
  std::vector<std::uint32_t> end_rungs;
  for (Dart d : g.darts()) {
    if (!g.is_free(d, 3)) continue;
    const Vertex_id u = grid.vertex(d), v = grid.vertex(g.alpha(d, 0));
    const Quad f = grid.face(Hex_mesh::hex_of(d), Hex_mesh::face_of(d));
    const bool side0 = std::find(f.begin(), f.end(), id(1, 0, 0)) != f.end();  // bottom quads with y < 1
    if (u == id(1, 1, 0) && side0 && v == id(0, 1, 0)) ends.start[0] = d;
    if (u == id(1, 1, 0) && side0 && v == id(2, 1, 0)) ends.start[1] = d;
    if (u == id(1, 1, 2) && (v == id(0, 1, 2) || v == id(2, 1, 2)) &&
        std::find(end_rungs.begin(), end_rungs.end(), edges.of_dart[d]) == end_rungs.end())
      end_rungs.push_back(edges.of_dart[d]);
  }
  REQUIRE(end_rungs.size() == 2);
  ends.end_rungs = {end_rungs[0], end_rungs[1]};
  const std::vector<Ladder> found = ladders(k, ends);
  REQUIRE(found.size() == 1);  // the straight one; the grid has no other
  CHECK(found[0].length() == 2);
  const auto opened = insert_column(k, found[0]);
  REQUIRE(opened);
  CHECK(opened->hex_count() == 10);
  const auto mesh = opened->to_hex_mesh();
  REQUIRE(mesh);
  CHECK(certify(*mesh).valid());
  CHECK(mesh->boundary().quads.size() == 24 + 2);
  // Collapsing the new column from its bottom end gives the grid back.
  const Hex_index column(8);  // the first new hex
  std::optional<Dart> bottom;
  for (int j = 0; j < 48 && !bottom; ++j)
    if (opened->map().is_free(Hex_complex::dart(column, j), 3)) bottom = Hex_complex::dart(column, j);
  REQUIRE(bottom);
  const auto collapsed = collapse_column(*opened, *bottom);
  REQUIRE(collapsed);
  CHECK(isomorphic(collapsed->complex, k));
  CHECK(collapsed->ladder.length() == 2);
}

TEST_CASE("every self-intersection column of the pyramid's 38-hex mesh and of search meshes collapses and goes back") {
  std::vector<std::pair<std::string, Hex_mesh>> meshes;
  meshes.emplace_back("recipe 38", io::read_hex_mesh(test::corpus("arrangement/schneiders_pyramid_recipe_38.vtk")).mesh);
  for (const Quad_soup& soup : io::read_surfaces(test::corpus("quadrangulations/q3c_F10.txt"))) {
    Search_options so;
    so.time_limit_seconds = 5;
    const Search_result r = search_hexes(Quad_surface::from_soup(soup), so);
    REQUIRE(r.status == Search_result::Status::solved);
    meshes.emplace_back(soup.name, Hex_mesh::from_hexes(r.hexes, r.vertex_count));
  }
  Round_trips all;
  for (const auto& named : meshes) {
    // Not a structured binding: clang 14 cannot capture those in CAPTURE's lambda.
    const std::string& name = named.first;
    CAPTURE(name);
    const Round_trips r = round_trips(named.second);
    CHECK(r.back == r.collapses);
    CHECK(r.smoothed == r.collapses);
    CHECK(r.boundary_is_diagonal_collapse == r.smoothed_surface);
    all.columns += r.columns;
    all.collapses += r.collapses;
    all.back += r.back;
    all.found += r.found;
    all.clear += r.clear;
    all.smoothed_surface += r.smoothed_surface;
    if (name == "recipe 38") {
      // Its 24-chord's sheet meets itself along 4 columns; collapsing
      // along one diagonal of each works from 2 of its 4 corners each.
      CHECK(r.columns == 4);
      CHECK(r.collapses == 8);
      CHECK(r.found == 8);
    }
  }
  MESSAGE("columns ", all.columns, ", collapses ", all.collapses, ", back ", all.back, ", ladders found ", all.found,
          ", off the boundary but at the ends ", all.clear, ", smoothed ends a surface ", all.smoothed_surface);
  CHECK(all.smoothed_surface > 0);
}

// Column collapses one after another until none applies, then the columns
// back in reverse order: every collapse removes a self-intersection column
// and the whole comes back.
std::size_t decompose_and_recompose(const Hex_mesh& m) {
  const Column_decomposition d = decompose_columns(Hex_complex(m));
  for (std::size_t i = 0; i + 1 < d.stages.size(); ++i)
    CHECK(self_intersection_columns(d.stages[i + 1].map()) < self_intersection_columns(d.stages[i].map()));
  const auto back = recompose_columns(d);
  REQUIRE(back);
  CHECK(isomorphic(*back, Hex_complex(m)));
  const auto mesh = back->to_hex_mesh_bounded_by(surface_of(m).surface);
  REQUIRE(mesh);
  CHECK(certify(*mesh).valid());
  return d.ladders.size();
}

TEST_CASE("one column after another: self-intersections taken out in turn, and put back in reverse order") {
  const Hex_mesh recipe = io::read_hex_mesh(test::corpus("arrangement/schneiders_pyramid_recipe_38.vtk")).mesh;
  // Of the 24-chord sheet's 4 columns one comes out; the other three then
  // each reach the boundary at a side face.
  CHECK(decompose_and_recompose(recipe) == 1);
  std::size_t deepest = 0;
  for (const Quad_soup& soup : io::read_surfaces(test::corpus("quadrangulations/q3c_F12.txt"))) {
    Search_options so;
    so.time_limit_seconds = 5;
    const Search_result r = search_hexes(Quad_surface::from_soup(soup), so);
    REQUIRE(r.status == Search_result::Status::solved);
    CAPTURE(soup.name);
    deepest = std::max(deepest, decompose_and_recompose(Hex_mesh::from_hexes(r.hexes, r.vertex_count)));
  }
  MESSAGE("longest sequence of column collapses on the 12-quad spheres' search meshes: ", deepest);
  CHECK(deepest >= 3);
}

TEST_CASE("Schneiders' pyramid composed by a pair of base points of identical type, as the paper chooses") {
  const Quad_surface pyr = Quad_surface::from_soup(io::read_surface(test::corpus("named/schneiders_pyramid.txt")));
  const Composition_result r = compose_by_base_points(pyr);
  REQUIRE(r.ok());
  Quad_soup target;
  target.vertex_count = pyr.vertex_count();
  target.quads = pyr.quads();
  CHECK(certify(*r.mesh, &target).valid());
  REQUIRE(r.step);
  CHECK(r.step->type == Point_type::identical);
  CHECK(r.step->triple_circuit);
  CHECK(r.step->chord_length == 24);
  CHECK(r.step->inner_quads == 14);
  CHECK(r.mesh->hex_count() ==
        r.step->inner_hexes + r.step->cylinder_hexes + r.step->column_hexes + r.step->recovery_hexes);
  // The polish is a node budget, so the count is the same on every machine:
  // the smoothed sphere's 48-hex first mesh (the built-in database holds only
  // grown meshes) does not improve within it; two cylinders of 14 quads
  // each, a 6-hex column and no recovery (the paper: 146 after its
  // recovery).
  CHECK(r.step->inner_hexes == 48);
  CHECK(r.step->cylinders == 2);
  CHECK(r.step->cylinder_hexes == 28);
  CHECK(r.step->column_hexes == 6);
  CHECK(r.step->recovery_hexes == 0);
  CHECK(r.mesh->hex_count() == 82);
  MESSAGE(r.mesh->hex_count(), " hexes: ", r.step->inner_hexes, " + cylinder ", r.step->cylinder_hexes, " + column ",
          r.step->column_hexes, " + recovery ", r.step->recovery_hexes);
  // The paper's claim on the result: the 24-chord's sheet is orientable (the
  // base points are of identical type) and meets itself along a column from
  // P to Q, the basic self-intersection curve.
  const auto sorted_quad = [](Quad q) {
    std::sort(q.begin(), q.end());
    return q;
  };
  const Quad p = sorted_quad(pyr.quads()[r.step->p]), q = sorted_quad(pyr.quads()[r.step->q]);
  const Sheet_analysis sa = sheets(*r.mesh);
  const Hex_chord_analysis ca = hex_chords(*r.mesh);
  bool joined = false;
  for (const Sheet& sheet : sa.sheets) {
    if (sheet.closed || sheet.self_intersection_chords.empty()) continue;
    // A disk meeting itself along 4 columns, as Table 1's 24-chord sheet.
    CHECK(sheet.is_disk());
    CHECK(sheet.self_intersection_chords.size() == 4);
    for (std::size_t c : sheet.self_intersection_chords) {
      const Hex_chord& chord = ca.chords[c];
      if (chord.closed) continue;
      const Quad a = sorted_quad(r.mesh->face(chord.ends[0].first, chord.ends[0].second));
      const Quad b = sorted_quad(r.mesh->face(chord.ends[1].first, chord.ends[1].second));
      joined = joined || (a == p && b == q) || (a == q && b == p);
    }
  }
  CHECK(joined);
  CHECK(r.step->orientable);
  CHECK(r.step->euler_characteristic == 1);
  CHECK(r.step->self_intersection_columns == 4);
  // The arrangement strategy falls back on it: the paper's example now
  // meshes by the paper's method.
  const Arrangement_result a = arrange_surfaces(pyr);
  REQUIRE(a.ok());
  REQUIRE(a.insertions.size() == 1);
  CHECK(a.insertions[0].kind == Surface_insertion::Kind::column);
  CHECK(certify(Hex_mesh::from_hexes(a.hexes, a.vertex_count), &target).valid());
}

TEST_CASE("smoothing the pyramid's 24-chord at a pair of base points cuts its loops off") {
  const Quad_surface pyr = Quad_surface::from_soup(io::read_surface(test::corpus("named/schneiders_pyramid.txt")));
  const Composition_result r = compose_by_base_points(pyr);
  REQUIRE(r.step);
  std::size_t best = 0;
  for (int pc = 0; pc < 2; ++pc)
    for (int qc = 0; qc < 2; ++qc) {
      const Diagonal d[2] = {{r.step->p, pc}, {r.step->q, qc}};
      const auto glued = collapse_diagonals(pyr, d);
      REQUIRE(glued);
      CHECK(glued->quads.size() == 14);
      try {
        const Quad_surface s = Quad_surface::from_soup(compact(*glued, pyr.vertex_count(), "smoothed").soup);
        best = std::max(best, Chords(s).size());
      } catch (const Surface_error&) {
      }
    }
  // The 8-chord, and the 24-chord split at its two base points.
  CHECK(best >= 3);
  // A corner glued to itself is refused.
  const Diagonal twice[2] = {{Quad_index(0), 0}, {Quad_index(0), 0}};
  CHECK_FALSE(collapse_diagonals(pyr, twice));
}

TEST_CASE("composition reaches small spheres no order of chord collapses does, through any pair of self-crossings") {
  // q3c_F12: 11 even 3-connected spheres of 12 quads.  Collapse orders
  // alone mesh 2; composition adds one more (plantri-q-F12-000003), whose
  // column joins two self-crossings that are not a triple-circuit's base points.
  std::size_t by_collapses = 0, composed = 0;
  for (const Quad_soup& soup : io::read_surfaces(test::corpus("quadrangulations/q3c_F12.txt"))) {
    const Quad_surface s = Quad_surface::from_soup(soup);
    Arrangement_options collapses_only;
    collapses_only.compose = false;
    if (arrange_surfaces(s, collapses_only).ok()) {
      ++by_collapses;
      continue;
    }
    const Composition_result r = compose_by_base_points(s);
    if (!r.ok()) continue;
    CAPTURE(soup.name);
    ++composed;
    Quad_soup target;
    target.vertex_count = s.vertex_count();
    target.quads = s.quads();
    CHECK(certify(*r.mesh, &target).valid());
    CHECK(soup.name == "plantri-q-F12-000003");
    CHECK_FALSE(r.step->triple_circuit);
    CHECK(r.step->self_intersection_columns >= 1);
  }
  CHECK(by_collapses == 2);
  CHECK(composed == 1);
}
