#include "hexcomb/volume/complex_sheets.hpp"

#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

int direction(Dart d) { return ref::direction_of(Hex_mesh::local_dart(d)); }

}  // namespace

std::optional<Hex_complex> collapse_sheet(const Hex_complex& complex, const Sheet_analysis& analysis,
                                          std::uint32_t sheet, Folded_layer* trace) {
  const Gmap<3>& g = complex.map();
  const std::size_t n = complex.hex_count();
  constexpr int kept = -1;
  Hex_map<int> flattened(n, kept);  // per hex: the sheet's direction in it, or kept
  for (Hex_index h : complex.hex_indices())
    for (int k = 0; k < ref::darts; k += 8) {
      const Dart d = Hex_complex::dart(h, k);
      for (Dart e : {d, g.alpha(d, 1)}) {
        if (analysis.sheet_of_dart[e] != sheet) continue;
        if (flattened[h] != kept && flattened[h] != direction(e)) return std::nullopt;  // crosses itself here
        flattened[h] = direction(e);
      }
    }

  // Where a kept face dart lands across the flattened hexes: through each one
  // from a face across its direction to the opposite face, until a kept hex
  // or the boundary (null_dart).
  // `crossed` counts the flattened hexes passed.
  auto land = [&](Dart d, std::size_t& crossed) -> Dart {
    crossed = 0;
    Dart p = g.alpha(d, 3);
    if (p == d) return null_dart;
    while (flattened[Hex_mesh::hex_of(p)] != kept) {
      if (++crossed > n) return null_dart;
      const Dart q = Hex_complex::opposite(p);
      p = g.alpha(q, 3);
      if (p == q) return null_dart;
    }
    return p;
  };

  Hex_map<Hex_index> new_index(n, no_hex);
  Hex_complex result;
  for (Hex_index h : complex.hex_indices())
    if (flattened[h] == kept) new_index[h] = result.add_hex();
  auto renamed = [&](Dart d) { return Hex_complex::dart(new_index[Hex_mesh::hex_of(d)], Hex_mesh::local_dart(d)); };
  for (Hex_index h : complex.hex_indices()) {
    if (flattened[h] != kept) continue;
    for (int k = 0; k < ref::darts; ++k) {
      const Dart d = Hex_complex::dart(h, k);
      std::size_t crossed = 0;
      const Dart r = land(d, crossed);
      // The trace: each face of the result the sheet crossed, once, by the
      // dart of its first slot seen.
      if (trace && k % 8 == 0 && crossed > 0 &&
          (r == null_dart || renamed(d) < renamed(Hex_complex::dart(Hex_mesh::hex_of(r), 8 * Hex_mesh::face_of(r))))) {
        trace->faces.push_back(renamed(d));
        trace->copies.push_back(static_cast<std::uint8_t>(std::min<std::size_t>(crossed, 255)));
      }
      if (r == null_dart || !result.map().is_free(renamed(d), 3)) continue;
      if (Hex_mesh::hex_of(r) == h && ref::face_of(Hex_mesh::local_dart(r)) == ref::face_of(k))
        return std::nullopt;  // a face glued onto itself
      if (!result.glue(renamed(d), renamed(r))) return std::nullopt;
    }
  }
  return result;
}

Layer_insertion insert_layer(const Hex_complex& complex, std::span<const Dart> faces, Layer kind) {
  Layer_insertion out;
  const Gmap<3>& g = complex.map();
  const std::size_t darts = g.number_of_darts();
  const Hex_complex::Cells all = complex.faces();
  // A face listed twice is refused by insert_folded.
  std::vector<bool> chosen(all.size(), false);
  for (const Dart x : faces) {
    if (!g.is_dart(x)) {
      out.reason = fmt::format("dart {} is not in the complex ({} darts)", x.index(), darts);
      return out;
    }
    if (kind == Layer::pillow && g.is_free(x, 3)) {
      out.reason = fmt::format("face of dart {} is on the boundary, which a pillow may not touch", x.index());
      return out;
    }
    chosen[all.of_dart[x]] = true;
  }
  auto in_surface = [&](Dart d) { return chosen[all.of_dart[d]]; };

  // The surface's faces around each edge: a sheet ends only on the
  // boundary, a pillow only inside (where it folds over its faces).
  {
    const Hex_complex::Cells edges = complex.edges();
    std::vector<std::vector<std::uint32_t>> around(edges.size());
    for (Dart d : g.darts())
      if (in_surface(d)) around[edges.of_dart[d]].push_back(all.of_dart[d]);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const bool boundary = edges.on_boundary[e];
      auto& f = around[e];
      std::sort(f.begin(), f.end());
      f.erase(std::unique(f.begin(), f.end()), f.end());
      const bool border_allowed = (kind == Layer::sheet) == boundary;
      if (f.size() > 2 || (f.size() == 1 && !border_allowed)) {
        out.reason = fmt::format("the surface has {} faces at {} edge (a {} may end only at {} edges)", f.size(),
                                 boundary ? "a boundary" : "an interior", kind == Layer::sheet ? "sheet" : "pillow",
                                 kind == Layer::sheet ? "boundary" : "interior");
        return out;
      }
    }
  }

  Folded_layer layer;
  layer.faces.assign(faces.begin(), faces.end());
  layer.copies.assign(faces.size(), kind == Layer::sheet ? 1 : 2);
  return insert_folded(complex, layer, continue_across);
}

int continue_across(std::uint32_t, std::span<const Fold_gap> gaps) {
  // A gap across hexes to another face scores 2, a fold inside a stack 1, a
  // way around the edge back to the same face 0.
  int score[2] = {0, 0};
  for (std::size_t i = 0; i < gaps.size(); ++i)
    score[i % 2] += gaps[i].kind == Fold_gap::middle ? 1 : gaps[i].from_face != gaps[i].to_face ? 2 : 0;
  return score[1] > score[0] ? 1 : 0;
}

Layer_insertion insert_folded(const Hex_complex& complex, const Folded_layer& layer, const Fold_choice& choose) {
  Layer_insertion out;
  const Gmap<3>& g = complex.map();
  const std::size_t darts = g.number_of_darts();
  const Hex_complex::Cells all = complex.faces();
  if (layer.copies.size() != layer.faces.size()) {
    out.reason = "one copy count per face is needed";
    return out;
  }
  // Per face: its index in the layer, or -1.
  std::vector<int> slot(all.size(), -1);
  for (std::size_t i = 0; i < layer.faces.size(); ++i) {
    const Dart x = layer.faces[i];
    if (!g.is_dart(x) || layer.copies[i] == 0) {
      out.reason = fmt::format("face {} of the layer: dart {} or its copy count {} is out of range", i, x.index(),
                               layer.copies[i]);
      return out;
    }
    if (slot[all.of_dart[x]] >= 0) {
      out.reason = fmt::format("face of dart {} is listed twice", x.index());
      return out;
    }
    slot[all.of_dart[x]] = static_cast<int>(i);
  }
  auto in_surface = [&](Dart d) { return slot[all.of_dart[d]] >= 0; };
  auto copies_at = [&](Dart d) { return static_cast<std::size_t>(layer.copies[static_cast<std::size_t>(slot[all.of_dart[d]])]); };

  // Around each edge (at the corner of its first dart), in walking order:
  // each surface face crossed (entered from one side, left by the other),
  // its copies in that order, and the gaps between consecutive copies --
  // inside a stack (a middle gap) or across the hexes between two faces (a
  // sector gap).  Recorded on the unchanged complex as darts to glue later.
  struct Pending {
    Dart from;  // a slot dart whose adjacent copy's side face is glued ...
    Dart to;    // ... to that of this one's; for a middle gap, to == null_dart and
                // from is the entry dart with `step` copies before the gap
    std::size_t step = 0;
  };
  std::vector<Pending> glue;
  const Hex_complex::Cells edges = complex.edges();
  std::vector<Fold_gap> gaps;
  std::vector<Pending> candidates;
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    // Start where the walk is well defined: at a free dart for a boundary
    // edge (walking back to it), anywhere for an interior one.
    Dart d = edges.dart[e];
    const bool boundary = edges.on_boundary[e];
    if (boundary)
      for (std::size_t n = 0; n <= darts && !g.is_free(d, 3); ++n) d = g.alpha(d, 3, 2);
    // The faces around the edge: face(d_k), passed from alpha_3(d_k)'s hex
    // into d_k's; d_{k+1} = alpha_3(alpha_2(d_k)).
    gaps.clear();
    candidates.clear();
    Dart last_exit = null_dart;   // the slot dart facing the current sector
    Dart first_entry = null_dart;  // where the first face was entered (closes a cycle)
    bool first = true;
    std::size_t total_copies = 0;
    // entry: the slot dart on the side the walk comes from (null_dart: from the
    // outside); exit: the one on the side it goes on to (null_dart: the outside).
    auto pass = [&](Dart entry, Dart exit, Dart face_dart) {
      const std::size_t m = copies_at(face_dart);
      if (last_exit != null_dart && entry != null_dart) {
        gaps.push_back({Fold_gap::sector, all.of_dart[last_exit], all.of_dart[entry]});
        candidates.push_back({last_exit, entry, 0});
      }
      if (first) first_entry = entry;
      first = false;
      // Middle gap j: after j copies from the entry side, counted from the
      // bottom slot when the walk enters from the outside.
      for (std::size_t j = 1; j < m; ++j) {
        gaps.push_back({Fold_gap::middle, all.of_dart[face_dart], all.of_dart[face_dart]});
        candidates.push_back(entry != null_dart ? Pending{entry, null_dart, j} : Pending{exit, null_dart, m - j});
      }
      total_copies += m;
      last_exit = exit;
    };
    std::size_t n = 0;
    Dart k = d;
    bool closed = false;
    if (boundary && in_surface(k)) pass(null_dart, k, k);  // a boundary face of the surface, entered from outside
    for (; n <= darts; ++n) {
      const Dart next = g.alpha(k, 2);
      if (g.is_free(next, 3)) {
        if (in_surface(next)) pass(next, null_dart, next);  // left to the outside
        break;
      }
      k = g.alpha(next, 3);
      if (in_surface(k)) pass(g.alpha(k, 3), k, k);
      if (!boundary && k == d) {
        closed = true;
        break;
      }
    }
    if (total_copies == 0) continue;
    if (closed) {
      // The last sector back to the first face; the walk began at d, whose
      // face may itself be in the surface (then it was passed last).
      if (last_exit != null_dart && first_entry != null_dart) {
        gaps.push_back({Fold_gap::sector, all.of_dart[last_exit], all.of_dart[first_entry]});
        candidates.push_back({last_exit, first_entry, 0});
      }
      if (total_copies % 2 == 1) {
        out.reason = fmt::format("{} copies around an interior edge cannot be paired", total_copies);
        return out;
      }
    }
    const int parity = gaps.empty() ? 0 : choose(e, gaps);
    for (std::size_t i = static_cast<std::size_t>(parity); i < candidates.size(); i += 2) glue.push_back(candidates[i]);
  }

  // The stacks of copies between the two sides of each face.
  Hex_complex result = complex;
  const int bottom = 0;
  const int top = ref::opposite(bottom);
  for (std::size_t i = 0; i < layer.faces.size(); ++i) {
    const Dart x = layer.faces[i];
    const Dart above = g.alpha(x, 3);
    if (above != x) result.unglue(x);
    Dart below = x;
    for (std::size_t c = 0; c < layer.copies[i]; ++c) {
      const Hex_index h = result.add_hex();
      out.new_hexes.push_back(h);
      if (!result.glue(below, Hex_complex::dart(h, bottom))) {
        out.reason = fmt::format("face of dart {} cannot take a hex", x.index());
        return out;
      }
      below = Hex_complex::dart(h, top);
    }
    if (above != x && !result.glue(above, below)) {
      out.reason = fmt::format("face of dart {} cannot take a hex", x.index());
      return out;
    }
  }
  // Side faces, pair by pair: the copy next to a slot dart is reached by
  // alpha_3 from it; a middle gap lies `step` copies up its stack.
  const Gmap<3>& r = result.map();
  for (const Pending& p : glue) {
    Dart a, b;
    if (p.to != null_dart) {
      a = r.alpha(r.alpha(p.from, 3), 2);
      b = r.alpha(r.alpha(p.to, 3), 2);
    } else {
      Dart c = r.alpha(p.from, 3);
      for (std::size_t j = 1; j < p.step; ++j) c = r.alpha(Hex_complex::opposite(c), 3);
      const Dart t = Hex_complex::opposite(c);
      a = r.alpha(t, 2);
      b = r.alpha(r.alpha(t, 3), 2);
    }
    if (r.alpha(a, 3) == b) continue;
    if (!result.glue(a, b)) {
      out.reason = fmt::format("copies at the faces of darts {} and {} do not fit", p.from.index(), p.to.index());
      return out;
    }
  }
  out.complex = std::move(result);
  return out;
}

Layer_insertion pillow_hexes(const Hex_complex& complex, std::span<const Hex_index> hexes) {
  const Gmap<3>& g = complex.map();
  Hex_map<bool> inside(complex.hex_count(), false);
  for (Hex_index h : hexes)
    if (inside.contains(h)) inside[h] = true;
  // The faces of the set's boundary, each by its dart on the set's side.
  std::vector<Dart> faces;
  for (Hex_index h : hexes)
    if (inside.contains(h))
      for (int f = 0; f < 6; ++f) {
        const Dart d = Hex_complex::dart(h, 8 * f);
        if (g.is_free(d, 3) || !inside[Hex_mesh::hex_of(g.alpha(d, 3))]) faces.push_back(d);
      }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return insert_layer(complex, faces, Layer::sheet);
}

}  // namespace hexcomb
