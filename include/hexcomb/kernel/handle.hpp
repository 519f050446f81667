// Typed indices: a Handle<Tag> is an index into one kind of element (the
// darts of a G-map, the vertices of a surface or mesh) that does not mix with
// the other kinds nor with counts, like CGAL's handles or OpenVolumeMesh's
// VertexHandle / HalfFaceHandle.  It is made from an index and gives it back
// only by name (H(i), h.index()), so the arithmetic of a numbering is written
// once, in the numbering's own helpers.
//
// Handle_map<H, T> holds one T per element and is indexed by H only;
// Handle_range<H> is the elements first..end-1 in increasing order.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace hexcomb {

template <typename Tag>
class Handle {
 public:
  // Trivial, as the integer was: H{} is element 0, `H h;` is unset.
  Handle() = default;
  constexpr explicit Handle(std::uint32_t index) : index_(index) {}
  constexpr std::uint32_t index() const { return index_; }
  friend constexpr bool operator==(Handle, Handle) = default;
  friend constexpr auto operator<=>(Handle, Handle) = default;

  // No element: the largest index, which no numbering hands out.
  static constexpr Handle none() { return Handle(std::numeric_limits<std::uint32_t>::max()); }

 private:
  std::uint32_t index_;
};

// Four bytes copied by value, as the index a handle replaces (a 3-G-map
// stores four darts per dart, a hex eight vertex ids), and trivial, so that
// std::vector of handles grows by memmove (libstdc++ relocates element by
// element otherwise).  The layout does not depend on the tag.
static_assert(sizeof(Handle<struct Any_tag>) == sizeof(std::uint32_t) && std::is_trivial_v<Handle<struct Any_tag>>);

// The elements first, first+1, ..., end-1.
template <typename H>
class Handle_range {
 public:
  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = H;
    using difference_type = std::ptrdiff_t;
    using reference = H;
    using pointer = void;
    iterator() = default;
    constexpr explicit iterator(std::uint32_t i) : i_(i) {}
    constexpr H operator*() const { return H(i_); }
    constexpr iterator& operator++() {
      ++i_;
      return *this;
    }
    constexpr iterator operator++(int) { return iterator(i_++); }
    friend constexpr bool operator==(iterator, iterator) = default;

   private:
    std::uint32_t i_ = 0;
  };
  constexpr Handle_range(H first, H end) : first_(first.index()), end_(end.index()) {}
  constexpr iterator begin() const { return iterator(first_); }
  constexpr iterator end() const { return iterator(end_); }
  constexpr std::size_t size() const { return end_ - first_; }
  // The elements as a list, for calls that take a set of them.
  std::vector<H> to_vector() const { return {begin(), end()}; }

 private:
  std::uint32_t first_, end_;
};

// Elements 0..n-1.
template <typename H>
constexpr Handle_range<H> first_handles(std::size_t n) {
  return {H(0), H(static_cast<std::uint32_t>(n))};
}

// One T per element, indexed by H.
template <typename H, typename T>
class Handle_map {
  using Storage = std::vector<T>;

 public:
  Handle_map() = default;
  // The value is taken by value so that std::vector fills from a local the
  // compiler can see: filled from a reference to a handle's none(), libstdc++
  // 12 at -O3 stores the values one at a time, from a copy it writes a memset
  // (four 0xff bytes).  isomorphism_from fills two dart maps per start dart,
  // which made `sheet spanning` 1.7 times slower.
  explicit Handle_map(std::size_t n, T value = T()) : values_(n, value) {}
  // The values of elements 0, 1, ... in order.
  explicit Handle_map(std::vector<T> values) : values_(std::move(values)) {}
  Handle_map(std::initializer_list<T> values) : values_(values) {}

  typename Storage::reference operator[](H h) { return values_[h.index()]; }
  typename Storage::const_reference operator[](H h) const { return values_[h.index()]; }
  // Checked: throws std::out_of_range for an element the map does not hold.
  typename Storage::const_reference at(H h) const { return values_.at(h.index()); }

  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  // Whether h is one of this map's elements.
  bool contains(H h) const { return h.index() < values_.size(); }
  void resize(std::size_t n, T value = T()) { values_.resize(n, value); }
  void assign(std::size_t n, T value) { values_.assign(n, value); }
  void reserve(std::size_t n) { values_.reserve(n); }
  void clear() { values_.clear(); }
  // For the next element a numbering creates, and for its last one taken
  // back.
  void push_back(const T& value) { values_.push_back(value); }
  void pop_back() { values_.pop_back(); }
  // The elements this map holds a value for.
  Handle_range<H> keys() const { return first_handles<H>(values_.size()); }

  // The values in element order.
  auto begin() { return values_.begin(); }
  auto end() { return values_.end(); }
  auto begin() const { return values_.begin(); }
  auto end() const { return values_.end(); }
  // The values as a vector, for code that stores or writes them in order
  // (moved out of a map that is done with).
  const Storage& values() const& { return values_; }
  Storage values() && { return std::move(values_); }

  friend bool operator==(const Handle_map&, const Handle_map&) = default;

 private:
  Storage values_;
};

// Every element to itself, the start of a renumbering or a merge.
template <typename H>
Handle_map<H, H> identity_map(std::size_t n) {
  const Handle_range<H> all = first_handles<H>(n);
  return Handle_map<H, H>(std::vector<H>(all.begin(), all.end()));
}

}  // namespace hexcomb

// Handles order like their indices, from H(0) to none().  Without this the
// primary template would answer max() with H{}, element 0, and a minimum
// searched from max() would silently start at the smallest element.
template <typename Tag>
struct std::numeric_limits<hexcomb::Handle<Tag>> {
  static constexpr bool is_specialized = true;
  static constexpr hexcomb::Handle<Tag> min() noexcept { return hexcomb::Handle<Tag>(0); }
  static constexpr hexcomb::Handle<Tag> lowest() noexcept { return min(); }
  static constexpr hexcomb::Handle<Tag> max() noexcept { return hexcomb::Handle<Tag>::none(); }
};

template <typename Tag>
struct std::hash<hexcomb::Handle<Tag>> {
  std::size_t operator()(hexcomb::Handle<Tag> h) const noexcept { return std::hash<std::uint32_t>{}(h.index()); }
};
