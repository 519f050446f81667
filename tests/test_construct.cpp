// The linear construction (research-algorithms §4): the core by coning and
// tetrahedron splitting, the buffer cells and their templates, and the whole
// mesh, on corpus inputs and random surfaces.
#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/strategy/buffer_templates.hpp"
#include "hexcomb/strategy/construct.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "strategy/construct_core.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace hexcomb;

namespace {

std::vector<Quad_surface> load_all(const std::string& relative) {
  std::vector<Quad_surface> out;
  for (const Quad_soup& s : io::read_surfaces(test::corpus(relative))) out.push_back(Quad_surface::from_soup(s));
  return out;
}

Quad_soup soup_of(const std::vector<Quad>& quads, std::size_t vertex_count) {
  Quad_soup b;
  b.vertex_count = vertex_count;
  b.quads = Quad_map<Quad>(quads);
  return b;
}

// The even 3-connected surfaces of a corpus file.
std::vector<Quad_surface> hexable(const std::string& relative) {
  std::vector<Quad_surface> out;
  for (Quad_surface& s : load_all(relative))
    if (hexability_problems(s).empty()) out.push_back(std::move(s));
  return out;
}

std::set<Vertex_id> vertex_set(const Quad& q) { return {q.begin(), q.end()}; }

}  // namespace

TEST_CASE("cone over a tetrahedron: four hexes, the rhombic dodecahedron as boundary (cubical subdivision)") {
  // T = the boundary of a tetrahedron, triangles outward; vertices 0-3, edge
  // midpoints 4-9, centres 10-13; the rest are the cone's interior barycentres.
  const auto V = [](std::uint32_t i) { return Vertex_id(i); };
  const std::array<std::array<Vertex_id, 3>, 4> tris{
      {{V(0), V(2), V(1)}, {V(0), V(1), V(3)}, {V(1), V(2), V(3)}, {V(0), V(3), V(2)}}};
  std::map<std::pair<Vertex_id, Vertex_id>, Vertex_id> mid, fan;
  std::uint32_t next = 4;
  auto edge_id = [&](std::map<std::pair<Vertex_id, Vertex_id>, Vertex_id>& m, Vertex_id a, Vertex_id b,
                     std::uint32_t& counter) {
    const auto k = std::minmax(a, b);
    auto [it, inserted] = m.try_emplace({k.first, k.second}, V(counter));
    if (inserted) ++counter;
    return it->second;
  };
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) edge_id(mid, t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)], next);
  REQUIRE(next == 10);
  next = 14;
  const Vertex_id apex = V(next++);
  const Vertex_id ray0 = V(next);
  next += 4;
  std::vector<Hex> hexes;
  std::vector<Quad> boundary;
  for (std::size_t i = 0; i < 4; ++i) {
    construct::Cone_triangle c{};
    c.corner = tris[i];
    for (int k = 0; k < 3; ++k) {
      const Vertex_id a = tris[i][static_cast<std::size_t>(k)], b = tris[i][static_cast<std::size_t>((k + 1) % 3)];
      c.edge_mid[static_cast<std::size_t>(k)] = edge_id(mid, a, b, next);
      c.corner_ray[static_cast<std::size_t>(k)] = shifted(ray0, a.index());
      c.edge_fan[static_cast<std::size_t>(k)] = edge_id(fan, a, b, next);
    }
    c.centre = V(static_cast<std::uint32_t>(10 + i));
    c.tet = V(next++);
    construct::append_cone_hexes(c, apex, hexes);
    for (int k = 0; k < 3; ++k)
      boundary.push_back({c.corner[static_cast<std::size_t>(k)], c.edge_mid[static_cast<std::size_t>(k)], c.centre,
                          c.edge_mid[static_cast<std::size_t>((k + 2) % 3)]});
  }
  CHECK(hexes.size() == 16);
  const Quad_soup b = soup_of(boundary, next);
  const Certificate cert = certify(Hex_mesh::from_hexes(hexes, next), &b);
  CHECK_MESSAGE(cert.valid(), (cert.violations.empty() ? "" : cert.violations.front().detail));
}

TEST_CASE("core: 8n hexes, boundary R with 6n quads, each hex meeting R in nothing or one quad (§4.2)") {
  std::size_t meshed = 0;
  for (const char* file : {"named/cube.txt", "named/schneiders_pyramid.txt", "named/tetragonal_trapezohedron.txt",
                           "named/cube_3x3x3.txt", "quadrangulations/q3c_F12.txt", "quadrangulations/q3c_F14.txt",
                           "gmsh/sphere_q100.txt", "gmsh/lshape_q100.txt"}) {
    for (const Quad_surface& s : hexable(file)) {
      CAPTURE(s.name());
      const construct::Core core = construct::build_core(s);
      const std::size_t n = s.quad_count();
      CHECK(core.hexes.size() == 8 * n);
      std::vector<Quad> r_boundary;
      for (Quad_index q : s.quad_indices())
        for (const Quad& r : core.boundary_quads(s, q)) r_boundary.push_back(r);
      // The black corners of every quad are opposite, so every diagonal joins two blacks.
      for (Quad_index q : s.quad_indices()) {
        CHECK(core.colour[core.corner(s, q, 0)] == 0);
        CHECK(core.colour[core.corner(s, q, 1)] == 1);
        CHECK(core.colour[core.corner(s, q, 2)] == 0);
      }
      // Interior: nothing of the core touches the input vertices.
      for (const Hex& h : core.hexes)
        for (Vertex_id v : h) CHECK(v.index() >= s.vertex_count());
      const Quad_soup r = soup_of(r_boundary, core.vertex_count);
      const Certificate cert = certify(Hex_mesh::from_hexes(core.hexes, core.vertex_count), &r);
      CHECK_MESSAGE(cert.valid(), (cert.violations.empty() ? "" : cert.violations.front().detail));
      // Each hex holds the four corners of at most one R quad and no other R vertex.
      Vertex_map<std::uint8_t> on_r(core.vertex_count, 0);
      for (const Quad& q : r_boundary)
        for (Vertex_id v : q) on_r[v] = 1;
      std::set<std::set<Vertex_id>> r_quads;
      for (const Quad& q : r_boundary) r_quads.insert(vertex_set(q));
      for (const Hex& h : core.hexes) {
        std::set<Vertex_id> touch;
        for (Vertex_id v : h)
          if (on_r[v]) touch.insert(v);
        CHECK((touch.empty() || (touch.size() == 4 && r_quads.count(touch) == 1)));
      }
      ++meshed;
    }
  }
  CHECK(meshed > 20);
}

TEST_CASE("buffer cells: 16 and 18 quads, even 3-connected spheres; walls are functions of the edge (§4.3)") {
  using namespace construct;
  for (const auto& [walls, quads] : {std::pair{Wall_pattern{true, false, false, false}, 16u},
                                     std::pair{Wall_pattern{true, true, true, false}, 18u},
                                     std::pair{Wall_pattern{false, true, false, false}, 16u},
                                     std::pair{Wall_pattern{true, true, false, true}, 18u}}) {
    const std::vector<Quad> cell = buffer_cell_boundary(walls);
    CHECK(cell.size() == quads);
    CHECK(cell.front() == slot_quad(slot_a, slot_b, slot_c, slot_d));
    // Slots of absent wall vertices are unused: number the cell's vertices densely.
    std::map<Vertex_id, Vertex_id> dense;
    std::vector<Quad> renumbered = cell;
    for (Quad& q : renumbered)
      for (Vertex_id& v : q) v = dense.try_emplace(v, vertex_at(dense.size())).first->second;
    const Quad_surface s =
        Quad_surface::from_quads(Quad_map<Quad>(renumbered), "cell");  // throws unless closed, manifold, oriented
    CHECK(s.euler_characteristic() == 2);
    CHECK(hexability_problems(s).empty());
  }
  // The wall over ab seen from the cell on the other side of ab is the same
  // set of quads: mirror the cell (a <-> c swaps nothing on ab only when the
  // neighbour's a, b are this a, b), so compare the wall piece of two cells
  // that share ab with different other walls.
  const auto piece = [](const Wall_pattern& w, const char* name) {
    for (const Interface_piece& p : buffer_cell_pieces(w))
      if (std::string(p.name) == name) return p.cells;
    return std::vector<std::vector<Vertex_id>>{};
  };
  CHECK(piece({true, false, false, false}, "wall ab") == piece({true, true, true, false}, "wall ab"));
  CHECK(piece({false, true, false, false}, "wall ab") == piece({false, true, true, true}, "wall ab"));
  CHECK(piece({true, false, false, false}, "wall ab") != piece({false, true, false, false}, "wall ab"));
}

TEST_CASE("parity T-join: every quad has an odd number of three-quad walls, so every cell has 16 or 18 quads (§4.3)") {
  std::size_t checked = 0;
  for (const char* file : {"named/cube.txt", "named/schneiders_pyramid.txt", "named/tetragonal_trapezohedron.txt",
                           "named/cube_3x3x3.txt", "quadrangulations/q3c_F12.txt", "quadrangulations/q3c_F14.txt",
                           "gmsh/sphere_q1k.txt", "gmsh/cylinder_q1k.txt"}) {
    for (const Quad_surface& s : hexable(file)) {
      CAPTURE(s.name());
      const Dart_map<std::uint32_t> edge_of_dart = s.edge_labels();
      const std::vector<std::uint8_t> walls = construct::three_quad_walls(s, edge_of_dart);
      REQUIRE(walls.size() == s.edge_count());
      for (Quad_index q : s.quad_indices()) {
        int three = 0;
        for (int k = 0; k < 4; ++k) three += walls[edge_of_dart[Quad_surface::dart(q, 2 * k)]];
        CHECK((three == 1 || three == 3));
      }
      ++checked;
    }
  }
  CHECK(checked > 20);
}

TEST_CASE("cell symmetries: a template cell's boundary, relabelled, is the boundary of the cell it fills") {
  using namespace construct;
  // Every cell is an A16 (one three-quad wall) or a B18 (three) seen through
  // one of the four colour-preserving symmetries of its quad.
  for (const Wall_pattern& walls : {Wall_pattern{true, false, false, false}, Wall_pattern{true, true, true, false}}) {
    std::set<Wall_pattern> reached;
    for (const Cell_symmetry& g : cell_symmetries) {
      const Wall_pattern target = permuted_walls(walls, g);
      reached.insert(target);
      const auto p = slot_permutation(g);
      std::set<std::vector<Vertex_id>> mapped, expected;
      for (const Quad& q : buffer_cell_boundary(walls)) {
        std::vector<Vertex_id> m;
        for (Vertex_id v : q) m.push_back(Vertex_id(p[v.index()]));
        if (g.reflection) std::reverse(m.begin(), m.end());
        std::rotate(m.begin(), std::min_element(m.begin(), m.end()), m.end());
        mapped.insert(m);
      }
      for (const Quad& q : buffer_cell_boundary(target)) {
        std::vector<Vertex_id> m(q.begin(), q.end());
        std::rotate(m.begin(), std::min_element(m.begin(), m.end()), m.end());
        expected.insert(m);
      }
      CHECK(mapped == expected);  // same quads, same orientation
    }
    CHECK(reached.size() == 4);  // the four placements of the odd (or even) wall
  }
}

TEST_CASE("templates: certified meshes of A16 and B18; their pillowed variants meet the gluing condition (§4.4)") {
  using namespace construct;
  for (const Buffer_template* t : {&template_a16(), &template_b18()}) {
    const std::vector<Quad> cell = buffer_cell_boundary(t->walls);
    CAPTURE(cell.size());
    REQUIRE(!t->hexes.empty());
    const Quad_soup boundary = soup_of(cell, t->vertex_count);
    CHECK(certify(Hex_mesh::from_hexes(t->hexes, t->vertex_count), &boundary).valid());
    // The bare meshes touch the boundary in more than one cell somewhere.
    CHECK(!hexes_touching_boundary_badly(t->hexes, cell).empty());
    // The pillowed variant: one more hex per boundary quad, still a mesh of
    // the cell, and every hex meets the boundary in nothing or exactly the
    // vertices of one boundary vertex, edge or quad (which the certificate
    // makes a face of the hex).
    const Buffer_template p = pillowed(*t);
    CHECK(p.hexes.size() == t->hexes.size() + cell.size());
    const Quad_soup pillowed_boundary = soup_of(cell, p.vertex_count);
    CHECK(certify(Hex_mesh::from_hexes(p.hexes, p.vertex_count), &pillowed_boundary).valid());
    CHECK(hexes_touching_boundary_badly(p.hexes, cell).empty());
  }
  // The condition can fail: a hex touching the boundary in a quad and a
  // separate edge meets it in no single cell.
  CHECK(hexes_touching_boundary_badly({make_hex({0, 1, 2, 3, 4, 5, 6, 7})},
                                      {make_quad({0, 3, 2, 1}), make_quad({4, 5, 9, 8})}) ==
        std::vector<Hex_index>{Hex_index(0)});
  CHECK(template_a16().walls == Wall_pattern{true, false, false, false});
  CHECK(template_b18().walls == Wall_pattern{true, true, true, false});
}

namespace {

// Builds and certifies the construction of s against s itself; returns the
// hex count (0 when it failed).
std::size_t certified_construction(const Quad_surface& s, construct::Templates t = construct::Templates::pillowed) {
  const construct::Construction c = construct::construct_hexes(s, t);
  const Quad_soup boundary = soup_of(s.quads().values(), s.vertex_count());
  const Certificate cert = certify(Hex_mesh::from_hexes(c.hexes, c.vertex_count), &boundary, 3);
  // The pillowed and the fitted templates always fit; the bare ones only on
  // some inputs.
  if (t != construct::Templates::bare) CHECK_MESSAGE(cert.valid(), s.name(), ": ", cert.violation_count, " violations");
  CHECK(c.core_hexes == 8 * s.quad_count());
  CHECK(c.a16_cells + c.b18_cells == s.quad_count());
  // Every cell holds its template, bare (56 or 52 hexes) or with one pillow
  // hex per cell quad (72 or 70), and the pillowed ones are counted.
  REQUIRE(c.cell_begin.size() == s.quad_count() + 1);
  CHECK(c.cell_begin.front() == c.core_hexes);
  CHECK(c.cell_begin.back() == c.hexes.size());
  const std::size_t a16 = construct::template_a16().hexes.size(), b18 = construct::template_b18().hexes.size();
  std::size_t pillowed = 0;
  for (Quad_index q : s.quad_indices()) {
    const std::size_t n = c.cell_begin[q.index() + 1] - c.cell_begin[q.index()];
    CHECK((n == a16 || n == b18 || n == a16 + 16 || n == b18 + 18));
    pillowed += n == a16 + 16 || n == b18 + 18;
  }
  CHECK(pillowed == c.pillowed_cells);
  CHECK(c.pillowed_cells == (t == construct::Templates::pillowed ? s.quad_count()
                             : t == construct::Templates::bare   ? 0
                                                                 : c.pillowed_cells));
  return cert.valid() ? c.hexes.size() : 0;
}

}  // namespace

TEST_CASE("construction: every even 3-connected corpus surface gets a certified mesh, with either templates") {
  std::size_t meshed = 0, meshed_bare = 0;
  for (const char* file : {"quadrangulations/q3c_F06.txt", "quadrangulations/q3c_F08.txt", "quadrangulations/q3c_F10.txt",
                           "quadrangulations/q3c_F12.txt", "quadrangulations/q3c_F14.txt", "named/cube.txt",
                           "named/cube_2x2x2.txt", "named/cube_3x3x3.txt", "named/schneiders_pyramid.txt",
                           "named/tetragonal_trapezohedron.txt", "gmsh/sphere_q100.txt", "gmsh/box_q100.txt",
                           "gmsh/cylinder_q100.txt", "gmsh/lshape_q100.txt", "gmsh/sphere_q1k.txt", "gmsh/box_q1k.txt"}) {
    for (const Quad_surface& s : hexable(file)) {
      CAPTURE(s.name());
      const std::size_t pillowed = certified_construction(s);
      const std::size_t bare = certified_construction(s, construct::Templates::bare);
      const std::size_t fitted = certified_construction(s, construct::Templates::fitted);
      meshed += pillowed > 0;
      meshed_bare += bare > 0;
      // Fitted is the bare assembly where that certifies, and never more
      // than the pillowed one.
      CHECK(fitted > 0);
      if (bare > 0) CHECK(fitted == bare);
      CHECK(fitted <= pillowed);
    }
  }
  CHECK(meshed == 74 + 5 + 6);  // all 74 even q3c spheres up to 14 quads, 5 named, 6 gmsh
  MESSAGE("bare templates fit ", meshed_bare, " of ", meshed);
  CHECK(meshed_bare == 62);  // deterministic: the same templates, placements and T-join every run
}

TEST_CASE("construction: random even 3-connected spheres") {
  std::size_t meshed = 0, fitted_hexes = 0, quads = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(6 + 2 * (seed * 37 % 300), seed));
    REQUIRE(hexability_problems(s).empty());
    meshed += certified_construction(s) > 0;
    const std::size_t fitted = certified_construction(s, construct::Templates::fitted);
    CHECK(fitted > 0);
    fitted_hexes += fitted;
    quads += s.quad_count();
  }
  CHECK(meshed == 40);
  // Violations of the bare assembly are local: fitting pillows few cells,
  // so the whole stays under 65 hexes a quad (64 bare, 80 pillowed).
  MESSAGE("fitted: ", fitted_hexes, " hexes for ", quads, " quads");
  CHECK(fitted_hexes < 65 * quads);
}

TEST_CASE("construction: fitting pillows few cells of the gmsh surfaces, in two rounds") {
  for (const char* file : {"gmsh/box_q100.txt", "gmsh/lshape_q100.txt", "gmsh/sphere_q1k.txt", "gmsh/box_q1k.txt"}) {
    for (const Quad_surface& s : hexable(file)) {
      CAPTURE(s.name());
      const construct::Construction c = construct::construct_hexes(s, construct::Templates::fitted);
      CHECK(c.fitting_rounds == 2);  // the bare assembly fails there; one round of pillows mends it
      CHECK(c.pillowed_cells > 0);
      CHECK(25 * c.pillowed_cells < s.quad_count());  // under 4% of the cells
      CHECK(certified_construction(s, construct::Templates::fitted) == c.hexes.size());
    }
  }
}
