// Long sweep: the paper's claim (an interior surface bounded by one chord
// with two self-intersecting points joined by one self-intersection curve is
// orientable iff the points have identical type) on the sheets of meshes made
// by inflating cuts of hex grids, all of them (3x3x2) or sampled (3x3x3,
// 4x3x3, 4x4x3).  The claim fails on some sheets of larger genus; what holds
// on every sheet in scope is the parity relation of
// Sheet_claim_case::parity_agrees (identical type iff the Euler
// characteristic plus the triple points is odd).  Every cut that passes the
// local rules and inflates gives a certified mesh.
#include <doctest/doctest.h>

#include "hexcomb/strategy/arrangement_claim.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <random>

using namespace hexcomb;

namespace {

struct Tally {
  std::size_t cuts = 0, certified = 0, sheets = 0, in_scope = 0, identical = 0, distinct = 0;
  std::size_t claim_fails = 0, parity_fails = 0;
  std::map<std::string, std::size_t> kinds;  // type, Euler characteristic, triple points, orientability
  std::string first_claim_failure;

  void add(const Sheet_cut& cut, std::span<const std::int8_t> side) {
    const Sheet_inflation r = inflate_sheet(cut, side);
    if (!r.sheet || r.sheet->sheet_hexes == 0) return;
    ++cuts;
    const Hex_mesh m = Hex_mesh::from_hexes(r.sheet->hexes, r.sheet->vertex_count);
    if (!certify(m, nullptr, 1).valid()) return;
    ++certified;
    const Sheet_claim_report report = check_sheet_claim(m);
    sheets += report.sheets;
    for (const Sheet_claim_case& c : report.cases) {
      ++in_scope;
      (c.type == Point_type::identical ? identical : distinct)++;
      if (!c.agrees()) {
        ++claim_fails;
        if (first_claim_failure.empty())
          for (std::int8_t s : side) first_claim_failure += static_cast<char>('0' + s);
      }
      if (!c.parity_agrees()) ++parity_fails;
      ++kinds[fmt::format("{} chi {} triple points {} {}", to_string(c.type), c.euler_characteristic, c.triple_points,
                          c.orientable ? "orientable" : "non-orientable")];
    }
  }

  void report(const std::string& what) const {
    MESSAGE(fmt::format("{}: {} cuts inflated, {} certified, {} sheets, {} in scope ({} identical, {} distinct), "
                        "claim fails on {}, parity on {}",
                        what, cuts, certified, sheets, in_scope, identical, distinct, claim_fails, parity_fails));
    for (const auto& [kind, count] : kinds) MESSAGE(fmt::format("  {} x {}", count, kind));
    if (!first_claim_failure.empty()) MESSAGE("  first claim failure, sides: " << first_claim_failure);
  }
};

// Depth-first over the hexes' sides with the local rules checked as soon as
// all hexes around an edge or vertex have one, the first side of each hex
// picked at random; `per_restart` complete cuts or `budget` nodes per seed.
void sample_cuts(const Hex_mesh& grid, unsigned seeds, std::size_t per_restart, Tally& tally) {
  const Sheet_cut cut(grid);
  std::vector<std::int8_t> side;
  std::vector<std::uint32_t> edge_left;
  Vertex_map<std::uint32_t> vertex_left;
  std::mt19937 rng;
  std::size_t found = 0;
  long budget = 0;
  const std::function<bool(std::size_t)> descend = [&](std::size_t i) -> bool {
    if (--budget < 0) return true;
    if (i == grid.hex_count()) {
      tally.add(cut, side);
      return ++found >= per_restart;
    }
    const int first = static_cast<int>(rng() & 1u);
    const Hex_index h = hex_at(i);
    for (int c = 0; c < 2; ++c) {
      side[i] = static_cast<std::int8_t>((first + c) & 1);
      bool ok = true;
      for (std::uint32_t e : cut.edges_of(h))
        if (--edge_left[e] == 0 && ok && cut.edge_problem(e, side)) ok = false;
      for (Vertex_id v : grid.hexes()[h])
        if (--vertex_left[v] == 0 && ok && cut.vertex_problem(v, side)) ok = false;
      const bool stop = ok && descend(i + 1);
      for (std::uint32_t e : cut.edges_of(h)) ++edge_left[e];
      for (Vertex_id v : grid.hexes()[h]) ++vertex_left[v];
      side[i] = -1;
      if (stop) return true;
    }
    return false;
  };
  for (unsigned seed = 0; seed < seeds; ++seed) {
    rng.seed(seed);
    side.assign(grid.hex_count(), -1);
    edge_left.resize(cut.edge_count());
    for (std::size_t e = 0; e < cut.edge_count(); ++e) edge_left[e] = static_cast<std::uint32_t>(cut.ring(e).size());
    vertex_left.assign(grid.vertex_count(), 0);
    for (Vertex_id v : grid.vertices()) vertex_left[v] = static_cast<std::uint32_t>(cut.star(v).size());
    found = 0;
    budget = 100000;
    descend(0);
  }
}

}  // namespace

TEST_CASE("the claim and the parity relation on every cut of the 3x3x2 grid") {
  const Hex_mesh grid = hex_grid(3, 3, 2);
  const Sheet_cut cut(grid);
  Tally tally;
  // A cut and its complement are the same surface: the last hex stays on side 0.
  std::vector<std::int8_t> side(grid.hex_count());
  for (std::size_t mask = 0; mask < (std::size_t{1} << (grid.hex_count() - 1)); ++mask) {
    for (std::size_t h = 0; h < side.size(); ++h) side[h] = static_cast<std::int8_t>((mask >> h) & 1u);
    tally.add(cut, side);
  }
  tally.report("3x3x2, every cut");
  CHECK(tally.cuts == 25107);
  CHECK(tally.certified == tally.cuts);
  CHECK(tally.in_scope > 0);
  CHECK(tally.claim_fails == 0);
  CHECK(tally.parity_fails == 0);
}

TEST_CASE("the claim and the parity relation on sampled cuts of larger grids") {
  Tally total;
  for (auto [nx, ny, nz] : {std::array<std::size_t, 3>{3, 3, 3}, {4, 3, 3}, {4, 4, 3}}) {
    Tally tally;
    sample_cuts(hex_grid(nx, ny, nz), 60, 100, tally);
    tally.report(fmt::format("{}x{}x{}, sampled", nx, ny, nz));
    CHECK(tally.certified == tally.cuts);
    CHECK(tally.parity_fails == 0);
    total.claim_fails += tally.claim_fails;
    total.distinct += tally.distinct;
  }
  // Both directions of the claim are exercised, and it fails on some sheets.
  CHECK(total.distinct > 0);
  CHECK(total.claim_fails > 0);
}
