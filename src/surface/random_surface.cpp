#include "hexcomb/surface/random_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace hexcomb {

namespace {

// Reproducible across standard libraries: mt19937_64's output is specified,
// the distributions of <random> are not, so bounded draws are done here.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, n), n > 0, up to a bias of n / 2^64.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
  bool coin() { return (engine_() >> 63) != 0; }

 private:
  std::mt19937_64 engine_;
};

// The set of quad diagonals, open addressing with linear probing: the
// generator does a few lookups per step, and node-based sets made those the
// bulk of its time.  Keys are pair_key values (never 0).
class Diagonal_set {
 public:
  void reserve(std::size_t n) {
    if (4 * n > slots_.size()) rebuild(4 * n);
  }
  bool contains(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (slots_[i] == key) return true;
      if (slots_[i] == empty) return false;
    }
  }
  // key must be absent.
  void insert(std::uint64_t key) {
    if (2 * (size_ + tombstones_ + 1) > slots_.size()) rebuild(4 * (size_ + 1));
    std::size_t i = slot(key);
    while (slots_[i] != empty && slots_[i] != tombstone) i = (i + 1) & mask_;
    if (slots_[i] == tombstone) --tombstones_;
    slots_[i] = key;
    ++size_;
  }
  void erase(std::uint64_t key) {
    for (std::size_t i = slot(key); slots_[i] != empty; i = (i + 1) & mask_)
      if (slots_[i] == key) {
        slots_[i] = tombstone;
        --size_;
        ++tombstones_;
        return;
      }
  }

 private:
  static constexpr std::uint64_t empty = 0, tombstone = ~std::uint64_t{0};
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void rebuild(std::size_t at_least) {
    std::size_t capacity = 16;
    int bits = 4;
    while (capacity < at_least) capacity *= 2, ++bits;
    std::vector<std::uint64_t> old = std::move(slots_);
    slots_.assign(capacity, empty);
    mask_ = capacity - 1;
    shift_ = 64 - bits;
    size_ = tombstones_ = 0;
    for (std::uint64_t key : old)
      if (key != empty && key != tombstone) insert(key);
  }

  std::vector<std::uint64_t> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0, tombstones_ = 0;
};

// A quad sphere as half-edges: half-edge h = 4q + c runs from corner c of quad
// q to corner c+1, so next/prev are arithmetic and only the twins are stored.
// The set of quad diagonals (pairs of opposite corners) is kept up to date:
// while it has no repeated pair the surface is 3-connected.
class Growing_sphere {
 public:
  explicit Growing_sphere(const Quad_soup& start) : quads_(start.quads.values()), vertex_count_(start.vertex_count) {
    degree_.assign(vertex_count_, 0);
    twin_.assign(4 * quads_.size(), 0);
    std::unordered_map<std::uint64_t, std::uint32_t> directed;
    for (std::uint32_t h = 0; h < twin_.size(); ++h) {
      ++degree_[origin(h)];
      directed.emplace(directed_key(origin(h), target(h)), h);
    }
    for (std::uint32_t h = 0; h < twin_.size(); ++h) twin_[h] = directed.at(directed_key(target(h), origin(h)));
    diagonals_.reserve(2 * quads_.size());
    for (std::size_t q = 0; q < quads_.size(); ++q)
      for (int c = 0; c < 2; ++c) diagonals_.insert(undirected_key(quads_[q][c], quads_[q][c + 2]));
  }

  void reserve(std::size_t quads) {
    quads_.reserve(quads);
    twin_.reserve(4 * quads);
    degree_.reserve(quads + 2);
    diagonals_.reserve(2 * quads);
  }

  std::size_t quad_count() const { return quads_.size(); }
  std::size_t half_edge_count() const { return twin_.size(); }
  std::uint32_t degree(Vertex_id v) const { return degree_[v]; }
  Vertex_id origin(std::uint32_t h) const { return quads_[h / 4][h % 4]; }
  Vertex_id target(std::uint32_t h) const { return quads_[h / 4][(h + 1) % 4]; }
  static std::uint32_t prev(std::uint32_t h) { return h - h % 4 + (h + 3) % 4; }
  // The next half-edge leaving origin(h), one quad further around the vertex.
  std::uint32_t next_out(std::uint32_t h) const { return twin_[prev(h)]; }
  bool is_diagonal(Vertex_id a, Vertex_id b) const { return diagonals_.contains(undirected_key(a, b)); }

  // The half-edge s steps around origin(h0) from h0.
  std::uint32_t turn(std::uint32_t h0, std::size_t s) const {
    for (std::size_t t = 0; t < s; ++t) h0 = next_out(h0);
    return h0;
  }

  // Splits v = origin(h0) along the edges of h0 and hs = turn(h0, s): the s
  // quads between them move to a new vertex v', and the quad (v, n_i, v', n_j)
  // fills the gap.  Requires 1 <= s <= deg(v) - 1.
  void split_vertex(std::uint32_t h0, std::size_t s) {
    const Vertex_id v = origin(h0);
    const std::uint32_t hs = turn(h0, s);
    const Vertex_id ni = target(h0), nj = target(hs);
    const Vertex_id w = vertex_at(vertex_count_++);
    std::uint32_t h = h0, last = h0;
    for (std::size_t t = 0; t < s; ++t) {
      const std::size_t q = h / 4, c = h % 4;
      const Vertex_id opposite = quads_[q][(c + 2) % 4];
      diagonals_.erase(undirected_key(v, opposite));
      diagonals_.insert(undirected_key(w, opposite));
      quads_[q][c] = w;
      last = h;
      h = next_out(h);
    }
    const std::uint32_t n = static_cast<std::uint32_t>(4 * quads_.size());
    quads_.push_back({v, ni, w, nj});
    twin_.resize(twin_.size() + 4);
    link(n + 0, twin_[h0]);  // v -> n_i, against the fan that stays at v
    link(n + 1, h0);         // n_i -> v'
    link(n + 2, prev(last)); // v' -> n_j
    link(n + 3, hs);         // n_j -> v
    degree_.push_back(static_cast<std::uint32_t>(s + 1));
    degree_[v] = static_cast<std::uint32_t>(degree_[v] - s + 1);
    ++degree_[ni];
    ++degree_[nj];
    diagonals_.insert(undirected_key(v, w));
    diagonals_.insert(undirected_key(ni, nj));
  }

  // Replaces quad q by a smaller copy of itself joined to it by a ring of four
  // quads (a cube inserted into the face): +4 quads, new vertices of degree 3.
  void refine_quad(std::size_t q) {
    const Quad outer = quads_[q];
    Quad inner;
    for (Vertex_id& v : inner) v = vertex_at(vertex_count_++);
    for (int c = 0; c < 2; ++c) diagonals_.erase(undirected_key(outer[c], outer[c + 2]));
    for (int c = 0; c < 2; ++c) diagonals_.insert(undirected_key(inner[c], inner[c + 2]));
    const std::uint32_t first = static_cast<std::uint32_t>(4 * quads_.size());
    const auto ring = [first](std::size_t i) { return static_cast<std::uint32_t>(first + 4 * (i % 4)); };
    std::array<std::uint32_t, 4> outside;
    for (std::size_t i = 0; i < 4; ++i) outside[i] = twin_[4 * q + i];
    twin_.resize(twin_.size() + 16);
    quads_[q] = inner;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::size_t j = (i + 1) % 4;
      quads_.push_back({outer[i], outer[j], inner[j], inner[i]});
      link(ring(i) + 0, outside[i]);
      link(ring(i) + 1, ring(i + 1) + 3);
      link(ring(i) + 2, static_cast<std::uint32_t>(4 * q + i));
      diagonals_.insert(undirected_key(outer[i], inner[j]));
      diagonals_.insert(undirected_key(outer[j], inner[i]));
      ++degree_[outer[i]];
      degree_.push_back(3);
    }
  }

  Quad_soup release(std::string name) && {
    Quad_soup soup;
    soup.name = std::move(name);
    soup.vertex_count = vertex_count_;
    soup.quads = Quad_map<Quad>(std::move(quads_));
    return soup;
  }

 private:
  void link(std::uint32_t a, std::uint32_t b) {
    twin_[a] = b;
    twin_[b] = a;
  }

  std::vector<Quad> quads_;
  std::size_t vertex_count_;
  std::vector<std::uint32_t> twin_;
  Vertex_map<std::uint32_t> degree_;
  Diagonal_set diagonals_;
};

// Splits quad q = (a, b, c, d) into (a, b, c, x) and (a, x, c, d) with a new
// degree-2 vertex x.
void split_quad_with_degree_two_vertex(Quad_soup& soup, Quad_index q) {
  const Quad old = soup.quads[q];
  const Vertex_id x = vertex_at(soup.vertex_count++);
  soup.quads[q] = {old[0], old[1], old[2], x};
  soup.quads.push_back({old[0], x, old[2], old[3]});
}

// One random vertex split keeping 3-connectivity (see the header); loops
// until one is found, which is quick since every quad sphere other than the
// cube has a vertex of degree >= 4 and refusals are rare.
void grow_once(Growing_sphere& g, Rng& rng) {
  for (;;) {
    const auto h0 = static_cast<std::uint32_t>(rng.below(g.half_edge_count()));
    const std::uint32_t d = g.degree(g.origin(h0));
    if (d < 4) continue;
    const std::size_t s = 2 + rng.below(d - 3);
    const std::uint32_t hs = g.turn(h0, s);
    if (g.is_diagonal(g.target(h0), g.target(hs))) continue;
    g.split_vertex(h0, s);
    return;
  }
}

// Two spheres glued at a pair of opposite corners: quad (a, b, c, d) of the
// first and (a', b', c', d') of the second are removed, a' = a and c' = c are
// identified, and the quads (a, b, c, d') and (c, d, a, b') close the surface.
// Those two share the opposite corners a and c, a 2-vertex cut; every degree
// stays >= 3 and the graph stays simple.  F = F1 + F2.
Quad_soup two_sum(Quad_soup first, const Quad_soup& second, Rng& rng) {
  const Quad_index q1 = quad_at(rng.below(first.quads.size())), q2 = quad_at(rng.below(second.quads.size()));
  const std::size_t r = rng.below(4);
  const Quad p = first.quads[q1];
  const auto corner = [&](std::size_t c) { return second.quads[q2][(r + c) % 4]; };
  Vertex_map<Vertex_id> id(second.vertex_count, no_vertex);
  auto next = static_cast<std::uint32_t>(first.vertex_count);
  for (Vertex_id v : vertices(second.vertex_count))
    id[v] = v == corner(0) ? p[0] : v == corner(2) ? p[2] : vertex_at(next++);
  first.quads[q1] = first.quads[quad_at(first.quads.size() - 1)];
  first.quads.pop_back();
  for (Quad_index q : second.quads.keys())
    if (q != q2) first.quads.push_back({id[second.quads[q][0]], id[second.quads[q][1]], id[second.quads[q][2]], id[second.quads[q][3]]});
  first.quads.push_back({p[0], p[1], p[2], id[corner(3)]});
  first.quads.push_back({p[2], p[3], p[0], id[corner(1)]});
  first.vertex_count = next;
  return first;
}

// Random vertex ids, quad order and first corners; orientation is kept.
void shuffle(Quad_soup& soup, Rng& rng) {
  std::vector<Vertex_id> order(vertices(soup.vertex_count).begin(), vertices(soup.vertex_count).end());
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  const Vertex_map<Vertex_id> id(std::move(order));
  for (std::size_t i = soup.quads.size(); i > 1; --i)
    std::swap(soup.quads[quad_at(i - 1)], soup.quads[quad_at(rng.below(i))]);
  for (Quad& q : soup.quads) {
    const std::size_t r = rng.below(4);
    Quad out;
    for (std::size_t c = 0; c < 4; ++c) out[c] = id[q[(c + r) % 4]];
    q = out;
  }
}

// The smallest 3-connected quad sphere sizes: 6 (cube), 8 (spindle), then
// every count from 9 on; 7 is impossible (plantri -q finds none).
bool is_achievable_three_connected(std::size_t quads) { return quads == 6 || quads == 8 || quads >= 9; }

Quad_soup grow_three_connected(std::size_t quads, Rng& rng) {
  // The cube grows only by refinement, which adds four quads: it cannot start
  // 8 or 9 quads.
  const std::size_t k_min = quads == 8 || quads == 9 ? 4 : 3;
  std::size_t k = k_min;
  while (2 * (k + 1) <= quads && rng.coin()) ++k;
  Growing_sphere g(pseudo_double_wheel(k));
  g.reserve(quads + 4);
  while (g.quad_count() < quads) {
    const std::size_t missing = quads - g.quad_count();
    if (missing >= 4 && (g.quad_count() == 6 || rng.below(4) == 0))
      g.refine_quad(rng.below(g.quad_count()));
    else
      grow_once(g, rng);
  }
  return std::move(g).release({});
}

}  // namespace

Quad_soup pseudo_double_wheel(std::size_t k) {
  if (k < 2) throw std::invalid_argument("pseudo_double_wheel: k must be at least 2");
  Quad_soup soup;
  soup.name = fmt::format("pseudo_double_wheel_{}", 2 * k);
  soup.vertex_count = 2 * k + 2;
  const Vertex_id north{0}, south{1};
  const auto cycle = [k](std::size_t m) { return vertex_at(2 + m % (2 * k)); };
  // Upper quads (N, c_2i, c_2i+1, c_2i+2) and lower quads (S, c_2i+3, c_2i+2,
  // c_2i+1): every directed edge once, so consistently oriented.
  for (std::size_t i = 0; i < k; ++i)
    soup.quads.push_back({north, cycle(2 * i), cycle(2 * i + 1), cycle(2 * i + 2)});
  for (std::size_t i = 0; i < k; ++i)
    soup.quads.push_back({south, cycle(2 * i + 3), cycle(2 * i + 2), cycle(2 * i + 1)});
  return soup;
}

std::size_t achievable_quad_count(std::size_t quads, const Random_surface_options& options) {
  std::size_t n = std::max<std::size_t>(quads, options.three_connected ? 6 : 7);
  if ((n % 2 == 1) != options.odd) ++n;
  if (options.three_connected)
    while (!is_achievable_three_connected(n)) n += 2;
  return n;
}

Quad_soup random_quad_sphere(std::size_t quads, std::uint64_t seed, const Random_surface_options& options) {
  const std::size_t n = achievable_quad_count(quads, options);
  if (n > max_random_quads)
    throw std::invalid_argument(fmt::format("random_quad_sphere: {} quads is more than the {} supported", n, max_random_quads));
  Rng rng(seed);
  Quad_soup soup;
  if (options.three_connected) {
    soup = grow_three_connected(n, rng);
  } else {
    std::vector<std::size_t> splits;  // sizes of the second sphere of a 2-sum
    for (std::size_t f2 = 6; f2 + 6 <= n; ++f2)
      if (is_achievable_three_connected(f2) && is_achievable_three_connected(n - f2)) splits.push_back(f2);
    if (!splits.empty() && rng.coin()) {
      const std::size_t f2 = splits[rng.below(splits.size())];
      Quad_soup first = grow_three_connected(n - f2, rng);
      soup = two_sum(std::move(first), grow_three_connected(f2, rng), rng);
    } else {
      // A 3-connected base one quad short (the cube below 9), completed by
      // splits with degree-2 vertices.
      const std::size_t base = is_achievable_three_connected(n - 1) ? n - 1 : 6;
      soup = grow_three_connected(base, rng);
      while (soup.quads.size() < n) split_quad_with_degree_two_vertex(soup, quad_at(rng.below(soup.quads.size())));
    }
  }
  shuffle(soup, rng);
  soup.name = fmt::format("random_q{}_s{}{}{}", n, seed, options.odd ? "_odd" : "",
                          options.three_connected ? "" : "_not3c");
  return soup;
}

}  // namespace hexcomb
