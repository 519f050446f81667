#include "layer_peeling.hpp"

#include "hexcomb/surface/chords.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <tuple>
#include <unordered_map>

namespace hexcomb {

namespace {

constexpr Vertex_id none = no_vertex;

// A quad's side as one number, 4q + k; next_[4q + k] is the side glued to it.
using Side = std::uint32_t;
std::size_t quad_of(Side s) { return s / 4; }
int side_of(Side s) { return static_cast<int>(s % 4); }

class Peeler {
 public:
  Peeler(const Quad_surface& s, const Peeling_options& options) : options_(options), quad_(s.quads().values()) {
    const std::size_t n = quad_.size();
    alive_.assign(n, 1);
    alive_count_ = n;
    next_.resize(4 * n);
    for (std::size_t q = 0; q < n; ++q)
      for (int k = 0; k < 4; ++k) {
        const Dart d = s.map().alpha(Quad_surface::dart(quad_at(q), 2 * k), 2);
        next_[4 * q + static_cast<std::size_t>(k)] = static_cast<Side>(
            4 * Quad_surface::quad_of(d).index() + static_cast<std::size_t>(Quad_surface::side_of(d)));
      }
    const Chords chords(s);
    const std::size_t c_count = chords.size();
    chord_.resize(2 * n);
    for (std::size_t q = 0; q < n; ++q) {
      const auto [a, b] = chords.chords_of_quad(quad_at(q));
      chord_[2 * q] = static_cast<std::uint32_t>(a);
      chord_[2 * q + 1] = static_cast<std::uint32_t>(b);
    }
    words_ = (c_count + 63) / 64;
    simple_.assign(words_, 0);
    length_.resize(c_count);
    start_.resize(c_count);
    count1_.assign(c_count, 0);
    for (std::size_t c = 0; c < c_count; ++c) {
      length_[c] = chords.length(c);
      start_[c] = chords.quad(c, 0).index();
      if (chords.self_intersections(c).empty()) simple_[c / 64] |= std::uint64_t{1} << (c % 64);
    }
    vertex_count_ = s.vertex_count();
    if (vertex_count_ * words_ * 64 > options_.max_side_bits) {
      reason_ = fmt::format("{} chords on {} vertices: too many side bits", c_count, vertex_count_);
      return;
    }
    side_bits();
    role_.assign(vertex_count_, 0);
    merge_.assign(vertex_count_, none);
    copy_.assign(vertex_count_, none);
    mark_.assign(vertex_count_, 0);
    quad_mark_.assign(n, 0);
    degree_.assign(vertex_count_, 0);
    for (const Quad& q : quad_)
      for (Vertex_id v : q) ++degree_[v];
  }

  Layer_peeling run() {
    Layer_peeling out;
    if (!reason_.empty()) {
      out.reason = reason_;
      return out;
    }
    while (reason_.empty() && alive_count_ > 6) peel_one(out);
    left(out);
    if (reason_.empty()) finish(out);
    out.reason = reason_;
    out.vertex_count = vertex_count_;
    return out;
  }

 private:
  bool bit(Vertex_id v, std::size_t c) const { return (bits_[v.index() * words_ + c / 64] >> (c % 64)) & 1; }
  bool is_simple(std::size_t c) const { return (simple_[c / 64] >> (c % 64)) & 1; }
  std::size_t side_size(std::size_t c, bool b) const { return b ? count1_[c] : alive_count_ - length_[c] - count1_[c]; }

  // Which side of every chord each vertex lies on, from vertex 0: an edge is
  // crossed by exactly one chord, so walking along it flips that chord's bit.
  // Every chord is a closed curve on a sphere, so the bits do not depend on
  // the path.  Then the quads with bit 1, for each simple chord.
  void side_bits() {
    const std::size_t n = quad_.size();
    std::vector<std::uint32_t> first(vertex_count_ + 1, 0);
    for (const Quad& q : quad_)
      for (Vertex_id v : q) first[v.index() + 1] += 2;  // the two sides of q at v
    for (std::size_t v = 0; v < vertex_count_; ++v) first[v + 1] += first[v];
    std::vector<std::pair<Vertex_id, std::uint32_t>> edges(first.back());  // (neighbour, chord) per quad side at v
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t q = 0; q < n; ++q)
      for (std::size_t k = 0; k < 4; ++k) {
        const Vertex_id u = quad_[q][k], v = quad_[q][(k + 1) % 4];
        const std::uint32_t c = chord_[2 * q + (k & 1)];
        edges[fill[u.index()]++] = {v, c};
        edges[fill[v.index()]++] = {u, c};
      }
    bits_.assign(vertex_count_ * words_, 0);
    Vertex_map<char> seen(vertex_count_, 0);
    std::vector<Vertex_id> queue{Vertex_id{0}};
    seen[Vertex_id{0}] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const Vertex_id u = queue[i];
      for (std::uint32_t e = first[u.index()]; e < first[u.index() + 1]; ++e) {
        const auto [v, c] = edges[e];
        if (seen[v]) continue;
        seen[v] = 1;
        std::copy_n(bits_.begin() + static_cast<std::ptrdiff_t>(u.index() * words_), words_,
                    bits_.begin() + static_cast<std::ptrdiff_t>(v.index() * words_));
        bits_[v.index() * words_ + c / 64] ^= std::uint64_t{1} << (c % 64);
        queue.push_back(v);
      }
    }
    for (std::size_t q = 0; q < n; ++q) add_sides(q, +1);
  }

  // Adds sign to count1_ of every simple chord not through quad q on whose
  // side 1 the quad lies (all four corners of a quad off a chord's strip are
  // on one side of it).
  void add_sides(std::size_t q, int sign) {
    const Vertex_id v = quad_[q][0];
    for (std::size_t w = 0; w < words_; ++w) {
      std::uint64_t m = bits_[v.index() * words_ + w] & simple_[w];
      for (std::uint32_t c : {chord_[2 * q], chord_[2 * q + 1]})
        if (c / 64 == w) m &= ~(std::uint64_t{1} << (c % 64));
      while (m) {
        const std::size_t c = 64 * w + static_cast<std::size_t>(std::countr_zero(m));
        count1_[c] = static_cast<std::size_t>(static_cast<long long>(count1_[c]) + sign);
        m &= m - 1;
      }
    }
  }

  // A copy of vertex like, which it replaces in every quad it is in.
  Vertex_id new_vertex(Vertex_id like) {
    const Vertex_id v = vertex_at(vertex_count_++);
    const std::size_t degree = degree_[like];
    degree_.push_back(degree);
    degree_[like] = 0;
    bits_.resize(vertex_count_ * words_);
    std::copy_n(bits_.begin() + static_cast<std::ptrdiff_t>(like.index() * words_), words_,
                bits_.begin() + static_cast<std::ptrdiff_t>(v.index() * words_));
    role_.push_back(0);
    merge_.push_back(none);
    copy_.push_back(none);
    mark_.push_back(0);
    return v;
  }

  // Peels the thinnest side of some simple chord that collapses, or sets reason_.
  void peel_one(Layer_peeling& out) {
    std::vector<std::tuple<std::size_t, std::uint32_t, bool>> candidates;  // (quads, chord, side)
    for (std::size_t w = 0; w < words_; ++w)
      for (std::uint64_t m = simple_[w]; m; m &= m - 1) {
        const std::size_t c = 64 * w + static_cast<std::size_t>(std::countr_zero(m));
        for (bool b : {false, true})
          if (side_size(c, b) > 0) candidates.emplace_back(side_size(c, b), static_cast<std::uint32_t>(c), b);
      }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [quads, c, b] : candidates) {
      if (out.hexes.size() + quads + 1 > options_.max_hexes) {
        reason_ = fmt::format("more than {} hexes", options_.max_hexes);
        return;
      }
      if (peel(out, c, b, quads)) return;
    }
    reason_ = fmt::format("no simple chord of the {}-quad surface left after {} layers collapses ({} sides tried)",
                          alive_count_, out.layers.size(), candidates.size());
  }

  struct Strip_step {
    std::size_t quad;
    Side collapsed;  // the side across the collapsed rail (in the thin side)
    Side kept;       // the side across the kept rail
  };

  // Collapses chord c onto side !b and lays its disk under side b, the
  // expected_quads of that side; false (nothing changed) when the collapse
  // would pinch the surface.
  bool peel(Layer_peeling& out, std::uint32_t c, bool b, std::size_t expected_quads) {
    const std::uint64_t strip_mark = ++stamp_, thin_mark = ++stamp_;
    const auto is_gone = [&](Vertex_id v) { return mark_[v] == strip_mark && role_[v] == -1; };
    // The strip in chord order, with the rungs merged from side b onto !b.
    std::vector<Strip_step> strip;
    const std::size_t q0 = start_[c];
    int k = chord_[2 * q0] == c ? 0 : 1;
    std::size_t q = q0;
    do {
      if (strip.size() > alive_count_) return false;
      quad_mark_[q] = strip_mark;
      const Quad& quad = quad_[q];
      const auto corner = [&](int i) { return quad[static_cast<std::size_t>((k + i) % 4)]; };
      // Corners k and k+3 are on one rail (side k+3 between them), k+1 and k+2 on the other.
      const bool left_collapses = bit(corner(0), c) == b;
      for (auto [left, right] : {std::pair{corner(0), corner(1)}, std::pair{corner(3), corner(2)}}) {
        const Vertex_id gone = left_collapses ? left : right;
        const Vertex_id kept = left_collapses ? right : left;
        if (mark_[kept] == strip_mark && role_[kept] == -1) return false;
        if (mark_[gone] == strip_mark && (role_[gone] == 1 || merge_[gone] != kept)) return false;
        mark_[kept] = mark_[gone] = strip_mark;
        role_[kept] = 1;
        role_[gone] = -1;
        merge_[gone] = kept;
      }
      const int collapsed_side = (k + (left_collapses ? 3 : 1)) % 4;
      const int kept_side = (k + (left_collapses ? 1 : 3)) % 4;
      strip.push_back({q, next_[4 * q + static_cast<std::size_t>(collapsed_side)],
                       next_[4 * q + static_cast<std::size_t>(kept_side)]});
      const Side exit = next_[4 * q + static_cast<std::size_t>((k + 2) % 4)];
      q = quad_of(exit);
      k = side_of(exit);
    } while (q != q0);
    // The rails must not touch the strip itself.
    for (const Strip_step& s : strip)
      if (quad_mark_[quad_of(s.collapsed)] == strip_mark || quad_mark_[quad_of(s.kept)] == strip_mark) return false;

    // The thin side: every quad reached from the collapsed rail off the strip.
    std::vector<std::size_t> thin;
    const auto reach = [&](std::size_t r) {
      if (quad_mark_[r] == strip_mark || quad_mark_[r] == thin_mark) return;
      quad_mark_[r] = thin_mark;
      thin.push_back(r);
    };
    for (const Strip_step& s : strip) reach(quad_of(s.collapsed));
    for (std::size_t i = 0; i < thin.size() && thin.size() <= expected_quads; ++i)
      for (std::size_t j = 0; j < 4; ++j) reach(quad_of(next_[4 * thin[i] + j]));
    if (thin.size() != expected_quads) return false;
    // A quad of the thin side touching the rail twice must not have two
    // corners merged onto one vertex (its hex would be degenerate).
    for (std::size_t t : thin)
      for (std::size_t x = 0; x < 4; ++x)
        for (std::size_t y = x + 1; y < 4; ++y)
          if (is_gone(quad_[t][x]) && is_gone(quad_[t][y]) && merge_[quad_[t][x]] == merge_[quad_[t][y]]) return false;
    // No vertex of the kept rail may be left in fewer than three quads: the
    // surface would not be 3-connected, and no valid mesh is bounded by one
    // (a collapse of that kind can still lead to a valid whole, but peeling
    // checks nothing on the way, and the core it may leave must be meshable).
    std::unordered_map<Vertex_id, std::size_t> on_strip, after;
    for (const Strip_step& st : strip)
      for (Vertex_id v : quad_[st.quad]) ++on_strip[v];
    for (const auto& [v, n] : on_strip) after[is_gone(v) ? merge_[v] : v] += degree_[v] - n;
    for (const auto& [v, n] : after)
      if (n < 3) return false;

    // Commit: the layer's hexes on a copy of the thin side, whose rail
    // vertices are merged onto the kept rail and whose others are new
    // (interior from here on); the copy replaces the thin side, the strip
    // goes with its rails glued, and the chords through it get shorter.
    for (std::size_t t : thin) {
      Hex h{};
      for (std::size_t j = 0; j < 4; ++j) {
        const Vertex_id v = quad_[t][j];
        if (is_gone(v)) {
          h[j] = merge_[v];
        } else {
          if (mark_[v] != thin_mark) {
            mark_[v] = thin_mark;
            copy_[v] = new_vertex(v);
          }
          h[j] = copy_[v];
        }
        h[j + 4] = v;
      }
      out.hexes.push_back(h);
      quad_[t] = {h[0], h[1], h[2], h[3]};
    }
    for (const Strip_step& st : strip)
      for (Vertex_id v : quad_[st.quad]) --degree_[v];
    for (const Strip_step& st : strip)
      for (Vertex_id v : quad_[st.quad])
        if (is_gone(v) && degree_[v] != 0) {
          degree_[merge_[v]] += degree_[v];
          degree_[v] = 0;
        }
    out.layers.push_back({alive_count_, strip.size(), thin.size()});
    simple_[c / 64] &= ~(std::uint64_t{1} << (c % 64));
    for (const Strip_step& s : strip) {
      next_[s.collapsed] = s.kept;
      next_[s.kept] = s.collapsed;
      add_sides(s.quad, -1);
      alive_[s.quad] = 0;
      const std::uint32_t other = chord_[2 * s.quad] == c ? chord_[2 * s.quad + 1] : chord_[2 * s.quad];
      --length_[other];
      // The collapsed neighbour is on the other chord's strip (it is across
      // a rail side, which that chord crosses), and it stays.
      if (start_[other] == s.quad) start_[other] = quad_of(s.collapsed);
    }
    alive_count_ -= strip.size();
    return true;
  }

  // The surface left, on compact ids: left.quads in ids 0..n-1, ids[v] the
  // id of vertex v in the hexes.
  void left(Layer_peeling& out) const {
    Quad_soup& soup = out.left;
    Vertex_map<Vertex_id> compact(vertex_count_, none);
    for (std::size_t q = 0; q < quad_.size(); ++q) {
      if (!alive_[q]) continue;
      Quad g{};
      for (std::size_t j = 0; j < 4; ++j) {
        const Vertex_id v = quad_[q][j];
        if (compact[v] == none) {
          compact[v] = vertex_at(out.left_ids.size());
          out.left_ids.push_back(v);
        }
        g[j] = compact[v];
      }
      soup.quads.push_back(g);
    }
    soup.vertex_count = out.left_ids.size();
  }

  void finish(Layer_peeling& out) {
    std::optional<Hex> h;
    try {
      h = cube_hex(Quad_surface::from_soup(out.left));
    } catch (const Surface_error&) {
    }
    if (!h) {
      reason_ = fmt::format("the 6 quads left after {} layers are not a cube", out.layers.size());
      return;
    }
    for (Vertex_id& v : *h) v = out.left_ids[v];
    out.hexes.push_back(*h);
  }

  const Peeling_options& options_;
  // The quads, sides (4q + k) and chord segments (2q + s) by the surface's
  // quad numbers as plain integers: the peeler's own arithmetic on them.
  std::vector<Quad> quad_;
  std::vector<char> alive_;
  std::size_t alive_count_ = 0;
  std::vector<Side> next_;
  std::vector<std::uint32_t> chord_;  // 2q + (k mod 2): the chord through side k of quad q
  std::size_t words_ = 0;
  std::vector<std::uint64_t> simple_;  // the simple chords not yet peeled, as a bit set
  std::vector<std::size_t> length_, start_, count1_;
  std::size_t vertex_count_ = 0;
  Vertex_map<std::size_t> degree_;   // quads at each vertex of the surface (0 off it)
  std::vector<std::uint64_t> bits_;  // words_ per vertex: bit c set when the vertex is on side 1 of chord c
  // Per-vertex and per-quad scratch of one peel, valid where the mark is current.
  Vertex_map<std::int8_t> role_;  // 1 kept rail, -1 collapsed rail
  Vertex_map<Vertex_id> merge_, copy_;
  Vertex_map<std::uint64_t> mark_;
  std::vector<std::uint64_t> quad_mark_;
  std::uint64_t stamp_ = 0;
  std::string reason_;
};

}  // namespace

std::optional<Hex> cube_hex(const Quad_surface& s) {
  if (s.quad_count() != 6 || s.vertex_count() != 8) return std::nullopt;
  const Quad& b = s.quads()[Quad_index(0)];
  Hex h{};
  // Reference face 0 is (0,3,2,1) outward.
  h[0] = b[0];
  h[3] = b[1];
  h[2] = b[2];
  h[1] = b[3];
  for (std::size_t i = 0; i < 4; ++i) {
    // The corner above h[i]: its neighbour that is not on the bottom quad.
    const Vertex_id v = h[i];
    Vertex_id up = none;
    for (Quad_index q : s.quads_around(v)) {
      const Quad& quad = s.quads()[q];
      for (std::size_t k = 0; k < 4; ++k)
        if (quad[k] == v)
          for (std::size_t step : {1, 3}) {
            const Vertex_id w = quad[(k + step) % 4];
            if (std::find(b.begin(), b.end(), w) == b.end()) up = w;
          }
    }
    if (up == none) return std::nullopt;
    h[4 + i] = up;
  }
  return h;
}

Layer_peeling peel_layers(const Quad_surface& surface, const Peeling_options& options) {
  return Peeler(surface, options).run();
}

std::vector<Surface_insertion> insertions_of(const Layer_peeling& peeling) {
  std::vector<Surface_insertion> out;
  for (auto layer = peeling.layers.rbegin(); layer != peeling.layers.rend(); ++layer) {
    Surface_insertion rec;
    rec.kind = Surface_insertion::Kind::peel;
    rec.quads = layer->quads;
    rec.chord_length = layer->chord_length;
    rec.layer_hexes = layer->hexes;
    out.push_back(rec);
  }
  return out;
}

}  // namespace hexcomb
