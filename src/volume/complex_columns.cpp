#include "hexcomb/volume/complex_columns.hpp"

#include "hexcomb/kernel/handle_format.hpp"

#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

// The column hex's own darts glued to the fins' halves, in a hex whose
// bottom face holds the cross-section a, b, c, d as corners 0, 1, 2, 3:
// faces ab and da at corner a on the a-line (corner 0 to 4), faces cb and cd
// at corner c on the c-line (2 to 6).
constexpr int side_ab = ref::dart_at(2, 0, 4);
constexpr int side_cb = ref::dart_at(3, 2, 6);
constexpr int side_da = ref::dart_at(5, 0, 4);
constexpr int side_cd = ref::dart_at(4, 2, 6);
constexpr int bottom = ref::dart_at(0, 0, 1);
constexpr int top = ref::dart_at(1, 4, 5);
static_assert(side_ab >= 0 && side_cb >= 0 && side_da >= 0 && side_cd >= 0 && bottom >= 0 && top >= 0);

// The same four darts in a hex of a complex, from the dart at corner a on
// side ab of the face the column enters by.
struct Column_sides {
  Dart ab, cb, da, cd;
};
Column_sides sides_from(const Gmap<3>& g, Dart s) {
  const Dart c = g.alpha(s, 0, 1, 0);  // corner c, on side cb of the entry face
  return {g.alpha(s, 2, 1), g.alpha(c, 2, 1), g.alpha(s, 1, 2, 1), g.alpha(c, 1, 2, 1)};
}

bool same_face(Dart a, Dart b) {
  return Hex_mesh::hex_of(a) == Hex_mesh::hex_of(b) && Hex_mesh::face_of(a) == Hex_mesh::face_of(b);
}

}  // namespace

std::optional<Column_collapse> collapse_column(const Hex_complex& complex, Dart start, std::string* why) {
  const auto refuse = [&](std::string reason) -> std::optional<Column_collapse> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  const Gmap<3>& g = complex.map();
  if (!g.is_dart(start) || !g.is_free(start, 3)) return refuse("the start dart is not on the boundary");
  const std::size_t n = complex.hex_count();
  Hex_map<bool> in_column(n, false);
  std::vector<Column_sides> column;
  for (Dart s = start;;) {
    const Hex_index h = Hex_mesh::hex_of(s);
    if (in_column[h]) return refuse(fmt::format("the column passes hex {} twice", h));
    in_column[h] = true;
    column.push_back(sides_from(g, s));
    const Dart up = Hex_complex::opposite(s);
    if (g.is_free(up, 3)) break;
    s = g.alpha(up, 3);
  }
  for (const Column_sides& c : column)
    for (Dart d : {c.ab, c.cb, c.da, c.cd}) {
      if (g.is_free(d, 3))
        return refuse(fmt::format("a side face of column hex {} is on the boundary", Hex_mesh::hex_of(d)));
      if (in_column[Hex_mesh::hex_of(g.alpha(d, 3))])
        return refuse(fmt::format("a side face of column hex {} is glued to the column", Hex_mesh::hex_of(d)));
    }

  Hex_map<Hex_index> index(n, no_hex);
  Column_collapse out;
  for (Hex_index h : complex.hex_indices())
    if (!in_column[h]) index[h] = out.complex.add_hex();
  const auto renamed = [&](Dart d) { return Hex_complex::dart(index[Hex_mesh::hex_of(d)], Hex_mesh::local_dart(d)); };
  for (Hex_index h : complex.hex_indices()) {
    if (in_column[h]) continue;
    for (int k = 0; k < ref::darts; k += 8) {
      const Dart d = Hex_complex::dart(h, k), e = g.alpha(d, 3);
      if (e == d || in_column[Hex_mesh::hex_of(e)] || !out.complex.map().is_free(renamed(d), 3)) continue;
      if (!out.complex.glue(renamed(d), renamed(e))) return refuse("a kept face does not glue back");
    }
  }
  // Faces ab and cb become one face, the neighbours across them glued with
  // corner a onto corner c; likewise da and cd.
  for (const Column_sides& c : column)
    for (auto [p, q] : {std::pair{c.ab, c.cb}, std::pair{c.da, c.cd}}) {
      const Dart x = g.alpha(p, 3), y = g.alpha(q, 3);
      if (same_face(x, y) || !out.complex.glue(renamed(x), renamed(y)))
        return refuse(fmt::format("a fin of column hex {} would be glued to itself", Hex_mesh::hex_of(p)));
    }
  for (const Column_sides& c : column) {
    out.ladder.fin0.push_back(renamed(g.alpha(c.ab, 3)));
    out.ladder.fin1.push_back(renamed(g.alpha(c.da, 3)));
  }
  return out;
}

std::optional<Hex_complex> insert_column(const Hex_complex& complex, const Ladder& ladder) {
  const Gmap<3>& g = complex.map();
  const std::size_t m = ladder.length();
  if (m == 0 || ladder.fin1.size() != m) return std::nullopt;
  struct Split {
    Dart ab, cb, da, cd;  // the fins' halves, to be glued to the column hex's sides
  };
  std::vector<Split> splits;
  for (std::size_t i = 0; i < m; ++i) {
    const Dart x = ladder.fin0[i], w = ladder.fin1[i];
    if (!g.is_dart(x) || !g.is_dart(w) || g.is_free(x, 3) || g.is_free(w, 3)) return std::nullopt;
    const Dart y = g.alpha(x, 3), z = g.alpha(w, 3);
    if (same_face(x, w) || same_face(x, z)) return std::nullopt;
    splits.push_back({x, y, w, z});
  }
  Hex_complex out = complex;
  for (const Split& s : splits) {
    out.unglue(s.ab);
    out.unglue(s.da);
  }
  std::vector<Hex_index> hexes;
  for (std::size_t i = 0; i < m; ++i) hexes.push_back(out.add_hex());
  for (std::size_t i = 0; i < m; ++i) {
    const Hex_index h = hexes[i];
    const Split& s = splits[i];
    if (!out.glue(Hex_complex::dart(h, side_ab), s.ab) || !out.glue(Hex_complex::dart(h, side_cb), s.cb) ||
        !out.glue(Hex_complex::dart(h, side_da), s.da) || !out.glue(Hex_complex::dart(h, side_cd), s.cd))
      return std::nullopt;
    if (i + 1 < m && !out.glue(Hex_complex::dart(h, top), Hex_complex::dart(hexes[i + 1], bottom))) return std::nullopt;
  }
  return out;
}

Column_decomposition decompose_columns(const Hex_complex& complex) {
  Column_decomposition out;
  out.stages.push_back(complex);
  while (true) {
    const Hex_complex& k = out.stages.back();
    const Hex_chord_analysis chords = hex_chords(k.map());
    std::optional<Column_collapse> next;
    for (const Sheet& sheet : sheets(k.map()).sheets)
      for (std::size_t c : sheet.self_intersection_chords) {
        const Hex_chord& chord = chords.chords[c];
        for (int j = 0; j < 8 && !next && !chord.closed; ++j)
          next = collapse_column(k, Hex_complex::dart(chord.ends[0].first, 8 * chord.ends[0].second + j));
      }
    if (!next) return out;
    out.ladders.push_back(std::move(next->ladder));
    out.stages.push_back(std::move(next->complex));
  }
}

std::optional<Hex_complex> recompose_columns(const Column_decomposition& d) {
  Hex_complex k = d.stages.back();
  Dart_map<Dart> to_k(k.map().number_of_darts());
  for (Dart x : k.map().darts()) to_k[x] = x;
  for (std::size_t i = d.ladders.size(); i-- > 0;) {
    Ladder l = d.ladders[i];
    for (Dart& x : l.fin0) x = to_k[x];
    for (Dart& x : l.fin1) x = to_k[x];
    std::optional<Hex_complex> back = insert_column(k, l);
    if (!back) return std::nullopt;
    std::optional<Dart_map<Dart>> iso = isomorphism(d.stages[i].map(), back->map());
    if (!iso) return std::nullopt;
    to_k = std::move(*iso);
    k = std::move(*back);
  }
  return k;
}

namespace {

class Ladder_search {
 public:
  Ladder_search(const Hex_complex& complex, const Ladder_ends& ends, const Ladder_options& options)
      : g_(complex.map()), edges_(complex.edges()), faces_(complex.faces()), used_(faces_.size(), false), ends_(ends),
        options_(options) {
  }

  std::vector<Ladder> run() {
    for (Dart d : ends_.start)
      if (!g_.is_dart(d) || !g_.is_free(d, 3)) return {};
    for (std::size_t length = 1; length <= options_.max_length && out_.size() < options_.max_ladders; ++length) {
      extend(ends_.start[0], ends_.start[1], length);
    }
    return std::move(out_);
  }

 private:
  // The faces met turning around u's edge at u's vertex, on the side of u's
  // hex: for each, its dart in the hex on that side.  Around an interior
  // edge the turn comes back to u's face; around a boundary edge that is not
  // u's own, the turn stops at the boundary and goes on the other way from
  // u's face, the darts then taken across each face.
  std::vector<Dart> faces_around(Dart u) const {
    std::vector<Dart> out;
    const Dart back = g_.alpha(u, 3);
    const auto turn = [&](Dart from, bool across_faces) {
      Dart cur = from;
      for (std::size_t guard = 0; guard < g_.number_of_darts(); ++guard) {
        const Dart d = g_.alpha(cur, 2);
        if (d == back || d == u) return true;
        const Dart across = g_.alpha(d, 3);
        if (across == d) return false;
        out.push_back(across_faces ? across : d);
        cur = across;
      }
      return true;
    };
    if (!turn(u, false) && back != u) turn(back, true);
    return out;
  }

  void extend(Dart u0, Dart u1, std::size_t length) {
    const bool last = ladder_.length() + 1 == length;
    const std::vector<Dart> fan1 = faces_around(u1);
    for (const Dart f0 : faces_around(u0)) {
      const Dart x = g_.alpha(f0, 1);  // on fin 0's face, on the path edge
      const std::uint32_t edge = edges_.of_dart[x];
      for (const Dart f1 : fan1) {
        const Dart w = g_.alpha(f1, 1);
        if (edges_.of_dart[w] != edge) continue;
        // Two fins, and each fin face split once: a ladder through a face
        // twice has no column.
        const std::uint32_t fx = faces_.of_dart[x], fw = faces_.of_dart[w];
        if (fx == fw || used_[fx] || used_[fw]) continue;
        const Dart v0 = g_.alpha(x, 0, 1), v1 = g_.alpha(w, 0, 1);  // the next rungs
        if (last) {
          const std::array<std::uint32_t, 2> r{edges_.of_dart[v0], edges_.of_dart[v1]};
          if (!(r == ends_.end_rungs || (r[0] == ends_.end_rungs[1] && r[1] == ends_.end_rungs[0]))) continue;
        }
        ladder_.fin0.push_back(x);
        ladder_.fin1.push_back(w);
        used_[fx] = used_[fw] = true;
        if (last) out_.push_back(ladder_);
        else extend(v0, v1, length);
        used_[fx] = used_[fw] = false;
        ladder_.fin0.pop_back();
        ladder_.fin1.pop_back();
        if (out_.size() >= options_.max_ladders) return;
      }
    }
  }

  const Gmap<3>& g_;
  Hex_complex::Cells edges_, faces_;
  std::vector<bool> used_;  // per face: on the ladder so far
  const Ladder_ends& ends_;
  const Ladder_options& options_;
  Ladder ladder_;
  std::vector<Ladder> out_;
};

}  // namespace

std::vector<Ladder> ladders(const Hex_complex& complex, const Ladder_ends& ends, const Ladder_options& options) {
  return Ladder_search(complex, ends, options).run();
}

}  // namespace hexcomb
