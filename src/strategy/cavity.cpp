#include "cavity.hpp"

#include <algorithm>
#include <stdexcept>

namespace hexcomb {

namespace {

constexpr std::array<std::array<int, 4>, 6> faces_of_hex{{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
constexpr std::array<std::array<int, 2>, 12> edges_of_hex{{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

std::uint8_t face_mask(int i) {
  std::uint8_t m = 0;
  for (int c : faces_of_hex[static_cast<std::size_t>(i)]) m = static_cast<std::uint8_t>(m | (1u << c));
  return m;
}

// One glued-face pattern per move type, on the hex's corners.  Faces are
// listed so that each shares an edge with an earlier one: the embedding
// walks the cavity from the first.
struct Pattern {
  std::vector<int> faces;     // hex faces glued onto the cavity
  std::vector<int> link;      // for faces[i], i > 0: the side j of it whose corners are already mapped
  std::vector<int> covered;   // corners whose three faces are all glued
  std::vector<int> free_faces;  // the other faces, which become cavity faces
  std::uint8_t glued_mask = 0;  // bit i: hex face i is glued
};

Pattern make_pattern(std::vector<int> glued) {
  Pattern p;
  p.faces = glued;
  std::uint8_t mapped = 0;
  for (std::size_t i = 0; i < glued.size(); ++i) {
    const auto& f = faces_of_hex[static_cast<std::size_t>(glued[i])];
    if (i == 0) p.link.push_back(-1);
    else {
      int side = -1;
      for (int j = 0; j < 4 && side < 0; ++j)
        if ((mapped >> f[static_cast<std::size_t>(j)] & 1u) && (mapped >> f[static_cast<std::size_t>((j + 1) % 4)] & 1u)) side = j;
      if (side < 0) throw std::logic_error("move pattern not edge-connected");
      p.link.push_back(side);
    }
    mapped = static_cast<std::uint8_t>(mapped | face_mask(glued[i]));
    p.glued_mask = static_cast<std::uint8_t>(p.glued_mask | (1u << glued[i]));
  }
  for (int c = 0; c < 8; ++c) {
    int n = 0;
    for (int g : glued)
      if (face_mask(g) >> c & 1u) ++n;
    if (n == 3) p.covered.push_back(c);
  }
  for (int f = 0; f < 6; ++f)
    if (!(p.glued_mask >> f & 1u)) p.free_faces.push_back(f);
  return p;
}

// Hex faces: 0 bottom, 1 top, 2 front (edge 0-1), 3 right, 4 back, 5 left.
const std::array<Pattern, 7>& patterns() {
  static const std::array<Pattern, 7> p{
      make_pattern({0}),                 // face
      make_pattern({0, 2}),              // domino: bottom and front share edge 0-1
      make_pattern({0, 2, 5}),           // corner: the three faces at corner 0
      make_pattern({0, 2, 1}),           // strip: bottom, front, top
      make_pattern({0, 2, 5, 1}),        // wedge: all but right and back (around edge 0-4)
      make_pattern({0, 2, 3, 4, 5}),     // cap: all but top
      make_pattern({0, 2, 3, 4, 5, 1}),  // close
  };
  return p;
}

const std::array<bool, 256>& cell_masks() {
  static const std::array<bool, 256> t = [] {
    std::array<bool, 256> m{};
    for (int c = 0; c < 8; ++c) m[1u << c] = true;
    for (auto e : edges_of_hex) m[(1u << e[0]) | (1u << e[1])] = true;
    for (int f = 0; f < 6; ++f) m[face_mask(f)] = true;
    return m;
  }();
  return t;
}

bool is_placeholder(Vertex_id v) { return v >= Move::new_vertex; }

int bit_count(std::uint8_t m) {
  static constexpr std::array<std::uint8_t, 16> nibble{0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  return nibble[m & 15u] + nibble[m >> 4];
}

}  // namespace

const std::array<std::array<int, 4>, 6>& hex_faces() { return faces_of_hex; }
bool is_hex_cell_mask(std::uint8_t m) { return cell_masks()[m]; }

int glued_face_count(Move_type t) {
  switch (t) {
    case Move_type::face: return 1;
    case Move_type::domino: return 2;
    case Move_type::corner:
    case Move_type::strip: return 3;
    case Move_type::wedge: return 4;
    case Move_type::cap: return 5;
    case Move_type::close: return 6;
  }
  return 0;
}

int first_face_rotations(Move_type t) {
  return (t == Move_type::face || t == Move_type::cap || t == Move_type::close) ? 1 : 4;
}

const char* to_string(Move_type t) {
  switch (t) {
    case Move_type::face: return "face";
    case Move_type::domino: return "domino";
    case Move_type::corner: return "corner";
    case Move_type::strip: return "strip";
    case Move_type::wedge: return "wedge";
    case Move_type::cap: return "cap";
    case Move_type::close: return "close";
  }
  return "?";
}

Cavity::Cavity(const std::vector<Quad>& faces, std::size_t vertex_count, const std::vector<Hex>& placed)
    : next_vertex_(vertex_count) {
  out_.resize(vertex_count);
  hexes_at_.resize(vertex_count);
  for (const Quad& q : faces) {
    for (Vertex_id v : q)
      if (v.index() >= vertex_count) throw std::invalid_argument("Cavity: vertex id out of range");
    add_face(q);
  }
  for (const Hex& h : placed) {
    for (Vertex_id v : h) {
      if (v.index() >= vertex_count) throw std::invalid_argument("Cavity: vertex id out of range");
      hexes_at_[v].push_back(static_cast<std::uint32_t>(hexes_.size()));
    }
    hexes_.push_back(h);
  }
}

void Cavity::touch_vertex(Vertex_id v) {
  if (!out_.contains(v)) {
    out_.resize(v.index() + 1);
    hexes_at_.resize(v.index() + 1);
  }
}

void Cavity::add_face(const Quad& q) {
  const auto f = static_cast<std::uint32_t>(faces_.size());
  faces_.push_back(q);
  alive_.push_back(1);
  ++alive_count_;
  for (int i = 0; i < 4; ++i) {
    touch_vertex(q[static_cast<std::size_t>(i)]);
    out_[q[static_cast<std::size_t>(i)]].push_back({q[static_cast<std::size_t>((i + 1) % 4)], f});
  }
}

void Cavity::remove_face(std::uint32_t f) {
  const Quad& q = faces_[f];
  for (Vertex_id u : q) {
    auto& o = out_[u];
    for (std::size_t k = 0; k < o.size(); ++k)
      if (o[k].face == f) {
        o[k] = o.back();
        o.pop_back();
        break;
      }
  }
  alive_[f] = 0;
  --alive_count_;
}

void Cavity::revive_face(std::uint32_t f) {
  const Quad& q = faces_[f];
  for (int i = 0; i < 4; ++i) out_[q[static_cast<std::size_t>(i)]].push_back({q[static_cast<std::size_t>((i + 1) % 4)], f});
  alive_[f] = 1;
  ++alive_count_;
}

std::vector<Quad> Cavity::alive_faces() const {
  std::vector<Quad> r;
  r.reserve(alive_count_);
  for (std::size_t f = 0; f < faces_.size(); ++f)
    if (alive_[f]) r.push_back(faces_[f]);
  return r;
}

std::vector<std::uint32_t> Cavity::alive_face_ids() const {
  std::vector<std::uint32_t> r;
  r.reserve(alive_count_);
  for (std::size_t f = 0; f < faces_.size(); ++f)
    if (alive_[f]) r.push_back(static_cast<std::uint32_t>(f));
  return r;
}

std::uint32_t Cavity::face_of_edge(Vertex_id u, Vertex_id v) const {
  if (!out_.contains(u)) return npos;
  for (const Edge_out& e : out_[u])
    if (e.to == v) return e.face;
  return npos;
}

const std::vector<Cavity::Edge_out>& Cavity::edges_out(Vertex_id v) const {
  static const std::vector<Edge_out> none;
  return out_.contains(v) ? out_[v] : none;
}

const std::vector<std::uint32_t>& Cavity::hexes_at(Vertex_id v) const {
  static const std::vector<std::uint32_t> none;
  return hexes_at_.contains(v) ? hexes_at_[v] : none;
}

bool Cavity::embed(Move_type t, std::uint32_t seed, int rotation, Move& m) const {
  const Pattern& p = patterns()[static_cast<std::size_t>(t)];
  constexpr Vertex_id unset = no_vertex;
  std::array<Vertex_id, 8> map;
  map.fill(unset);
  std::array<std::uint32_t, 6> glued{};
  const Quad& q = faces_[seed];
  const auto& f0 = faces_of_hex[static_cast<std::size_t>(p.faces[0])];
  for (int i = 0; i < 4; ++i) map[static_cast<std::size_t>(f0[static_cast<std::size_t>(i)])] = q[static_cast<std::size_t>((i + rotation) % 4)];
  glued[0] = seed;
  // The covered corners of the first face are known now: fail early.
  for (int c : p.covered)
    if (map[static_cast<std::size_t>(c)] != unset && degree(map[static_cast<std::size_t>(c)]) != 3) return false;
  for (std::size_t i = 1; i < p.faces.size(); ++i) {
    const auto& f = faces_of_hex[static_cast<std::size_t>(p.faces[i])];
    const int j = p.link[i];
    const Vertex_id a = map[static_cast<std::size_t>(f[static_cast<std::size_t>(j)])];
    const Vertex_id b = map[static_cast<std::size_t>(f[static_cast<std::size_t>((j + 1) % 4)])];
    const std::uint32_t g = face_of_edge(a, b);
    if (g == npos) return false;
    const Quad& gq = faces_[g];
    int pos = 0;
    while (gq[static_cast<std::size_t>(pos)] != a) ++pos;
    for (int k = 0; k < 4; ++k) {
      const auto c = static_cast<std::size_t>(f[static_cast<std::size_t>((j + k) % 4)]);
      const Vertex_id v = gq[static_cast<std::size_t>((pos + k) % 4)];
      if (map[c] == unset) map[c] = v;
      else if (map[c] != v) return false;
    }
    glued[i] = g;
  }
  // (b) a corner that becomes interior has exactly its three hex faces around it.
  for (int c : p.covered)
    if (degree(map[static_cast<std::size_t>(c)]) != 3) return false;
  // (a) eight distinct vertices.
  std::size_t fresh = 0;
  for (int c = 0; c < 8; ++c) {
    auto& v = map[static_cast<std::size_t>(c)];
    if (v == unset) {
      v = shifted(Move::new_vertex, fresh++);
      continue;
    }
    for (int d = 0; d < c; ++d)
      if (map[static_cast<std::size_t>(d)] == v) return false;
  }
  m.type = t;
  m.face_count = static_cast<std::uint8_t>(p.faces.size());
  m.faces.fill(npos);
  std::copy(glued.begin(), glued.begin() + static_cast<std::ptrdiff_t>(p.faces.size()), m.faces.begin());
  std::sort(m.faces.begin(), m.faces.begin() + m.face_count);
  for (int c = 0; c < 8; ++c) m.hex[static_cast<std::size_t>(c)] = map[static_cast<std::size_t>(c)];
  return true;
}

bool Cavity::check_new_faces(const Move& m, const std::array<Quad, 5>& nf, int count) const {
  auto is_glued = [&](std::uint32_t f) {
    for (int i = 0; i < m.face_count; ++i)
      if (m.faces[static_cast<std::size_t>(i)] == f) return true;
    return false;
  };
  corner_mask_.resize(faces_.size(), 0);
  for (int i = 0; i < count; ++i) {
    const Quad& q = nf[static_cast<std::size_t>(i)];
    // A directed edge between old vertices must not survive on an unglued face.
    for (int k = 0; k < 4; ++k) {
      const Vertex_id u = q[static_cast<std::size_t>(k)], v = q[static_cast<std::size_t>((k + 1) % 4)];
      if (is_placeholder(u) || is_placeholder(v)) continue;
      const std::uint32_t g = face_of_edge(u, v);
      if (g != npos && !is_glued(g)) return false;
    }
    // Faces sharing two or more vertices with q: at most two, along an edge of
    // both.  Each face's corners of q are gathered in a byte per face slot
    // (zero again before returning), not by a search among the faces seen.
    touched_.clear();
    for (int k = 0; k < 4; ++k) {
      const Vertex_id u = q[static_cast<std::size_t>(k)];
      if (is_placeholder(u)) continue;
      for (const Edge_out& e : out_[u]) {
        if (is_glued(e.face)) continue;
        if (corner_mask_[e.face] == 0) touched_.push_back(e.face);
        corner_mask_[e.face] = static_cast<std::uint8_t>(corner_mask_[e.face] | (1u << k));
      }
    }
    bool ok = true;
    for (std::uint32_t f : touched_) {
      const std::uint8_t mk = corner_mask_[f];
      corner_mask_[f] = 0;
      if (!ok) continue;
      const int c = bit_count(mk);
      if (c >= 3 || mk == 0b0101 || mk == 0b1010) {  // three corners, or opposite ones
        ok = false;
      } else if (c == 2) {
        int k = 0;
        while (!((mk >> k) & 1u) || !((mk >> ((k + 1) % 4)) & 1u)) ++k;
        const Vertex_id u = q[static_cast<std::size_t>(k)], v = q[static_cast<std::size_t>((k + 1) % 4)];
        // Consecutive in q; the other face must hold the reverse edge v -> u.
        ok = face_of_edge(v, u) == f;
      }
    }
    if (!ok) return false;
  }
  return true;
}

bool Cavity::fits_placed_hexes(const Hex& h, std::uint8_t glued_mask) const {
  std::array<std::uint32_t, 64> seen;
  std::size_t n_seen = 0;
  for (int c = 0; c < 8; ++c) {
    const Vertex_id u = h[static_cast<std::size_t>(c)];
    if (is_placeholder(u) || !hexes_at_.contains(u)) continue;
    for (std::uint32_t gi : hexes_at_[u]) {
      bool done = false;
      for (std::size_t s = 0; s < n_seen && !done; ++s) done = seen[s] == gi;
      if (done) continue;
      if (n_seen < seen.size()) seen[n_seen++] = gi;
      const Hex& g = hexes_[gi];
      std::uint8_t mh = 0, mg = 0;
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b)
          if (h[static_cast<std::size_t>(a)] == g[static_cast<std::size_t>(b)]) {
            mh = static_cast<std::uint8_t>(mh | (1u << a));
            mg = static_cast<std::uint8_t>(mg | (1u << b));
          }
      if (!cell_masks()[mh] || !cell_masks()[mg]) return false;
      const int size = bit_count(mh);
      if (size == 2) {
        int a = 0;
        while (!((mh >> a) & 1u)) ++a;
        int b = a + 1;
        while (!((mh >> b) & 1u)) ++b;
        const Vertex_id x = h[static_cast<std::size_t>(a)], y = h[static_cast<std::size_t>(b)];
        if (face_of_edge(x, y) == npos && face_of_edge(y, x) == npos) return false;
      } else if (size == 4) {
        bool glued = false;
        for (int f = 0; f < 6 && !glued; ++f) glued = (glued_mask >> f & 1u) && face_mask(f) == mh;
        if (!glued) return false;
      }
    }
  }
  return true;
}

std::uint8_t Cavity::cavity_face_mask(const Hex& h) const {
  std::uint8_t mask = 0;
  for (int f = 0; f < 6; ++f) {
    const auto& c = faces_of_hex[static_cast<std::size_t>(f)];
    const std::uint32_t g = face_of_edge(h[static_cast<std::size_t>(c[0])], h[static_cast<std::size_t>(c[1])]);
    if (g == npos) continue;
    const Quad& q = faces_[g];
    int pos = 0;
    while (q[static_cast<std::size_t>(pos)] != h[static_cast<std::size_t>(c[0])]) ++pos;
    if (q[static_cast<std::size_t>((pos + 2) % 4)] == h[static_cast<std::size_t>(c[2])] &&
        q[static_cast<std::size_t>((pos + 3) % 4)] == h[static_cast<std::size_t>(c[3])])
      mask = static_cast<std::uint8_t>(mask | (1u << f));
  }
  return mask;
}

bool Cavity::are_independent(const Move& a, const Move& b) const {
  auto is_b_vertex = [&](Vertex_id v) {
    for (Vertex_id w : b.hex)
      if (w == v && !is_placeholder(w)) return true;
    return false;
  };
  for (Vertex_id u : a.hex) {
    if (is_placeholder(u)) continue;
    if (is_b_vertex(u)) return false;
    for (const Edge_out& e : out_[u])
      for (Vertex_id v : faces_[e.face])
        if (is_b_vertex(v)) return false;
  }
  return true;
}

bool Cavity::passes_checks(const Move& m) const {
  const Pattern& p = patterns()[static_cast<std::size_t>(m.type)];
  std::array<Quad, 5> nf;
  int count = 0;
  for (int free_face : p.free_faces) {
    const auto& c = faces_of_hex[static_cast<std::size_t>(free_face)];
    nf[static_cast<std::size_t>(count++)] = {m.hex[static_cast<std::size_t>(c[0])], m.hex[static_cast<std::size_t>(c[3])],
                                             m.hex[static_cast<std::size_t>(c[2])], m.hex[static_cast<std::size_t>(c[1])]};
  }
  return check_new_faces(m, nf, count) && fits_placed_hexes(m.hex, p.glued_mask);
}

bool Cavity::try_move(Move_type t, std::uint32_t seed, int rotation, Move& m) const {
  if (seed >= faces_.size() || !alive_[seed] || rotation < 0 || rotation > 3) return false;
  if (t == Move_type::close && alive_count_ != 6) return false;
  return embed(t, seed, rotation, m) && passes_checks(m);
}

void Cavity::moves(std::vector<Move>& out, int max_face_delta) const {
  out.clear();
  const bool closing = alive_count_ == 6;
  std::vector<Move> rejected;
  for (int ti = 0; ti < 7; ++ti) {
    const auto t = static_cast<Move_type>(ti);
    if (t == Move_type::close && !closing) continue;
    if (6 - 2 * glued_face_count(t) > max_face_delta) continue;
    const std::size_t first_of_type = out.size();
    rejected.clear();
    const int rotations = first_face_rotations(t);
    for (std::uint32_t f = 0; f < faces_.size(); ++f) {
      if (!alive_[f]) continue;
      for (int r = 0; r < rotations; ++r) {
        Move m;
        if (!embed(t, f, r, m)) continue;
        // Symmetries of the pattern find the same move several times, the
        // same hex each time: checked once, kept or not.
        const auto same = [&](const Move& o) { return o.same_faces(m); };
        if (std::any_of(out.begin() + static_cast<std::ptrdiff_t>(first_of_type), out.end(), same) ||
            std::any_of(rejected.begin(), rejected.end(), same))
          continue;
        if (passes_checks(m)) out.push_back(m);
        else
          rejected.push_back(m);
      }
      if (t == Move_type::close) break;  // one embedding of the closing hex suffices
    }
  }
}

void Cavity::apply(const Move& m) {
  const Pattern& p = patterns()[static_cast<std::size_t>(m.type)];
  Hex h = m.hex;
  std::uint8_t fresh = 0;
  for (Vertex_id& v : h)
    if (is_placeholder(v)) {
      v = shifted(vertex_at(next_vertex_), v.index() - Move::new_vertex.index());
      ++fresh;
    }
  Step s;
  s.glued = m.face_count;
  s.faces = m.faces;
  s.new_vertices = fresh;
  s.new_faces = static_cast<std::uint8_t>(p.free_faces.size());
  next_vertex_ += fresh;
  touch_vertex(vertex_at(next_vertex_ - 1));
  for (int i = 0; i < m.face_count; ++i) remove_face(m.faces[static_cast<std::size_t>(i)]);
  for (int free_face : p.free_faces) {
    const auto& c = faces_of_hex[static_cast<std::size_t>(free_face)];
    add_face({h[static_cast<std::size_t>(c[0])], h[static_cast<std::size_t>(c[3])], h[static_cast<std::size_t>(c[2])],
              h[static_cast<std::size_t>(c[1])]});
  }
  const auto hi = static_cast<std::uint32_t>(hexes_.size());
  hexes_.push_back(h);
  for (Vertex_id v : h) hexes_at_[v].push_back(hi);
  history_.push_back(s);
}

void Cavity::undo() {
  const Step s = history_.back();
  history_.pop_back();
  for (Vertex_id v : hexes_.back()) hexes_at_[v].pop_back();
  hexes_.pop_back();
  for (int i = 0; i < s.new_faces; ++i) {
    const auto f = static_cast<std::uint32_t>(faces_.size() - 1);
    remove_face(f);
    faces_.pop_back();
    alive_.pop_back();
  }
  for (int i = s.glued - 1; i >= 0; --i) revive_face(s.faces[static_cast<std::size_t>(i)]);
  next_vertex_ -= s.new_vertices;
}

}  // namespace hexcomb
