// G-map operations: a random sequence of dart creation, polygon building,
// sew and unsew (only when is_sewable / is_unsewable say so) on a 2- or
// 3-G-map keeps every G-map rule, does what it says, and keeps orbits, cell
// counts, orientability and the dual consistent.  Then pillowing of a random
// shrink set in a small hex grid: when pillow_problem() finds none, the
// result has one more hex per dS quad, the same boundary, a valid 3-G-map and
// passes the certificate.  Then sheet inflation of a random cut of a hex
// grid (the parity of membership in a few random boxes, which may reach past
// the grid so that the surface runs along boundary quads): when the cut
// passes the local rules and inflates, the result has the old hexes on copies
// of their vertices plus one hex per quad of the surface, per crossing edge
// and per triple point, and passes the certificate.  Then layers on hex
// complexes: a random pillow of hexes, pillow around a face or surface of
// faces put into a grid keeps the 3-G-map valid and the complex a ball, and
// collapsing the new sheet gives the complex back up to isomorphism.  Last,
// column surgery: a column of a pillowed grid collapsed along a diagonal and
// opened again along its ladder gives the complex back.
#include "fuzz_support.hpp"

#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/complex_columns.hpp"
#include "hexcomb/volume/complex_sheets.hpp"
#include "hexcomb/volume/face_surfaces.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <set>
#include <vector>

using namespace hexcomb;

namespace {

constexpr std::size_t max_darts = 192;

template <int D>
void check_invariants(const Gmap<D>& g) {
  const Gmap_validity v = g.validity();
  if (!v.ok()) fuzz::fail("G-map rule broken: " + v.message());
  // Orbit labels agree with orbit() and with the cell counts.
  for (int i = 0; i <= D; ++i) {
    const auto [labels, count] = g.orbit_labels(cell_alphas<D>(i));
    fuzz::require(count == g.number_of_cells(i), "orbit_labels count differs from number_of_cells");
    for (Dart d : g.darts()) {
      fuzz::require(labels[d] < count, "orbit label out of range");
      for (Dart e : g.cell(d, i)) fuzz::require(labels[e] == labels[d], "a cell holds darts of two labels");
    }
  }
  // The dual swaps i-cells and (D-i)-cells and is an involution.
  const Gmap<D> dual = g.dual();
  fuzz::require(dual.is_valid(), "the dual breaks a G-map rule");
  for (int i = 0; i <= D; ++i)
    fuzz::require(dual.number_of_cells(i) == g.number_of_cells(D - i), "the dual does not swap cell counts");
  const Gmap<D> back = dual.dual();
  for (Dart d : g.darts())
    for (int i = 0; i <= D; ++i) fuzz::require(back.alpha(d, i) == g.alpha(d, i), "dual(dual(g)) != g");
  fuzz::require(dual.is_orientable() == g.is_orientable(), "orientability differs in the dual");
}

template <int D>
void run_gmap(FuzzedDataProvider& in) {
  Gmap<D> g;
  const auto pick = [&]() {
    return Dart(in.ConsumeIntegralInRange<std::uint32_t>(0, static_cast<std::uint32_t>(g.number_of_darts() - 1)));
  };
  for (int step = 0; step < 48 && in.remaining_bytes() > 0; ++step) {
    switch (in.ConsumeIntegralInRange<int>(0, 4)) {
      case 0: {  // free darts
        const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(1, 8);
        if (g.number_of_darts() + n <= max_darts) g.create_darts(n);
        break;
      }
      case 1: {  // a polygon: 2n darts closed by alpha_0 and alpha_1, built with sew
        const std::uint32_t n = in.ConsumeIntegralInRange<std::uint32_t>(1, 6);
        if (g.number_of_darts() + 2 * n > max_darts) break;
        const Dart first = g.create_darts(2 * n);
        const auto at = [&](std::uint32_t k) { return Dart(first.index() + k); };
        for (std::uint32_t k = 0; k < n; ++k) g.sew(at(2 * k), at(2 * k + 1), 0);
        for (std::uint32_t k = 0; k < n; ++k) g.sew(at(2 * k + 1), at((2 * k + 2) % (2 * n)), 1);
        break;
      }
      case 2: {  // sew, when allowed
        if (g.number_of_darts() == 0) break;
        const Dart a = pick(), b = pick();
        const int i = in.ConsumeIntegralInRange<int>(0, D);
        if (!g.is_sewable(a, b, i)) break;
        const auto orbit_a = g.orbit(a, sewing_alphas<D>(i));
        g.sew(a, b, i);
        fuzz::require(g.alpha(a, i) == b, "sew did not link the two darts");
        for (Dart e : orbit_a) fuzz::require(!g.is_free(e, i), "sew left a dart of the orbit free");
        break;
      }
      case 3: {  // unsew, when allowed
        if (g.number_of_darts() == 0) break;
        const Dart a = pick();
        const int i = in.ConsumeIntegralInRange<int>(0, D);
        if (!g.is_unsewable(a, i)) break;
        const auto orbit_a = g.orbit(a, sewing_alphas<D>(i));
        g.unsew(a, i);
        for (Dart e : orbit_a) fuzz::require(g.is_free(e, i), "unsew left a dart of the orbit linked");
        break;
      }
      default: {  // marks survive orbit traversals and are cleared by their owner
        if (g.number_of_darts() == 0) break;
        const Mark m = g.get_new_mark();
        const Dart a = pick();
        const auto cell = g.cell(a, in.ConsumeIntegralInRange<int>(0, D));
        for (Dart e : cell) g.mark(e, m);
        const auto again = g.cell(a, 0);  // uses a scratch mark while m is held
        (void)again;
        for (Dart e : cell) fuzz::require(g.is_marked(e, m), "a traversal cleared the caller's mark");
        for (Dart e : cell) g.unmark(e, m);
        g.free_mark(m);
        break;
      }
    }
    check_invariants(g);
  }
}

std::set<Quad> boundary_set(const Hex_mesh& mesh) {
  std::set<Quad> quads;
  for (Quad q : mesh.boundary().quads) {
    std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
    quads.insert(q);
  }
  return quads;
}

void run_pillow(FuzzedDataProvider& in) {
  const auto nx = in.ConsumeIntegralInRange<std::size_t>(1, 3), ny = in.ConsumeIntegralInRange<std::size_t>(1, 3),
             nz = in.ConsumeIntegralInRange<std::size_t>(1, 2);
  Hex_mesh mesh = hex_grid(nx, ny, nz);
  const auto before = boundary_set(mesh);
  for (int round = 0; round < 2 && in.remaining_bytes() > 0; ++round) {
    std::vector<Hex_index> shrink;
    for (Hex_index h : mesh.hex_indices())
      if (in.ConsumeBool()) shrink.push_back(h);
    if (!is_pillowable(mesh, shrink)) continue;
    const std::size_t layer = shrink_boundary(mesh, shrink).size();
    Hex_mesh next = pillow(mesh, shrink);
    fuzz::require(next.hex_count() == mesh.hex_count() + layer, "pillow did not add one hex per dS quad");
    fuzz::require(next.map().is_valid(), "the pillowed 3-G-map breaks a G-map rule");
    fuzz::require(boundary_set(next) == before, "pillow changed the boundary");
    const Certificate c = certify(next);
    if (!c.valid()) fuzz::fail("pillowing a valid mesh gave an invalid one: " + c.violations.front().detail);
    mesh = std::move(next);
  }
}

void run_inflation(FuzzedDataProvider& in) {
  const std::array<long, 3> n{in.ConsumeIntegralInRange<long>(1, 4), in.ConsumeIntegralInRange<long>(1, 4),
                              in.ConsumeIntegralInRange<long>(1, 3)};
  const Hex_mesh mesh = hex_grid(static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[1]), static_cast<std::size_t>(n[2]));
  // Boxes [lo, hi) in cell coordinates, from -1 (outside) to n + 1.
  std::vector<std::array<long, 6>> boxes(in.ConsumeIntegralInRange<std::size_t>(1, 4));
  for (auto& b : boxes)
    for (std::size_t a = 0; a < 3; ++a) {
      long lo = in.ConsumeIntegralInRange<long>(-1, n[a]), hi = in.ConsumeIntegralInRange<long>(-1, n[a] + 1);
      if (hi < lo) std::swap(lo, hi);
      b[2 * a] = lo;
      b[2 * a + 1] = hi;
    }
  const auto parity = [&](std::array<long, 3> c) {
    int p = 0;
    for (const auto& b : boxes)
      p ^= b[0] <= c[0] && c[0] < b[1] && b[2] <= c[1] && c[1] < b[3] && b[4] <= c[2] && c[2] < b[5];
    return static_cast<std::int8_t>(p);
  };
  // hex_grid numbers cells with x fastest; a hex's cell is its corner 0.
  const auto cell = [&](Hex_index hex) {
    const auto h = static_cast<long>(hex.index());
    return std::array<long, 3>{h % n[0], h / n[0] % n[1], h / (n[0] * n[1])};
  };
  const Sheet_cut cut(mesh);
  std::vector<std::int8_t> side;
  for (Hex_index h : mesh.hex_indices()) side.push_back(parity(cell(h)));
  if (in.ConsumeBool()) {
    // The outside of each boundary quad: the cell across it.
    for (std::size_t b = 0; b < cut.boundary_face_count(); ++b) {
      const auto [h, f] = cut.boundary_face(b);
      std::array<long, 3> c = cell(h);
      static constexpr std::array<std::array<long, 3>, 6> step{{{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}}};
      for (std::size_t a = 0; a < 3; ++a) c[a] += step[static_cast<std::size_t>(f)][a];
      side.push_back(parity(c));
    }
  }
  const Sheet_inflation r = inflate_sheet(cut, side);
  if (!r.sheet) {
    fuzz::require(!r.reason.empty(), "a cut that does not inflate gives no reason");
    return;
  }
  const Inflated_sheet& s = *r.sheet;
  fuzz::require(s.hexes.size() == mesh.hex_count() + s.sheet_hexes + s.column_hexes + s.triple_hexes,
                "inflation added hexes it does not count");
  for (Hex_index h : mesh.hex_indices())
    for (std::size_t k = 0; k < 8; ++k)
      fuzz::require(s.original[s.hexes[h.index()][k]] == mesh.hexes()[h][k],
                    "an old hex is not on copies of its vertices");
  const Certificate c = certify(Hex_mesh::from_hexes(s.hexes, s.vertex_count));
  if (!c.valid()) fuzz::fail("inflating a locally valid cut of a grid gave an invalid mesh: " + c.violations.front().detail);
}

void run_complex_layers(FuzzedDataProvider& in) {
  Hex_complex k(hex_grid(in.ConsumeIntegralInRange<std::size_t>(1, 3), in.ConsumeIntegralInRange<std::size_t>(1, 3),
                         in.ConsumeIntegralInRange<std::size_t>(1, 2)));
  constexpr int vertical = reference_hex::first_dart_in_direction[2];  // across a new layer
  for (int round = 0; round < 3 && in.remaining_bytes() > 0; ++round) {
    Layer_insertion step;
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
      case 0: {
        std::vector<Hex_index> set;
        for (Hex_index h : k.hex_indices())
          if (in.ConsumeBool()) set.push_back(h);
        step = pillow_hexes(k, set);
        break;
      }
      case 1: {
        const Hex_complex::Cells faces = k.faces();
        step = insert_layer(k, std::vector<Dart>{faces.dart[in.ConsumeIntegralInRange<std::size_t>(0, faces.size() - 1)]},
                            Layer::pillow);
        break;
      }
      default: {
        // The n-th surface of faces with at most a few faces ending on the
        // boundary anywhere it likes: every boundary edge is a border.
        Face_surface_rules rules;
        rules.max_faces = in.ConsumeIntegralInRange<std::size_t>(1, 6);
        const Hex_complex::Cells edges = k.edges(), faces = k.faces();
        for (std::uint32_t e = 0; e < edges.size(); ++e)
          if (edges.on_boundary[e] && in.ConsumeIntegralInRange<int>(0, 3) == 0) rules.border.push_back(e);
        const std::size_t wanted = in.ConsumeIntegralInRange<std::size_t>(0, 20);
        std::vector<Dart> chosen;
        std::size_t seen = 0;
        for_each_face_surface(k, rules, [&](std::span<const std::uint32_t> fs) {
          if (seen++ < wanted) return true;
          for (std::uint32_t f : fs) chosen.push_back(faces.dart[f]);
          return false;
        });
        if (chosen.empty()) return;
        step = insert_layer(k, chosen);
        if (!step.complex) fuzz::fail("a surface the enumerator gave does not go in: " + step.reason);
        break;
      }
    }
    if (!step.complex) {
      fuzz::require(!step.reason.empty(), "a refused layer gives no reason");
      continue;
    }
    const Hex_complex& next = *step.complex;
    fuzz::require(next.map().is_valid(), "a layer broke a G-map rule");
    fuzz::require(next.euler_characteristic() == 1, "a layer changed the Euler characteristic of the ball");
    fuzz::require(next.hex_count() == k.hex_count() + step.new_hexes.size(), "a layer added hexes it does not list");
    // The new hexes may form several sheets (a set's boundary with several
    // components); collapsing them all, the newest first (collapse keeps the
    // order of the hexes it keeps, the old ones first), must give k back.
    Hex_complex back = next;
    while (back.hex_count() > k.hex_count()) {
      const Sheet_analysis sa = sheets(back.map());
      const auto smaller =
          collapse_sheet(back, sa, sa.sheet_of_dart[Hex_complex::dart(hex_at(back.hex_count() - 1), vertical)]);
      fuzz::require(smaller.has_value(), "a new sheet does not collapse");
      fuzz::require(smaller->hex_count() >= k.hex_count(), "collapsing a new sheet removed old hexes");
      back = *smaller;
    }
    fuzz::require(isomorphic(back, k), "collapsing the new sheets does not give the complex back");
    k = next;
  }
}

// A column of a pillowed grid, from a boundary dart anywhere, collapsed along
// its diagonal and put back along the ladder the collapse gives: the complex
// must come back.  Any column will do (a grid's are straight), the pillows
// bend them.
void run_complex_columns(FuzzedDataProvider& in) {
  Hex_complex k(hex_grid(in.ConsumeIntegralInRange<std::size_t>(1, 3), in.ConsumeIntegralInRange<std::size_t>(1, 3),
                         in.ConsumeIntegralInRange<std::size_t>(1, 2)));
  for (int round = in.ConsumeIntegralInRange<int>(0, 2); round > 0; --round) {
    std::vector<Hex_index> set;
    for (Hex_index h : k.hex_indices())
      if (in.ConsumeBool()) set.push_back(h);
    Layer_insertion p = pillow_hexes(k, set);
    if (p.complex) k = std::move(*p.complex);
  }
  std::vector<Dart> free_darts;
  for (Dart d : k.map().darts())
    if (k.map().is_free(d, 3)) free_darts.push_back(d);
  const Dart start = free_darts[in.ConsumeIntegralInRange<std::size_t>(0, free_darts.size() - 1)];
  const auto collapsed = collapse_column(k, start);
  if (!collapsed) return;
  fuzz::require(collapsed->complex.map().is_valid(), "a column collapse broke a G-map rule");
  fuzz::require(collapsed->complex.hex_count() + collapsed->ladder.length() == k.hex_count(),
                "a column collapse removed other hexes than its column");
  const auto back = insert_column(collapsed->complex, collapsed->ladder);
  fuzz::require(back.has_value(), "a collapsed column's ladder is refused");
  fuzz::require(back->map().is_valid(), "a column insertion broke a G-map rule");
  fuzz::require(isomorphic(*back, k), "putting a collapsed column back does not give the complex back");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0: run_gmap<2>(in); break;
    case 1: run_gmap<3>(in); break;
    case 2: run_pillow(in); break;
    case 3: run_inflation(in); break;
    case 4: run_complex_layers(in); break;
    default: run_complex_columns(in); break;
  }
  return 0;
}
