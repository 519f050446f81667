// Generalized maps (G-maps) of dimension D: the one combinatorial kernel of hexcomb.
//
// A D-G-map is a set of darts with D+1 involutions alpha_0..alpha_D.  A dart
// is i-free when alpha_i(d) == d (free darts are fixed points, as in CGAL).
// The i-cell of a dart is its orbit under every alpha_j with j != i.
//
// Storage is one std::array<Dart, D+1> per dart plus one mark word,
// i.e. 4 (D+1) + 4 bytes per dart: 16 bytes for a 2-G-map, 20 for a 3-G-map.
// Nothing above this header touches the alpha arrays directly.
#pragma once

#include "hexcomb/kernel/assert.hpp"
#include "hexcomb/kernel/gmap_validity.hpp"
#include "hexcomb/kernel/orbit.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <optional>
#include <vector>

namespace hexcomb {

// A set of involution indices, bit i meaning alpha_i.  Orbits are named by it.
using Alpha_set = std::uint8_t;

template <int D>
constexpr Alpha_set all_alphas() {
  return static_cast<Alpha_set>((1u << (D + 1)) - 1u);
}
// <alpha_j : j != i>, whose orbits are the i-cells.
template <int D>
constexpr Alpha_set cell_alphas(int i) {
  return static_cast<Alpha_set>(all_alphas<D>() & ~(1u << i));
}
// <alpha_j : |j - i| >= 2>, the orbit that sew<i> and unsew<i> act on.
template <int D>
constexpr Alpha_set sewing_alphas(int i) {
  Alpha_set s = 0;
  for (int j = 0; j <= D; ++j)
    if (j < i - 1 || j > i + 1) s = static_cast<Alpha_set>(s | (1u << j));
  return s;
}

// A mark: one bit of every dart's mark word, handed out by
// Gmap::get_new_mark and given back by free_mark.  A type of its own so that a
// mark is not mistaken for a dart, an involution index or a count.
class Mark {
 public:
  constexpr explicit Mark(int index) : index_(index) {}
  constexpr int index() const { return index_; }
  friend constexpr bool operator==(Mark, Mark) = default;

 private:
  int index_;
};

template <int D>
class Gmap {
  static_assert(D >= 1 && D <= 3, "hexcomb supports 1-, 2- and 3-G-maps");

 public:
  static constexpr int dimension = D;
  static constexpr int max_marks = 32;

  Gmap() = default;

  std::size_t number_of_darts() const { return alpha_.size(); }
  // Every dart, in increasing order.
  Dart_range darts() const { return hexcomb::darts(alpha_.size()); }
  bool is_dart(Dart d) const { return d.index() < alpha_.size(); }
  static constexpr std::size_t bytes_per_dart() {
    return sizeof(std::array<Dart, D + 1>) + sizeof(std::uint32_t);
  }

  // A new dart, free in every dimension.
  Dart create_dart() {
    if (alpha_.size() >= static_cast<std::size_t>(null_dart.index()))
      throw std::length_error("Gmap: too many darts for 32-bit indices");
    const Dart d(static_cast<std::uint32_t>(alpha_.size()));
    std::array<Dart, D + 1> a;
    a.fill(d);
    alpha_.push_back(a);
    marks_.push_back(0);
    return d;
  }
  // n new free darts with consecutive indices; returns the first.
  Dart create_darts(std::size_t n) {
    const Dart first(static_cast<std::uint32_t>(alpha_.size()));
    reserve(alpha_.size() + n);
    for (std::size_t k = 0; k < n; ++k) create_dart();
    return first;
  }
  void reserve(std::size_t n) {
    alpha_.reserve(n);
    marks_.reserve(n);
  }

  Dart alpha(Dart d, int i) const {
    HEXCOMB_ASSERT(is_dart(d) && is_alpha_index(i));
    return alpha_[d][static_cast<std::size_t>(i)];
  }
  // alpha(d, i, j, ...) composes left to right: alpha_j(alpha_i(d)).
  template <typename... Rest>
  Dart alpha(Dart d, int i, int j, Rest... rest) const {
    return alpha(alpha(d, i), j, rest...);
  }
  bool is_free(Dart d, int i) const { return alpha(d, i) == d; }

  // Low-level links: they may break validity; sew/unsew keep it.
  void link_alpha(Dart d1, Dart d2, int i) {
    HEXCOMB_ASSERT(is_dart(d1) && is_dart(d2) && is_alpha_index(i));
    alpha_[d1][static_cast<std::size_t>(i)] = d2;
    alpha_[d2][static_cast<std::size_t>(i)] = d1;
  }
  void unlink_alpha(Dart d, int i) {
    const Dart e = alpha(d, i);  // checks d and i
    alpha_[d][static_cast<std::size_t>(i)] = d;
    alpha_[e][static_cast<std::size_t>(i)] = e;
  }

  // sew<i>: links alpha_i between the orbits <alpha_j : |j-i| >= 2> of d1 and
  // d2, matched dart for dart by the same alpha words.  Sewable when both
  // orbits are i-free and the matching is a bijection that commutes with the
  // orbit's involutions.
  bool is_sewable(Dart d1, Dart d2, int i) const {
    std::vector<std::pair<Dart, Dart>> pairs;
    return match_orbits(d1, d2, sewing_alphas<D>(i), i, pairs);
  }
  void sew(Dart d1, Dart d2, int i) {
    std::vector<std::pair<Dart, Dart>> pairs;
    if (!match_orbits(d1, d2, sewing_alphas<D>(i), i, pairs))
      throw std::logic_error("Gmap::sew: darts are not sewable");
    for (auto [a, b] : pairs) link_alpha(a, b, i);
  }
  bool is_unsewable(Dart d, int i) const { return !is_free(d, i); }
  void unsew(Dart d, int i) {
    for (Dart e : orbit(d, sewing_alphas<D>(i)))
      if (!is_free(e, i)) unlink_alpha(e, i);
  }

  // Marks: a mark is one bit of every dart's mark word.
  Mark get_new_mark() {
    for (int k = 0; k < max_marks; ++k)
      if (!is_reserved(Mark(k))) {
        used_marks_ |= bit(Mark(k));
        return Mark(k);
      }
    throw std::runtime_error("Gmap: no more free marks");
  }
  // Frees a mark, which must have been cleared by the caller (unmark_all is
  // O(darts); clearing the darts one marked is the usual O(orbit) way).
  // Freeing a mark that is not reserved (twice, or never handed out) throws
  // std::logic_error in every build: it is rare, and a mark freed by mistake
  // would be handed out again while its first owner still uses it.
  void free_mark(Mark m) {
    if (!is_reserved(m)) throw std::logic_error("Gmap::free_mark: the mark is not reserved");
    used_marks_ &= ~bit(m);
  }
  bool is_marked(Dart d, Mark m) const {
    HEXCOMB_ASSERT(is_dart(d) && is_reserved(m));
    return (marks_[d] & bit(m)) != 0;
  }
  void mark(Dart d, Mark m) {
    HEXCOMB_ASSERT(is_dart(d) && is_reserved(m));
    marks_[d] |= bit(m);
  }
  void unmark(Dart d, Mark m) {
    HEXCOMB_ASSERT(is_dart(d) && is_reserved(m));
    marks_[d] &= ~bit(m);
  }
  void unmark_all(Mark m) {
    HEXCOMB_ASSERT(is_reserved(m));
    for (auto& w : marks_) w &= ~bit(m);
  }

  class Orbit_range;
  class Orbit_representatives;

  // The darts of the orbit of d under the involutions in s, lazily, in BFS
  // order starting with d (CGAL's darts_of_orbit).  The range holds a scratch
  // mark of its own until it is destroyed, so it can run while the caller
  // holds marks; the map must not change while it lives.
  Orbit_range darts_of_orbit(Dart d, Alpha_set s) const {
    HEXCOMB_ASSERT(is_dart(d));
    return Orbit_range(*this, d, s);
  }
  // The same darts as a vector.
  std::vector<Dart> orbit(Dart d, Alpha_set s) const {
    Orbit_range r = darts_of_orbit(d, s);
    const std::vector<Dart>& all = r.walk_.run();
    return {all.begin(), all.end()};
  }
  std::vector<Dart> cell(Dart d, int i) const { return orbit(d, cell_alphas<D>(i)); }

  // One dart per orbit of s over the whole map, lazily: the smallest-index
  // dart of each orbit, in increasing order (CGAL's one_dart_per_cell).  O(darts).
  Orbit_representatives one_dart_per_orbit(Alpha_set s) const { return Orbit_representatives(*this, s); }
  Orbit_representatives one_dart_per_cell(int i) const { return one_dart_per_orbit(cell_alphas<D>(i)); }

  // The cell index of every dart for the orbits of s (0..count-1, numbered in
  // order of their smallest dart), and the number of orbits.
  std::pair<Dart_map<std::uint32_t>, std::size_t> orbit_labels(Alpha_set s) const;

  std::size_t number_of_orbits(Alpha_set s) const {
    std::size_t n = 0;
    for ([[maybe_unused]] Dart d : one_dart_per_orbit(s)) ++n;
    return n;
  }
  std::size_t number_of_cells(int i) const { return number_of_orbits(cell_alphas<D>(i)); }
  std::size_t number_of_connected_components() const { return number_of_orbits(all_alphas<D>()); }

  // Orientable when the darts split into two classes exchanged by every
  // non-free alpha (checked per connected component).
  // A two-colouring of the darts that every non-free alpha changes, or
  // nothing when the map is not orientable.
  std::optional<Dart_map<std::int8_t>> orientation() const;
  bool is_orientable() const { return orientation().has_value(); }

  // The dual map: alpha_i of the dual is alpha_{D-i} of this map.  The i-cells
  // of the dual are the (D-i)-cells of this map, dart for dart.
  Gmap dual() const {
    Gmap g;
    g.alpha_.resize(alpha_.size());
    g.marks_.assign(alpha_.size(), 0);
    for (Dart d : darts())
      for (int i = 0; i <= D; ++i)
        g.alpha_[d][static_cast<std::size_t>(i)] = alpha_[d][static_cast<std::size_t>(D - i)];
    return g;
  }

  // Every rule of a G-map checked on every dart; the report names the first
  // broken rule and where (see gmap_validity.hpp).
  Gmap_validity validity() const;
  bool is_valid() const { return validity().ok(); }

 private:
  static constexpr bool is_alpha_index(int i) { return i >= 0 && i <= D; }
  static constexpr bool is_mark_index(Mark m) { return m.index() >= 0 && m.index() < max_marks; }
  static constexpr std::uint32_t bit(Mark m) { return std::uint32_t{1} << m.index(); }
  bool is_reserved(Mark m) const { return is_mark_index(m) && (used_marks_ & bit(m)) != 0; }

  // The steps of darts_of_orbit: alpha_i for every i in s.
  struct Alpha_step {
    const Gmap* map;
    Alpha_set s;
    template <typename Emit>
    void operator()(Dart d, Emit&& emit) const {
      for (int i = 0; i <= D; ++i)
        if (s & (1u << i)) emit(map->alpha(d, i));
    }
  };
  // Claims a dart by setting a scratch mark.
  struct Mark_claim {
    const Gmap* map;
    Mark m;
    bool operator()(Dart d) const {
      if (map->is_marked(d, m)) return false;
      map->mark_mutable(d, m);
      return true;
    }
  };
  using Alpha_walk = Orbit_walk<Alpha_step, Mark_claim>;

  // Breadth-first matching of the orbits of d1 and d2 under s; fills pairs.
  bool match_orbits(Dart d1, Dart d2, Alpha_set s, int i,
                    std::vector<std::pair<Dart, Dart>>& pairs) const;

  // From the top, so that the caller's marks from get_new_mark stay 0, 1, ...
  Mark acquire_scratch_mark() const {
    for (int k = max_marks - 1; k >= 0; --k)
      if (!is_reserved(Mark(k))) {
        used_marks_ |= bit(Mark(k));
        return Mark(k);
      }
    throw std::runtime_error("Gmap: no more free marks");
  }
  void release_scratch_mark(Mark m) const { used_marks_ &= ~bit(m); }
  // A scratch mark held by an orbit range for its life (the range clears
  // the darts it marked before the mark is released).
  class Scratch_mark {
   public:
    explicit Scratch_mark(const Gmap& map) : map_(map), mark_(map.acquire_scratch_mark()) {}
    Scratch_mark(const Scratch_mark&) = delete;
    Scratch_mark& operator=(const Scratch_mark&) = delete;
    ~Scratch_mark() { map_.release_scratch_mark(mark_); }
    Mark mark() const { return mark_; }

   private:
    const Gmap& map_;
    Mark mark_;
  };
  // Scratch marks are logically const: they are always cleared before return.
  void mark_mutable(Dart d, Mark m) const { marks_[d] |= bit(m); }
  void unmark_mutable(Dart d, Mark m) const { marks_[d] &= ~bit(m); }

  Dart_map<std::array<Dart, D + 1>> alpha_;
  mutable Dart_map<std::uint32_t> marks_;
  mutable std::uint32_t used_marks_ = 0;
};

template <int D>
class Gmap<D>::Orbit_range {
 public:
  ~Orbit_range() {
    for (Dart e : walk_.claimed()) map_.unmark_mutable(e, scratch_.mark());
  }
  typename Alpha_walk::iterator begin() { return walk_.begin(); }
  std::default_sentinel_t end() const { return {}; }

 private:
  friend class Gmap;
  Orbit_range(const Gmap& map, Dart d, Alpha_set s)
      : map_(map), scratch_(map), walk_(d, Alpha_step{&map, s}, Mark_claim{&map, scratch_.mark()}) {}
  const Gmap& map_;
  Scratch_mark scratch_;
  Alpha_walk walk_;
};

template <int D>
class Gmap<D>::Orbit_representatives {
 public:
  ~Orbit_representatives() {
    for (Dart d : map_.darts()) map_.unmark_mutable(d, scratch_.mark());
  }

  class iterator {
   public:
    using value_type = Dart;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    Dart operator*() const { return d_; }
    // To the next dart not in an orbit met so far, whose orbit it then claims.
    iterator& operator++() {
      d_ = Dart(d_.index() + 1);
      range_->claim_from(d_);
      return *this;
    }
    void operator++(int) { ++*this; }
    bool operator==(std::default_sentinel_t) const { return d_.index() >= range_->map_.number_of_darts(); }

   private:
    friend class Orbit_representatives;
    iterator(Orbit_representatives* range, Dart d) : range_(range), d_(d) {}
    Orbit_representatives* range_ = nullptr;
    Dart d_{};
  };
  iterator begin() {
    Dart d(0);
    claim_from(d);
    return {this, d};
  }
  std::default_sentinel_t end() const { return {}; }

 private:
  friend class Gmap;
  Orbit_representatives(const Gmap& map, Alpha_set s)
      : map_(map), scratch_(map), walk_(Alpha_step{&map, s}, Mark_claim{&map, scratch_.mark()}) {}
  // Moves d to the first dart >= d of an orbit not met yet and marks that orbit.
  void claim_from(Dart& d) {
    while (d.index() < map_.number_of_darts() && map_.is_marked(d, scratch_.mark())) d = Dart(d.index() + 1);
    if (d.index() == map_.number_of_darts()) return;
    walk_.restart(d);
    walk_.run();
  }
  const Gmap& map_;
  Scratch_mark scratch_;
  Alpha_walk walk_;
};

extern template class Gmap<1>;
extern template class Gmap<2>;
extern template class Gmap<3>;

}  // namespace hexcomb
