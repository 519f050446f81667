// The kernel: the G-map axioms, sewing whole orbits, orbits and cells, duals,
// and the union-find the layers above share.
#include "corpus_path.hpp"
#include "handle_checks.hpp"

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/kernel/union_find.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <type_traits>

using namespace hexcomb;

namespace {

// A combinatorial square as a 2-G-map: 8 darts, alpha_0 along sides, alpha_1 at corners.
Dart make_square(Gmap<2>& g) {
  const Dart first = g.create_darts(8);
  const auto at = [&](std::uint32_t k) { return Dart(first.index() + k); };
  for (std::uint32_t i = 0; i < 4; ++i) {
    g.link_alpha(at(2 * i), at(2 * i + 1), 0);
    g.link_alpha(at(2 * i + 1), at((2 * i + 2) % 8), 1);
  }
  return first;
}

// A combinatorial cube as a 3-G-map: 6 squares sewn along alpha_2 (48 darts).
Gmap<3> make_cube() {
  // Faces by corner ids, outward; each face's dart 2i is at corner i on side i.
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  Gmap<3> g;
  g.create_darts(48);
  for (std::uint32_t f = 0; f < 6; ++f)
    for (std::uint32_t i = 0; i < 4; ++i) {
      g.link_alpha(Dart(8 * f + 2 * i), Dart(8 * f + 2 * i + 1), 0);
      g.link_alpha(Dart(8 * f + 2 * i + 1), Dart(8 * f + (2 * i + 2) % 8), 1);
    }
  auto corner = [&](Dart d) { return faces[d.index() / 8][((d.index() % 8) + 1) / 2 % 4]; };
  auto other = [&](Dart d) { return corner(g.alpha(d, 0)); };
  for (Dart d : g.darts())
    for (Dart e : g.darts())
      if (d < e && d.index() / 8 != e.index() / 8 && corner(d) == corner(e) && other(d) == other(e) && g.is_free(d, 2))
        g.link_alpha(d, e, 2);
  return g;
}

}  // namespace

TEST_CASE("a single dart is valid and free in every dimension") {
  Gmap<3> g;
  const Dart d = g.create_dart();
  CHECK(g.is_valid());
  for (int i = 0; i <= 3; ++i) CHECK(g.is_free(d, i));
  CHECK(g.number_of_cells(0) == 1);
}

TEST_CASE("memory: at most 4 bytes per alpha per dart, plus one mark word") {
  CHECK(Gmap<2>::bytes_per_dart() == 3 * 4 + 4);
  CHECK(Gmap<3>::bytes_per_dart() == 4 * 4 + 4);
}

TEST_CASE("a square: 4 vertices, 4 edges, 1 face, orientable") {
  Gmap<2> g;
  make_square(g);
  CHECK(g.is_valid());
  CHECK(g.number_of_cells(0) == 4);
  CHECK(g.number_of_cells(1) == 4);
  CHECK(g.number_of_cells(2) == 1);
  CHECK(g.is_orientable());
}

TEST_CASE("a combinatorial cube: V=8 E=12 F=6 C=1, 48 darts, closed and orientable") {
  const Gmap<3> g = make_cube();
  REQUIRE(g.is_valid());
  CHECK(g.number_of_darts() == 48);
  CHECK(g.number_of_cells(0) == 8);
  CHECK(g.number_of_cells(1) == 12);
  CHECK(g.number_of_cells(2) == 6);
  CHECK(g.number_of_cells(3) == 1);
  CHECK(g.is_orientable());
  for (Dart d : g.darts()) CHECK(!g.is_free(d, 2));
}

TEST_CASE("dual swaps i-cells and (D-i)-cells dart for dart") {
  const Gmap<3> g = make_cube();
  const Gmap<3> h = g.dual();
  CHECK(h.is_valid());
  for (int i = 0; i <= 3; ++i) CHECK(h.number_of_cells(i) == g.number_of_cells(3 - i));
  for (Dart d : g.darts())
    for (int i = 0; i <= 3; ++i) CHECK(h.alpha(d, i) == g.alpha(d, 3 - i));
}

TEST_CASE("sew<3> glues two cubes along a whole face orbit and unsew undoes it") {
  Gmap<3> g = make_cube();
  // Second cube: copy the first one's involutions shifted by 48.
  const Gmap<3> c = make_cube();
  g.create_darts(48);
  const auto in_b = [](Dart d) { return Dart(48 + d.index()); };
  for (Dart d : c.darts())
    for (int i = 0; i <= 2; ++i)
      if (!c.is_free(d, i) && d < c.alpha(d, i)) g.link_alpha(in_b(d), in_b(c.alpha(d, i)), i);
  REQUIRE(g.is_valid());
  // Face 1 (top, darts 8..15) of cube A onto face 0 (bottom, darts 48..55) of
  // cube B: corners 4,5,6,7 of A meet 0,3,2,1 of B, so dart 8 (corner 4, side
  // 4-5) matches dart 48+1... choose the dart of B at corner 0 on side 0-1:
  // that is dart 48+7 (corner 0 on side 3 = 1-0 reversed).  Match by the
  // same alpha_0/alpha_1 words: dart 8 <-> dart 48+7 reverses orientation.
  CHECK(g.is_sewable(Dart(8), Dart(48 + 7), 3));
  CHECK_FALSE(g.is_sewable(Dart(8), Dart(8), 3));
  g.sew(Dart(8), Dart(48 + 7), 3);
  CHECK(g.is_valid());
  CHECK(g.number_of_cells(3) == 2);
  CHECK(g.number_of_cells(2) == 11);
  CHECK(g.number_of_cells(0) == 12);
  CHECK(g.number_of_cells(1) == 20);
  CHECK(g.number_of_connected_components() == 1);
  CHECK_FALSE(g.is_sewable(Dart(9), Dart(48 + 6), 3));  // already 3-sewn
  g.unsew(Dart(8), 3);
  CHECK(g.is_valid());
  CHECK(g.number_of_connected_components() == 2);
  CHECK(g.number_of_cells(2) == 12);
}

TEST_CASE("validity names the broken rule and the dart") {
  SUBCASE("alpha_2 not an involution") {
    Gmap<2> g;
    make_square(g);
    make_square(g);
    // One-sided link: alpha_2(0) = 8 but alpha_2(8) stays 8.
    Gmap<2> h = g;
    h.link_alpha(Dart(0), Dart(8), 2);
    h.link_alpha(Dart(8), Dart(9), 2);  // now alpha_2(0) = 8, alpha_2(8) = 9
    const Gmap_validity v = h.validity();
    CHECK(v.rule == Gmap_rule::involution);
    CHECK(v.i == 2);
    CHECK(v.dart == Dart(0));
    CHECK(v.message().find("alpha_2 is not an involution at dart 0") != std::string::npos);
  }
  SUBCASE("alpha_0 alpha_2 not an involution") {
    Gmap<2> g;
    make_square(g);
    make_square(g);
    // Glue dart 0 to dart 9 but not their alpha_0 partners.
    g.link_alpha(Dart(0), Dart(9), 2);
    const Gmap_validity v = g.validity();
    CHECK(v.rule == Gmap_rule::commutation);
    CHECK(v.i == 0);
    CHECK(v.j == 2);
    CHECK(v.dart == Dart(0));
  }
  SUBCASE("a correct sew is valid") {
    Gmap<2> g;
    make_square(g);
    make_square(g);
    CHECK(g.is_sewable(Dart(0), Dart(9), 2));
    g.sew(Dart(0), Dart(9), 2);
    CHECK(g.is_valid());
    CHECK(g.alpha(Dart(1), 2) == Dart(8));
  }
}

TEST_CASE("orbits and cells") {
  const Gmap<3> g = make_cube();
  CHECK(g.cell(Dart(0), 3).size() == 48);  // the volume
  CHECK(g.cell(Dart(0), 2).size() == 8);   // a face of a closed cube, alpha_3 free
  CHECK(g.cell(Dart(0), 1).size() == 4);   // an edge: 2 faces x 2 ends
  CHECK(g.cell(Dart(0), 0).size() == 6);   // a corner: 3 faces x 2 edges
  const auto [labels, n] = g.orbit_labels(cell_alphas<3>(0));
  CHECK(n == 8);
  CHECK(labels.size() == 48);
}

TEST_CASE("darts_of_orbit is lazy and breadth-first; one_dart_per_cell gives each cell's smallest dart") {
  const Gmap<3> g = make_cube();
  // The same darts in the same order as orbit(), which collects the range.
  std::vector<Dart> lazy;
  for (Dart d : g.darts_of_orbit(Dart(5), cell_alphas<3>(2))) lazy.push_back(d);
  CHECK(lazy == g.orbit(Dart(5), cell_alphas<3>(2)));
  CHECK(lazy.front() == Dart(5));
  CHECK(lazy.size() == 8);
  {
    // Stopping early, while an orbit walk of the caller holds its own mark.
    auto outer = g.darts_of_orbit(Dart(0), all_alphas<3>());
    std::size_t seen = 0;
    for (Dart d : outer) {
      CHECK(g.orbit(d, cell_alphas<3>(0)).size() == 6);
      if (++seen == 3) break;
    }
  }
  // Every scratch mark was released: all 32 can still be reserved.
  Gmap<3> h = make_cube();
  std::vector<Mark> marks;
  for (int k = 0; k < Gmap<3>::max_marks; ++k) marks.push_back(h.get_new_mark());
  CHECK_THROWS_AS(h.get_new_mark(), std::runtime_error);
  for (Mark m : marks) h.free_mark(m);

  std::vector<Dart> corners;
  for (Dart d : g.one_dart_per_cell(0)) corners.push_back(d);
  REQUIRE(corners.size() == 8);
  const auto [label, n] = g.orbit_labels(cell_alphas<3>(0));
  for (std::size_t k = 0; k < corners.size(); ++k) {
    CHECK(label[corners[k]] == k);  // labels number the cells in order of their smallest dart
    for (Dart e : g.cell(corners[k], 0)) CHECK(e >= corners[k]);
  }
  CHECK(g.number_of_cells(1) == 12);
}

TEST_CASE("marks are reserved, used and freed") {
  // A mark is a handle of its own: no dart or int converts to one silently.
  static_assert(!std::is_convertible_v<int, Mark> && !std::is_convertible_v<Dart, Mark>);
  Gmap<2> g;
  make_square(g);
  const Mark m = g.get_new_mark();
  CHECK(m == Mark(0));  // the caller's marks count up from 0; scratch marks come from the top
  CHECK(g.get_new_mark() == Mark(1));
  g.free_mark(Mark(1));
  g.mark(Dart(3), m);
  CHECK(g.is_marked(Dart(3), m));
  CHECK_FALSE(g.is_marked(Dart(2), m));
  // Orbit traversal uses scratch marks of its own and leaves ours alone.
  CHECK(g.orbit(Dart(0), all_alphas<2>()).size() == 8);
  CHECK(g.is_marked(Dart(3), m));
  g.unmark(Dart(3), m);
  g.free_mark(m);
}

TEST_CASE("a dart is a handle of its own: made from its index, read back by index(), 4 bytes") {
  // No integer converts to a dart silently, nor a dart to an integer; per-dart
  // data takes darts; as cheap as the index it replaced.
  static_assert(test::is_own_handle<Dart, Dart_map<int>>);
  static_assert(!std::is_convertible_v<Mark, Dart> && !std::is_convertible_v<Dart, Mark>);

  CHECK(Dart(7).index() == 7);
  CHECK(Dart{} == Dart(0));
  CHECK(Dart(3) < Dart(5));
  CHECK(null_dart != Dart(0));
  CHECK(std::hash<Dart>{}(Dart(9)) == std::hash<std::uint32_t>{}(9));
  Gmap<2> g;
  make_square(g);
  std::vector<Dart> all;
  for (Dart d : g.darts()) all.push_back(d);
  CHECK(all.size() == 8);
  CHECK(all.front() == Dart(0));
  CHECK(all.back() == Dart(7));
  CHECK(g.is_dart(Dart(7)));
  CHECK_FALSE(g.is_dart(Dart(8)));
  Dart_map<int> value(g.number_of_darts(), -1);
  value[Dart(2)] = 2;
  CHECK(value[Dart(2)] == 2);
  CHECK(value[Dart(3)] == -1);
}

TEST_CASE("a Moebius strip of one square is non-orientable") {
  Gmap<2> g;
  make_square(g);
  // Glue side 0 (darts 0,1) to side 2 (darts 4,5) with a twist: 0<->4, 1<->5.
  g.link_alpha(Dart(0), Dart(4), 2);
  g.link_alpha(Dart(1), Dart(5), 2);
  CHECK(g.is_valid());
  CHECK_FALSE(g.is_orientable());
}

TEST_CASE("union-find: the smallest index represents its class, whatever the order of the unions") {
  Union_find u(6);
  CHECK(u.count() == 6);
  CHECK(u.unite(5, 3));
  CHECK(u.unite(3, 4));
  CHECK_FALSE(u.unite(4, 5));  // already one class
  CHECK(u.unite(4, 1));
  CHECK(u.count() == 3);  // {1, 3, 4, 5}, {0}, {2}
  for (std::uint32_t x : {1u, 3u, 4u, 5u}) CHECK(u.find(x) == 1);
  CHECK(u.find(0) == 0);
  CHECK(u.find(2) == 2);
  u.reset(2);
  CHECK(u.size() == 2);
  CHECK(u.count() == 2);
  CHECK(u.find(1) == 1);
  // Over typed elements the classes are the same, and a class is named by
  // its smallest element.
  struct Element_tag;
  using Element = Handle<Element_tag>;
  Union_find_of<Element> typed(6);
  CHECK(typed.unite(Element(5), Element(3)));
  CHECK(typed.unite(Element(3), Element(4)));
  CHECK_FALSE(typed.unite(Element(4), Element(5)));
  CHECK(typed.find(Element(5)) == Element(3));
  CHECK(typed.count() == 4);
}

TEST_CASE("free_mark of a mark that is not reserved throws, in every build") {
  Gmap<2> g;
  make_square(g);
  const Mark m = g.get_new_mark();
  g.free_mark(m);
  CHECK_THROWS_AS(g.free_mark(m), std::logic_error);  // freed twice
  CHECK_THROWS_AS(g.free_mark(Mark(5)), std::logic_error);  // never handed out
  CHECK_THROWS_AS(g.free_mark(Mark(-1)), std::logic_error);
  CHECK_THROWS_AS(g.free_mark(Mark(Gmap<2>::max_marks)), std::logic_error);
  CHECK(g.get_new_mark() == m);  // the failed frees changed nothing
}

TEST_CASE("the kernel's assertions catch a dart, an involution or a mark out of range (debug and sanitized builds)") {
  if constexpr (!assertions_enabled) {
    MESSAGE("HEXCOMB_ASSERT is compiled out of this build (NDEBUG without HEXCOMB_SANITIZE)");
  } else {
    Gmap<2> g;
    make_square(g);
    CHECK_THROWS_AS(g.alpha(Dart(8), 0), std::logic_error);  // 8 darts: 0..7
    CHECK_THROWS_AS(g.alpha(Dart(0), 3), std::logic_error);  // a 2-G-map has alpha_0..alpha_2
    CHECK_THROWS_AS(g.alpha(Dart(0), -1), std::logic_error);
    CHECK_THROWS_AS(g.link_alpha(Dart(0), Dart(8), 2), std::logic_error);
    CHECK_THROWS_AS(g.darts_of_orbit(Dart(8), all_alphas<2>()), std::logic_error);
    CHECK_THROWS_AS(g.mark(Dart(0), Mark(3)), std::logic_error);  // mark 3 was never reserved
    const Mark m = g.get_new_mark();
    g.mark(Dart(0), m);
    CHECK_THROWS_AS(g.is_marked(Dart(9), m), std::logic_error);
    g.unmark(Dart(0), m);
    g.free_mark(m);
    CHECK_THROWS_AS(g.is_marked(Dart(0), m), std::logic_error);  // used after it was freed
    CHECK(g.is_valid());                                   // the failed calls changed nothing
  }
}

TEST_CASE("orbit_labels and two_colouring take any step, such as a word in the alphas") {
  // Six darts and the step d -> d + 2 (mod 6): two orbits, the even and the odd darts.
  const auto plus_two = [](Dart d, auto&& emit) { emit(Dart((d.index() + 2) % 6)); };
  const auto [label, count] = orbit_labels(6, plus_two);
  CHECK(count == 2);
  CHECK(std::vector<std::uint32_t>(label.begin(), label.end()) == std::vector<std::uint32_t>{0, 1, 0, 1, 0, 1});
  // A cycle whose every step flips the colour: even length colours, odd length conflicts.
  for (std::uint32_t n : {4u, 5u}) {
    std::size_t conflicts = 0;
    const auto colour = two_colouring(
        n, [&](Dart d, auto&& emit) { emit(Dart((d.index() + 1) % n), true); }, [&](Dart) { ++conflicts; });
    CHECK((conflicts == 0) == (n % 2 == 0));
    CHECK(colour[Dart(0)] == 0);
    CHECK(colour[Dart(1)] == 1);
  }
  // The cube's sheets: edges glued by alpha_0, alpha_2, alpha_3 and the opposite-edge step alpha_1 alpha_0 alpha_1.
  const Gmap<3> g = make_cube();
  const auto sheets = orbit_labels(g.number_of_darts(), [&](Dart d, auto&& emit) {
    emit(g.alpha(d, 0));
    emit(g.alpha(d, 2));
    emit(g.alpha(d, 3));
    emit(g.alpha(d, 1, 0, 1));
  });
  CHECK(sheets.second == 3);  // one sheet per direction
}
