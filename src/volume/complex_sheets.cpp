#include "hexcomb/volume/complex_sheets.hpp"

#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

constexpr Dart none = static_cast<Dart>(-1);

int direction(Dart d) { return ref::direction_of(Hex_mesh::local_dart(d)); }

Dart opposite(Dart d) { return Hex_complex::dart(Hex_mesh::hex_of(d), ref::opposite(Hex_mesh::local_dart(d))); }

}  // namespace

std::optional<Hex_complex> collapse_sheet(const Hex_complex& complex, const Sheet_analysis& analysis,
                                          std::uint32_t sheet) {
  const Gmap<3>& g = complex.map();
  const std::size_t n = complex.hex_count();
  constexpr int kept = -1;
  std::vector<int> flattened(n, kept);  // per hex: the sheet's direction in it, or kept
  for (std::size_t h = 0; h < n; ++h)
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
  // or the boundary (none).
  auto land = [&](Dart d) -> Dart {
    Dart p = g.alpha(d, 3);
    if (p == d) return none;
    for (std::size_t steps = 0; flattened[Hex_mesh::hex_of(p)] != kept; ++steps) {
      if (steps > n) return none;
      const Dart q = opposite(p);
      p = g.alpha(q, 3);
      if (p == q) return none;
    }
    return p;
  };

  std::vector<std::size_t> new_index(n, 0);
  Hex_complex result;
  for (std::size_t h = 0; h < n; ++h)
    if (flattened[h] == kept) new_index[h] = result.add_hex();
  auto renamed = [&](Dart d) { return Hex_complex::dart(new_index[Hex_mesh::hex_of(d)], Hex_mesh::local_dart(d)); };
  for (std::size_t h = 0; h < n; ++h) {
    if (flattened[h] != kept) continue;
    for (int k = 0; k < ref::darts; ++k) {
      const Dart d = Hex_complex::dart(h, k);
      const Dart r = land(d);
      if (r == none || !result.map().is_free(renamed(d), 3)) continue;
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
  std::vector<int> slot(all.dart.size(), -1);  // per face: its index in `faces`, or -1
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (faces[i] >= darts) {
      out.problem = fmt::format("dart {} is not in the complex ({} darts)", faces[i], darts);
      return out;
    }
    int& s = slot[all.of_dart[faces[i]]];
    if (s >= 0) {
      out.problem = fmt::format("face of dart {} is listed twice", faces[i]);
      return out;
    }
    if (kind == Layer::pillow && g.is_free(faces[i], 3)) {
      out.problem = fmt::format("face of dart {} is on the boundary, which a pillow may not touch", faces[i]);
      return out;
    }
    s = static_cast<int>(i);
  }
  auto in_surface = [&](Dart d) { return slot[all.of_dart[d]] >= 0; };

  // The surface's faces around each edge: a sheet ends only on the
  // boundary, a pillow only inside (where it folds over its faces).
  {
    const Hex_complex::Cells edges = complex.edges();
    std::vector<std::vector<std::uint32_t>> around(edges.size());
    for (Dart d = 0; d < darts; ++d)
      if (in_surface(d)) around[edges.of_dart[d]].push_back(all.of_dart[d]);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const bool boundary = edges.on_boundary[e];
      auto& f = around[e];
      std::sort(f.begin(), f.end());
      f.erase(std::unique(f.begin(), f.end()), f.end());
      const bool border_allowed = (kind == Layer::sheet) == boundary;
      if (f.size() > 2 || (f.size() == 1 && !border_allowed)) {
        out.problem = fmt::format("the surface has {} faces at {} edge (a {} may end only at {} edges)", f.size(),
                                  boundary ? "a boundary" : "an interior", kind == Layer::sheet ? "sheet" : "pillow",
                                  kind == Layer::sheet ? "boundary" : "interior");
        return out;
      }
    }
  }

  // Around each edge of each face, from each of its two sides, the next
  // surface face (possibly the same face from its other side, where a
  // pillow folds), or none at the boundary: recorded on the unchanged complex.
  struct Side {
    Dart from;      // a dart of the face at this edge, on one side
    Dart reached;   // the surface dart reached around the edge, or none
  };
  std::vector<Side> sides;
  auto walk = [&](Dart x) {
    Dart d = g.alpha(x, 2);
    for (std::size_t steps = 0; steps <= darts; ++steps) {
      if (in_surface(d)) return d;
      if (g.is_free(d, 3)) return none;
      d = g.alpha(d, 3, 2);
    }
    return none;
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    Dart x = faces[i];
    for (int s = 0; s < 4; ++s, x = g.alpha(x, 0, 1)) {
      sides.push_back({x, walk(x)});
      if (!g.is_free(x, 3)) sides.push_back({g.alpha(x, 3), walk(g.alpha(x, 3))});
    }
  }

  // One hex per face (a sheet) or two stacked (a pillow), between its sides.
  Hex_complex result = complex;
  const int bottom = 0;
  const int top = ref::opposite(bottom);
  const std::size_t copies = kind == Layer::sheet ? 1 : 2;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Dart x = faces[i];
    const Dart above = g.alpha(x, 3);
    if (above != x) result.unglue(x);
    Dart below = x;
    for (std::size_t c = 0; c < copies; ++c) {
      const std::size_t h = result.add_hex();
      out.new_hexes.push_back(h);
      if (!result.glue(below, Hex_complex::dart(h, bottom))) {
        out.problem = fmt::format("face of dart {} cannot take a hex", x);
        return out;
      }
      below = Hex_complex::dart(h, top);
    }
    if (above != x && !result.glue(above, below)) {
      out.problem = fmt::format("face of dart {} cannot take a hex", x);
      return out;
    }
  }
  // Side faces: the new hex against each side of a face is glued to the new
  // hex against the face reached around the edge from that side.
  const Gmap<3>& r = result.map();
  for (const Side& side : sides) {
    if (side.reached == none) continue;  // the border: a new boundary quad
    const Dart a = r.alpha(r.alpha(side.from, 3), 2), b = r.alpha(r.alpha(side.reached, 3), 2);
    if (r.alpha(a, 3) == b) continue;  // glued from the other face
    if (!result.glue(a, b)) {
      out.problem = fmt::format("the new hexes at the faces of darts {} and {} do not fit", side.from, side.reached);
      return out;
    }
  }
  out.complex = std::move(result);
  return out;
}

Layer_insertion pillow_hexes(const Hex_complex& complex, std::span<const std::size_t> hexes) {
  const Gmap<3>& g = complex.map();
  std::vector<bool> inside(complex.hex_count(), false);
  for (std::size_t h : hexes)
    if (h < inside.size()) inside[h] = true;
  // The faces of the set's boundary, each by its dart on the set's side.
  std::vector<Dart> faces;
  for (std::size_t h : hexes)
    if (h < inside.size())
      for (int f = 0; f < 6; ++f) {
        const Dart d = Hex_complex::dart(h, 8 * f);
        if (g.is_free(d, 3) || !inside[Hex_mesh::hex_of(g.alpha(d, 3))]) faces.push_back(d);
      }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return insert_layer(complex, faces, Layer::sheet);
}

}  // namespace hexcomb
