// Darts by type: a Dart is an index into a G-map's darts that does not mix
// with the other indices (vertex ids, quads, hexes, counts, alpha indices,
// marks), like CGAL's Dart_handle or OpenVolumeMesh's typed handles.  It is
// made from an index and gives it back only by name (Dart(i), d.index()), so
// the arithmetic of a dart numbering (8q + k on a quad surface, 48h + k in a
// hex mesh) is written once, in the numbering's own helpers.
//
// Dart_map<T> holds one T per dart and is indexed by darts only; darts(n) is
// the range of darts 0..n-1 in increasing order.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <type_traits>
#include <vector>

namespace hexcomb {

class Dart {
 public:
  // Trivial, as the integer was: Dart{} is dart 0, `Dart d;` is unset.
  Dart() = default;
  constexpr explicit Dart(std::uint32_t index) : index_(index) {}
  constexpr std::uint32_t index() const { return index_; }
  friend constexpr bool operator==(Dart, Dart) = default;
  friend constexpr auto operator<=>(Dart, Dart) = default;

 private:
  std::uint32_t index_;
};
// Four bytes copied by value, as the index it replaces: a 3-G-map stores
// four of them per dart.  Trivial, so that std::vector<Dart> grows by memmove
// (libstdc++ relocates element by element otherwise).
static_assert(sizeof(Dart) == sizeof(std::uint32_t) && std::is_trivial_v<Dart>);

// No dart: the largest index, which Gmap never hands out.
inline constexpr Dart null_dart{std::numeric_limits<std::uint32_t>::max()};

// The darts first, first+1, ..., end-1 (Gmap::darts(), a hex's 48 darts).
class Dart_range {
 public:
  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = Dart;
    using difference_type = std::ptrdiff_t;
    using reference = Dart;
    using pointer = void;
    iterator() = default;
    constexpr explicit iterator(std::uint32_t i) : i_(i) {}
    constexpr Dart operator*() const { return Dart(i_); }
    constexpr iterator& operator++() {
      ++i_;
      return *this;
    }
    constexpr iterator operator++(int) { return iterator(i_++); }
    friend constexpr bool operator==(iterator, iterator) = default;

   private:
    std::uint32_t i_ = 0;
  };
  constexpr Dart_range(Dart first, Dart end) : first_(first.index()), end_(end.index()) {}
  constexpr iterator begin() const { return iterator(first_); }
  constexpr iterator end() const { return iterator(end_); }
  constexpr std::size_t size() const { return end_ - first_; }

 private:
  std::uint32_t first_, end_;
};

// Darts 0..n-1.
constexpr Dart_range darts(std::size_t n) { return {Dart(0), Dart(static_cast<std::uint32_t>(n))}; }

// One T per dart of a map, indexed by Dart.
template <typename T>
class Dart_map {
  using Storage = std::vector<T>;

 public:
  Dart_map() = default;
  // The value is taken by value so that std::vector fills from a local the
  // compiler can see: filled from a reference to null_dart, libstdc++ 12 at
  // -O3 stores the darts one at a time, from a copy it writes a memset (four
  // 0xff bytes).  isomorphism_from fills two maps per start dart, which made
  // `sheet spanning` 1.7 times slower.
  explicit Dart_map(std::size_t darts, T value = T()) : values_(darts, value) {}

  typename Storage::reference operator[](Dart d) { return values_[d.index()]; }
  typename Storage::const_reference operator[](Dart d) const { return values_[d.index()]; }

  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  void resize(std::size_t darts, T value = T()) { values_.resize(darts, value); }
  void assign(std::size_t darts, T value) { values_.assign(darts, value); }
  void reserve(std::size_t darts) { values_.reserve(darts); }
  void clear() { values_.clear(); }
  // For the next dart a map creates.
  void push_back(const T& value) { values_.push_back(value); }

  // The values in dart order.
  auto begin() { return values_.begin(); }
  auto end() { return values_.end(); }
  auto begin() const { return values_.begin(); }
  auto end() const { return values_.end(); }

  friend bool operator==(const Dart_map&, const Dart_map&) = default;

 private:
  Storage values_;
};

}  // namespace hexcomb

template <>
struct std::hash<hexcomb::Dart> {
  std::size_t operator()(hexcomb::Dart d) const noexcept { return std::hash<std::uint32_t>{}(d.index()); }
};
