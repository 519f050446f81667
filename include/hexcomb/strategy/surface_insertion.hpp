// Interior surface insertion, the arrangement strategy's step: a surface
// whose border is a given loop on the boundary is found among the cuts of an
// existing mesh and inflated into it (sheet_inflation.hpp).
//
// The setting is a chord collapse.  Collapsing chord c of surface S glues the
// two rails of its strip (a quad the chord crosses twice becomes a vertex)
// and leaves a smaller surface S' with a loop γ of edges, crossing itself at
// those vertices.  The quads of S' are two-coloured by γ.  Given a mesh M' of
// S', every surface in M' bounded by γ is a two-sided cut of M''s hexes, the
// boundary quads taking their colour as sides (where a hex's side differs
// from its boundary quad's, the surface runs along that quad; it may not run
// along quads on both sides of γ at once, which the local rules refuse).  Inflating
// such a cut gives a mesh bounded by S.  The surface may be a disk (the
// paper's case (a)), self-intersect along columns (a sweep when orientable,
// else it contains a Möbius band, cases (b) and (c)) and have triple
// points; which one it is comes out of the cut, and sheets() tells.
//
// The search assigns sides hex by hex (breadth first from the boundary),
// prunes by the local rules of Sheet_cut as soon as all hexes around an edge
// or vertex have a side, and deepens on the number of quads of the surface
// (the hexes it adds), so the first cut that inflates to a certified mesh is
// one of the smallest.
#pragma once

#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace hexcomb {

struct Surface_insertion_options {
  std::size_t max_nodes = 5000000;    // side choices tried, over all deepening rounds
  std::size_t max_candidates = 5000;  // complete cuts inflated and certified
  double time_limit_seconds = 2.0;
  // Larger inner meshes get no search: it descends one level per hex (the
  // stack), and over thousands of hexes its budget ends long before a cut.
  std::size_t max_inner_hexes = 4000;
  // Accept the first cut whose inflation is bounded by the target even when
  // it is not valid (the paper's arrangement before convexity recovery).
  bool accept_invalid = false;
};

struct Inserted_surface {
  std::vector<Hex> hexes;        // in the target's vertex ids; interior vertices after them
  std::size_t vertex_count = 0;
  std::size_t sheet_hexes = 0;   // one per quad of the surface
  std::size_t column_hexes = 0;  // one per mesh edge along its self-intersection curves
  std::size_t triple_hexes = 0;  // one per triple point of the surface
  bool certified = false;        // false only when the target bounds no valid mesh, or with accept_invalid
};

// inner: a mesh bounded by `collapsed`, in its vertex ids.  side: per quad of
// collapsed, 0 or 1, different across every edge of the loop.  target: the
// surface whose chord collapses to the loop.  The result's boundary is target
// exactly; it is certified whenever target bounds a valid mesh at all, and
// otherwise only matched (the arrangement's inner levels may be spheres that
// are not 3-connected).
std::optional<Inserted_surface> insert_surface(const Hex_mesh& inner, const Quad_surface& collapsed,
                                               std::span<const std::int8_t> side, const Quad_surface& target,
                                               const Surface_insertion_options& options = {});

}  // namespace hexcomb
