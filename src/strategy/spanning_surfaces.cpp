#include "hexcomb/strategy/spanning_surfaces.hpp"

#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/surface/chords.hpp"
#include "hexcomb/volume/complex_sheets.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <algorithm>
#include <functional>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

constexpr int inner_face = 0, outer_face = 1;

// Darts per vertex of a closed 2-G-map (twice its degree), sorted: a cheap
// invariant tried before an isomorphism.
std::vector<int> degrees(const Gmap<2>& m) {
  const auto [label, n] = m.orbit_labels(cell_alphas<2>(0));
  std::vector<int> d(n, 0);
  for (auto l : label) ++d[l];
  std::sort(d.begin(), d.end());
  return d;
}

// The free faces of a complex that are bottoms of its first `collar` hexes,
// as a 2-G-map, with the complex dart of each of its darts; nothing when a
// neighbour across them is not such a face.
struct Inner_surface {
  Gmap<2> map;
  Dart_map<Dart> of_dart;
  std::vector<int> degrees;
};
std::optional<Inner_surface> inner_surface(const Hex_complex& c, std::size_t collar) {
  const Hex_complex::Boundary b = c.boundary();
  Dart_map<Dart> index(b.of_dart.size(), null_dart);
  Inner_surface out;
  Dart_map<Dart> keep;  // the boundary dart of each dart of out.map
  for (Dart k : b.map.darts()) {
    const Dart d = b.of_dart[k];
    if (Hex_mesh::hex_of(d).index() < collar && Hex_mesh::face_of(d) == inner_face) {
      keep.push_back(k);
      out.of_dart.push_back(d);
    }
  }
  out.map.create_darts(keep.size());
  for (Dart k : out.map.darts()) index[keep[k]] = k;
  for (Dart k : out.map.darts())
    for (int i = 0; i < 3; ++i) {
      const Dart n = index[b.map.alpha(keep[k], i)];
      if (n == null_dart) return std::nullopt;
      if (k < n) out.map.link_alpha(k, n, i);
    }
  out.degrees = degrees(out.map);
  return out;
}

// A collar hex's dart across the collar sheet (direction 2: bottom to top).
constexpr int vertical_dart = ref::first_dart_in_direction[2];

// The collar hex under quad q: the collar numbers its hexes as the surface
// numbers its quads.
Hex_index collar_hex(Quad_index q) { return Hex_index(q.index()); }

}  // namespace

Hex_complex collar(const Quad_surface& surface) {
  Hex_complex c;
  const Gmap<2>& m = surface.map();
  for (std::size_t k = 0; k < surface.quad_count(); ++k) c.add_hex();  // hex collar_hex(q) under quad q
  // Surface dart 8q + j is dart j of the outer face of hex q (the same quad
  // numbering); across an edge the side faces above it are glued.
  auto above = [&](Dart d) {
    return c.map().alpha(
        Hex_complex::dart(collar_hex(Quad_surface::quad_of(d)), 8 * outer_face + Quad_surface::local_dart(d)), 2);
  };
  for (Dart d : m.darts()) {
    const Dart e = m.alpha(d, 2);
    if (e != d && c.map().is_free(above(d), 3)) c.glue(above(d), above(e));
  }
  return c;
}

std::optional<Hex_complex> remove_collar(const Hex_complex& complex, std::size_t collar_hexes) {
  if (collar_hexes == 0 || collar_hexes > complex.hex_count()) return std::nullopt;
  const Sheet_analysis sa = sheets(complex.map());
  const std::uint32_t sheet = sa.sheet_of_dart[Hex_complex::dart(Hex_index(0), vertical_dart)];
  const Sheet& s = sa.sheets[sheet];
  if (!s.closed || s.hexes.size() != collar_hexes || s.hexes.back() != hex_at(collar_hexes - 1)) return std::nullopt;
  auto out = collapse_sheet(complex, sa, sheet);
  if (!out || out->boundary().map.number_of_darts() != complex.boundary().map.number_of_darts()) return std::nullopt;
  return out;
}

std::optional<Spanning_result> spanning_surfaces(const Quad_surface& surface, const Spanning_options& options) {
  const std::size_t f = surface.quad_count(), t = options.triple_points, k = options.bare_curves;
  if (Chords(surface).size() != 1 || t < 1 || t > 2 || 2 * k > f) return std::nullopt;
  const std::size_t slots = 6 * t, free_slots = f - 2 * k;
  if (free_slots > slots || (slots - free_slots) % 2 == 1) return std::nullopt;
  const std::size_t inner_pairs = (slots - free_slots) / 2;

  // Targets: the collar with k pairs of inner faces glued (bare curves), in
  // every orientation, keeping those whose remaining inner faces form a surface.
  struct Target {
    Hex_complex complex;
    Inner_surface inner;
    std::vector<std::array<Quad_index, 2>> bare;
  };
  std::vector<Target> targets;
  const Hex_complex base = collar(surface);
  std::function<void(const Hex_complex&, std::size_t, std::vector<std::array<Quad_index, 2>>&)> add_bare =
      [&](const Hex_complex& c, std::size_t first, std::vector<std::array<Quad_index, 2>>& bare) {
        if (bare.size() == k) {
          if (auto inner = inner_surface(c, f)) targets.push_back({c, std::move(*inner), bare});
          return;
        }
        for (std::size_t p = first; p < f; ++p)
          for (std::size_t q = p + 1; q < f; ++q)
            for (int j = 0; j < 8; ++j) {
              Hex_complex g = c;
              if (!g.map().is_free(Hex_complex::dart(collar_hex(quad_at(p)), 8 * inner_face), 3) ||
                  !g.glue(Hex_complex::dart(collar_hex(quad_at(p)), 8 * inner_face),
                          Hex_complex::dart(collar_hex(quad_at(q)), 8 * inner_face + j)))
                continue;
              bare.push_back({quad_at(p), quad_at(q)});
              add_bare(g, p + 1, bare);
              bare.pop_back();
            }
      };
  {
    std::vector<std::array<Quad_index, 2>> bare;
    add_bare(base, 0, bare);
  }

  Spanning_result result;
  std::vector<Spanning_surface>& found = result.surfaces;
  // The triple points' hexes: slot a is face a % 6 of hex a / 6; partner[a]
  // the slot it is glued to (or -1), orient[a] the dart of the partner face
  // that meets the slot's dart 0.
  std::vector<int> partner(slots, -1), orient(slots, 0);
  auto try_gluing = [&] {
    if (++result.gluings_tried % 100000 == 0 && options.progress) options.progress(result.gluings_tried);
    Hex_complex inner;
    for (std::size_t h = 0; h < t; ++h) inner.add_hex();
    auto slot_dart = [](std::size_t a, int j) {
      return Hex_complex::dart(hex_at(a / 6), 8 * static_cast<int>(a % 6) + j);
    };
    for (std::size_t a = 0; a < slots; ++a)
      if (partner[a] > static_cast<int>(a) &&
          !inner.glue(slot_dart(a, 0), slot_dart(static_cast<std::size_t>(partner[a]), orient[a])))
        return;
    const Hex_complex::Boundary b = inner.boundary();
    if (b.map.number_of_darts() != 8 * free_slots || b.map.number_of_connected_components() != 1) return;
    const std::vector<int> deg = degrees(b.map);
    for (const Target& target : targets) {
      if (target.inner.degrees != deg) continue;
      for (const Dart_map<Dart>& iso : all_isomorphisms(b.map, target.inner.map)) {
        Hex_complex c = target.complex;
        // The dart of c that a dart of inner is, once inner's hexes are added to c.
        const std::size_t first_hex = c.hex_count();
        auto added = [&](Dart d) {
          return Hex_mesh::dart(hex_at(first_hex + Hex_mesh::hex_of(d).index()), Hex_mesh::local_dart(d));
        };
        for (std::size_t h = 0; h < t; ++h) c.add_hex();
        bool ok = true;
        for (std::size_t a = 0; a < slots && ok; ++a)
          if (partner[a] > static_cast<int>(a))
            ok = c.glue(added(slot_dart(a, 0)), added(slot_dart(static_cast<std::size_t>(partner[a]), orient[a])));
        for (Dart d : b.map.darts()) {
          if (!ok) break;
          const Dart x = added(b.of_dart[d]), y = target.inner.of_dart[iso[d]];
          if (c.map().is_free(x, 3)) ok = c.glue(x, y);
        }
        if (!ok || c.euler_characteristic() != 1 || c.manifold_problem()) continue;
        const Sheet_analysis sa = sheets(c.map());
        // One surface with a border, the spanning one, and the collar.
        if (sa.sheets.size() != 2) continue;
        ++result.complexes_found;
        if (std::any_of(found.begin(), found.end(), [&](const Spanning_surface& s) { return isomorphic(s.complex, c); }))
          continue;
        const std::uint32_t collar_sheet = sa.sheet_of_dart[Hex_complex::dart(Hex_index(0), vertical_dart)];
        Spanning_surface s;
        s.sheet = 1 - collar_sheet;
        s.orientable = sa.sheets[s.sheet].orientable;
        s.euler_characteristic = sa.sheets[s.sheet].euler_characteristic;
        std::vector<std::size_t> col = sa.sheets[s.sheet].self_intersection_chords;
        std::sort(col.begin(), col.end());
        col.erase(std::unique(col.begin(), col.end()), col.end());
        s.self_intersection_columns = col.size();
        s.bare_curves = target.bare;
        s.complex = std::move(c);
        found.push_back(std::move(s));
      }
    }
  };
  // Slot 0 is glued whenever any slot is (a symmetry of the hexes moves any
  // glued face there), and a partner in another hex meets it at dart 0 (that
  // hex turned).
  std::function<void(std::size_t, std::size_t)> choose = [&](std::size_t a, std::size_t pairs) {
    if (a == slots) {
      if (pairs == inner_pairs) try_gluing();
      return;
    }
    if (partner[a] >= 0) return choose(a + 1, pairs);
    if (a > 0 || inner_pairs == 0) choose(a + 1, pairs);
    if (pairs == inner_pairs) return;
    for (std::size_t b = a + 1; b < slots; ++b) {
      if (partner[b] >= 0) continue;
      for (int j = 0; j < 8; ++j) {
        if (a == 0 && b / 6 != 0 && j > 0) continue;
        partner[a] = static_cast<int>(b);
        partner[b] = static_cast<int>(a);
        orient[a] = j;
        choose(a + 1, pairs + 1);
        partner[a] = partner[b] = -1;
      }
    }
  };
  choose(0, 0);
  std::stable_sort(found.begin(), found.end(),
                   [](const Spanning_surface& a, const Spanning_surface& b) { return a.orientable > b.orientable; });
  return result;
}

}  // namespace hexcomb
