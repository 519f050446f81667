#include "hexcomb/strategy/column_composition.hpp"

#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/diagonal_collapse.hpp"
#include "hexcomb/surface/surface_problem.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/complex_columns.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>

namespace hexcomb {

namespace {

using Clock = std::chrono::steady_clock;

Quad sorted(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

// A pair of a chord's self-intersecting points to join by a column: the
// base points of its triple-circuits first (identical type first, the
// paper's orientable choice), then every other pair (identical type first).
struct Base_pair {
  Quad_index p{}, q{};
  Point_type type = Point_type::identical;
  bool triple_circuit = false;
};

std::vector<Base_pair> base_pairs(const Chord_report& report) {
  std::vector<Base_pair> out;
  for (const Triple_circuit& t : triple_circuits(report.circuits.curve)) out.push_back({t.p, t.q, t.type, true});
  const auto identical = [](const Base_pair& b) { return b.type == Point_type::identical; };
  std::stable_partition(out.begin(), out.end(), identical);
  const std::size_t triples = out.size();
  for (std::size_t i = 0; i < report.points.size(); ++i)
    for (std::size_t j = i + 1; j < report.points.size(); ++j) {
      const Quad_index p = report.points[i].quad, q = report.points[j].quad;
      if (std::none_of(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(triples), [&](const Base_pair& b) {
            return (b.p == p && b.q == q) || (b.p == q && b.q == p);
          }))
        out.push_back({p, q, point_type(report.points[i], report.points[j]), false});
    }
  std::stable_partition(out.begin() + static_cast<std::ptrdiff_t>(triples), out.end(), identical);
  return out;
}

// The smoothed surface S' and how its ids and quads stand for the input's.
struct Smoothing {
  Quad_surface surface;
  Vertex_map<Vertex_id> id;            // per input vertex, its id in S'
  Quad_map<Quad_index> kept;           // per quad of S', the input quad
  std::map<Quad, Quad_index> quad_of;  // sorted corners of a quad of S' -> its index

  // The input quad a boundary face of a mesh of S' stands for.
  std::optional<Quad_index> input_quad(const Hex_mesh& mesh, Dart d) const {
    const auto it = quad_of.find(sorted(mesh.face(Hex_mesh::hex_of(d), Hex_mesh::face_of(d))));
    if (it == quad_of.end()) return std::nullopt;
    return kept[it->second];
  }
};

std::optional<Smoothing> smooth(const Quad_surface& s, std::span<const Diagonal> diagonals) {
  const auto glued = collapse_diagonals(s, diagonals);
  if (!glued) return std::nullopt;
  Compact_collapse c = compact(*glued, s.vertex_count(), s.name() + " smoothed");
  std::optional<Quad_surface> smaller;
  try {
    smaller = Quad_surface::from_soup(c.soup);
  } catch (const Surface_error&) {
    return std::nullopt;
  }
  if (!hexability_problems(*smaller).empty()) return std::nullopt;
  Smoothing out{std::move(*smaller), Vertex_map<Vertex_id>(s.vertex_count()), Quad_map<Quad_index>(glued->kept), {}};
  for (Quad_index k : out.surface.quad_indices()) out.quad_of[sorted(out.surface.quads()[k])] = k;
  Vertex_map<Vertex_id> compact_of(s.vertex_count(), Vertex_id{0});
  for (Vertex_id k : c.original.keys()) compact_of[c.original[k]] = k;
  for (Vertex_id v : s.vertices()) out.id[v] = compact_of[glued->rep[v]];
  return out;
}

// The ends of the column's ladder in the complex of `mesh` (a mesh of the
// smoothed surface): at P's glued corner, the boundary darts on the rungs to
// P's other two corners that lie on quads around corner `a` of P in the
// input; at Q's glued corner, the boundary edges to Q's other two corners.
std::optional<Ladder_ends> column_ends(const Hex_mesh& mesh, const Hex_complex::Cells& edges, const Quad_surface& s,
                                       const Smoothing& sm, const Quad& p, int p_corner, Vertex_id a, const Quad& q,
                                       int q_corner) {
  const auto corner = [&](const Quad& x, int k) { return sm.id[x[static_cast<std::size_t>(k % 4)]]; };
  const Vertex_id pv = corner(p, p_corner), pb = corner(p, p_corner + 1), pd = corner(p, p_corner + 3);
  const Vertex_id qv = corner(q, q_corner), qb = corner(q, q_corner + 1), qd = corner(q, q_corner + 3);
  Ladder_ends ends;
  bool start[2] = {false, false};
  std::vector<std::uint32_t> end_rungs;
  const Gmap<3>& g = mesh.map();
  for (Dart d : g.darts()) {
    if (!g.is_free(d, 3)) continue;
    const Vertex_id u = mesh.vertex(d), v = mesh.vertex(g.alpha(d, 0));
    if (u == qv && (v == qb || v == qd) &&
        std::find(end_rungs.begin(), end_rungs.end(), edges.of_dart[d]) == end_rungs.end())
      end_rungs.push_back(edges.of_dart[d]);
    if (u != pv || (v != pb && v != pd)) continue;
    const std::optional<Quad_index> at = sm.input_quad(mesh, d);
    if (!at) return std::nullopt;
    const Quad& input = s.quads()[*at];
    if (std::find(input.begin(), input.end(), a) == input.end()) continue;
    const int k = v == pb ? 0 : 1;
    ends.start[static_cast<std::size_t>(k)] = d;
    start[k] = true;
  }
  if (!start[0] || !start[1] || end_rungs.size() != 2) return std::nullopt;
  ends.end_rungs = {end_rungs[0], end_rungs[1]};
  return ends;
}

// A boundary dart of the wrapped mesh away from the glued corners and the
// input's dart it stands for, so that the result is mapped onto the input
// the way the smoothing says (not through a symmetry of the input).
std::optional<Hex_complex::Anchor> anchor_of(const Hex_mesh& mesh, const Quad_surface& s, const Smoothing& sm,
                                             Vertex_id glued_p, Vertex_id glued_q) {
  Vertex_map<Vertex_id> input(sm.surface.vertex_count(), no_vertex);
  for (Vertex_id v : s.vertices())
    if (sm.id[v] != glued_p && sm.id[v] != glued_q) input[sm.id[v]] = v;
  const Gmap<3>& g = mesh.map();
  for (Dart d : g.darts()) {
    if (!g.is_free(d, 3)) continue;
    const Vertex_id v = mesh.vertex(d), u = mesh.vertex(g.alpha(d, 0));
    if (v == glued_p || v == glued_q || u == glued_p || u == glued_q) continue;
    const std::optional<Quad_index> q = sm.input_quad(mesh, d);
    if (!q) return std::nullopt;
    for (int k = 0; k < 8; ++k) {
      const Dart e = Quad_surface::dart(*q, k);
      if (s.vertex(e) == input[v] && s.vertex(s.map().alpha(e, 0)) == input[u]) return Hex_complex::Anchor{d, e};
    }
    return std::nullopt;
  }
  return std::nullopt;
}

// The mesh certified against the target, or recovered by cylinders (the
// recovery counted into the step); nothing when recovery fails.
std::optional<Hex_mesh> certified_or_recovered(const Hex_mesh& mesh, const Quad_soup& target,
                                               const Repair_options& recovery, Composition_step& step) {
  if (certify(mesh, &target, 1).valid()) return mesh;
  Repair_result r = repair(mesh, &target, recovery);
  if (!r.ok()) return std::nullopt;
  step.recovery_pillows = r.steps.size();
  step.recovery_hexes = r.mesh->hex_count() - mesh.hex_count();
  return std::move(r.mesh);
}

// The sheet of the result that meets itself along a column from quad p to
// quad q, into the step.
void describe_sheet(const Hex_mesh& mesh, const Quad_surface& s, Composition_step& step) {
  const Quad p = sorted(s.quads()[step.p]), q = sorted(s.quads()[step.q]);
  const Sheet_analysis sa = sheets(mesh);
  const Hex_chord_analysis ca = hex_chords(mesh);
  for (const Sheet& sheet : sa.sheets)
    for (std::size_t c : sheet.self_intersection_chords) {
      const Hex_chord& chord = ca.chords[c];
      if (chord.closed) continue;
      const Quad a = sorted(mesh.face(chord.ends[0].first, chord.ends[0].second));
      const Quad b = sorted(mesh.face(chord.ends[1].first, chord.ends[1].second));
      if (!((a == p && b == q) || (a == q && b == p))) continue;
      step.orientable = sheet.orientable;
      step.euler_characteristic = sheet.euler_characteristic;
      step.self_intersection_columns = sheet.self_intersection_chords.size();
      return;
    }
}

// One composition: the pairs, their smoothings, and the columns opened in
// the meshes of the smoothed surfaces.
class Composer {
 public:
  Composer(const Quad_surface& surface, const Composition_options& options)
      : surface_(surface), options_(options), analysis_(analyze_chords(surface)) {
    target_.vertex_count = surface.vertex_count();
    target_.quads = surface.quads();
  }

  Composition_result run() {
    const bool finished = try_pairs() && polish() && constrained();
    if (out_.ok()) describe_sheet(*out_.mesh, surface_, *out_.step);
    else if (!finished) out_.reason = fmt::format("time limit of {} s reached", options_.time_limit_seconds);
    else
      out_.reason = pairs_ == 0 ? "no chord crosses itself twice"
                                : fmt::format("{} pairs of base points: {} smoothings bound a mesh, {} ladders, {} "
                                              "columns bounded by the surface, none certified",
                                              pairs_, out_.smoothings, out_.ladders, out_.columns);
    return std::move(out_);
  }

 private:
  // A smoothing: chord, pair of its self-crossings, diagonal at each.
  struct Attempt {
    std::size_t chord;
    Base_pair pair;
    int pc, qc;
    std::size_t hexes = 0;        // the smallest certified mesh its column gave
    std::vector<Hex> first_mesh;  // the smoothed sphere's first mesh, when it had no room
  };
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  // How the smoothed sphere is searched: its first mesh; its first mesh
  // improved for polish_nodes; or through its meshes until a column opens in
  // one, for column_search_seconds.
  enum class Inner { first, polish, constrained };

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool out_of_time() const { return elapsed() > options_.time_limit_seconds; }

  // Every pair of every chord, both diagonals at each; false when the time
  // ran out first.
  bool try_pairs() {
    for (std::size_t c = 0; c < analysis_.reports.size(); ++c) {
      const std::vector<Base_pair> pairs = base_pairs(analysis_.reports[c]);
      pairs_ += pairs.size();
      for (const Base_pair& t : pairs)
        for (int pc = 0; pc < 2; ++pc)
          for (int qc = 0; qc < 2; ++qc) {
            if (out_of_time()) return false;
            smoothing(Attempt{c, t, pc, qc, 0, {}}, Inner::first);
          }
    }
    return true;
  }

  // The smoothings whose column gave the smallest certified meshes, searched
  // again for a smaller mesh of the smoothed sphere (its hexes are most of
  // the result's: the pyramid's 48 become 42, and 82 hexes 76); false when
  // the time ran out first.
  bool polish() {
    if (options_.polish_nodes == 0) return true;
    std::stable_sort(meshed_.begin(), meshed_.end(), [](const Attempt& a, const Attempt& b) { return a.hexes < b.hexes; });
    if (meshed_.size() > options_.polished) meshed_.resize(options_.polished);
    for (const Attempt& a : meshed_) {
      if (out_of_time()) return false;
      smoothing(a, Inner::polish);
    }
    return true;
  }

  // When no column opened: the smoothings whose first mesh had no room for
  // one, searched through their other meshes, until one gives a mesh.
  bool constrained() {
    if (out_.ok() || options_.column_search_seconds <= 0) return true;
    for (const Attempt& a : roomless_) {
      if (out_.ok()) break;
      if (out_of_time()) return false;
      smoothing(a, Inner::constrained);
    }
    return true;
  }

  // P and Q smoothed along the attempt's diagonals, the smaller sphere
  // meshed by the search, and a column opened in that mesh.
  void smoothing(Attempt a, Inner how) {
    const Diagonal diagonals[2] = {{a.pair.p, a.pc}, {a.pair.q, a.qc}};
    const std::optional<Smoothing> sm = smooth(surface_, diagonals);
    if (!sm) return;
    if (how == Inner::first) ++out_.smoothings;
    Search_options inner = options_.inner;
    double limit = inner.time_limit_seconds;
    if (how == Inner::polish) inner.improve_nodes = options_.polish_nodes;
    if (how == Inner::constrained) {
      limit = options_.column_search_seconds;
      // The first mesh was tried already.
      inner.accept = [&](const std::vector<Hex>& hexes, std::size_t vertex_count) {
        return hexes != a.first_mesh && open_column(a, *sm, Hex_mesh::from_hexes(hexes, vertex_count)) != none;
      };
    }
    inner.time_limit_seconds = std::min(limit, options_.time_limit_seconds - elapsed());
    Search_result r = search_hexes(sm->surface, inner);
    if (r.status != Search_result::Status::solved || how == Inner::constrained) return;
    a.hexes = open_column(a, *sm, Hex_mesh::from_hexes(r.hexes, r.vertex_count));
    if (how != Inner::first) return;
    if (a.hexes != none) {
      meshed_.push_back(std::move(a));
    } else {
      a.first_mesh = std::move(r.hexes);
      roomless_.push_back(std::move(a));
    }
  }

  // A column from P to Q opened in one, then two closed cylinders around
  // `bare`, along every ladder found; the smallest certified mesh of the
  // surface so far is kept.  The hexes of the smallest certified mesh opened
  // here, or none.
  std::size_t open_column(const Attempt& at, const Smoothing& sm, const Hex_mesh& bare) {
    const Base_pair& t = at.pair;
    const int pc = at.pc, qc = at.qc;
    const Quad& p = surface_.quads()[t.p];
    const Quad& q = surface_.quads()[t.q];
    const Vertex_id glued_p = sm.id[p[static_cast<std::size_t>(pc)]];
    const Vertex_id glued_q = sm.id[q[static_cast<std::size_t>(qc)]];
    std::size_t smallest = none;
    // Cylinders one inside the other: each gives the glued corners a layer
    // of room, and the ladders found differ.
    Hex_mesh wrapped = bare;
    for (std::size_t layers = 1; layers <= options_.cylinders; ++layers) {
      wrapped = pillow(wrapped, wrapped.hex_indices().to_vector());
      const Hex_complex complex(wrapped);
      const Hex_complex::Cells edges = complex.edges();
      const auto anchor = anchor_of(wrapped, surface_, sm, glued_p, glued_q);
      if (!anchor) break;
      Composition_step step;
      step.chord = at.chord;
      step.p = t.p;
      step.q = t.q;
      step.type = t.type;
      step.triple_circuit = t.triple_circuit;
      step.chord_length = analysis_.chords.length(at.chord);
      step.chord_self_intersections = analysis_.chords.self_intersections(at.chord).size();
      step.inner_quads = sm.surface.quad_count();
      step.inner_hexes = bare.hex_count();
      step.cylinders = layers;
      step.cylinder_hexes = wrapped.hex_count() - bare.hex_count();
      // Corner a of the column is either glued corner of P.
      for (int side = 0; side < 2; ++side) {
        const Vertex_id a = p[static_cast<std::size_t>(pc + 2 * side)];
        if (const auto ends = column_ends(wrapped, edges, surface_, sm, p, pc, a, q, qc))
          smallest = std::min(smallest, open_along_ladders(complex, *ends, *anchor, step));
      }
    }
    return smallest;
  }

  // The hexes of the smallest certified mesh opened along the ladders, or none.
  std::size_t open_along_ladders(const Hex_complex& complex, const Ladder_ends& ends, const Hex_complex::Anchor& anchor,
                                 Composition_step step) {
    std::size_t smallest = none;
    Ladder_options lo;
    lo.max_length = options_.max_ladder_length;
    lo.max_ladders = options_.max_ladders;
    for (const Ladder& ladder : ladders(complex, ends, lo)) {
      if (out_of_time()) break;
      ++out_.ladders;
      const auto opened = insert_column(complex, ladder);
      if (!opened || opened->manifold_problem()) continue;
      const auto mesh = opened->to_hex_mesh_bounded_by(surface_, anchor);
      if (!mesh) continue;
      ++out_.columns;
      step.column_hexes = ladder.length();
      Repair_options ro = options_.recovery;
      ro.time_limit_seconds = std::min(ro.time_limit_seconds, options_.time_limit_seconds - elapsed());
      std::optional<Hex_mesh> certified = certified_or_recovered(*mesh, target_, ro, step);
      if (!certified) continue;
      smallest = std::min(smallest, certified->hex_count());
      if (!out_.mesh || certified->hex_count() < out_.mesh->hex_count()) {
        out_.mesh = std::move(certified);
        out_.step = step;
      }
    }
    return smallest;
  }

  const Quad_surface& surface_;
  const Composition_options& options_;
  const Chord_analysis analysis_;
  Quad_soup target_;
  Clock::time_point start_ = Clock::now();
  Composition_result out_;
  std::size_t pairs_ = 0;  // pairs of self-crossings tried
  std::vector<Attempt> meshed_;    // smoothings whose column gave a certified mesh
  std::vector<Attempt> roomless_;  // smoothings whose first mesh had no room for a column
};

}  // namespace

Composition_result compose_by_base_points(const Quad_surface& surface, const Composition_options& options) {
  Composition_result out;
  if (const auto problems = hexability_problems(surface); !problems.empty()) {
    out.reason = problems.front().message();
    return out;
  }
  if (surface.quad_count() > options.max_quads) {
    out.reason = fmt::format("more than {} quads", options.max_quads);
    return out;
  }
  return Composer(surface, options).run();
}

}  // namespace hexcomb
