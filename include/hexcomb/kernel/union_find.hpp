// Disjoint sets over the elements 0..n-1, indices or handles (union-find),
// the one copy every layer uses: vertex classes of a collapse, fans of
// corners, sheets of (hex, direction), connected pieces.
//
// The representative of a class is always its smallest element.  Collapses
// return their vertex representatives (Chord_collapse::rep,
// Collapsed_sheet::representative) and sheet_labels numbers classes through
// them, so they must not depend on the order of the unions.  Linking by index
// instead of by size keeps one word per element (sheet_labels holds 3 per
// hex); with path halving a find is O(log n) amortized (Tarjan and van
// Leeuwen 1984), and the callers' classes are short.
#pragma once

#include "hexcomb/kernel/handle.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexcomb {

// Element is std::uint32_t or a Handle (vertex ids, hexes), so that classes
// of typed elements are found without converting at every call.
template <typename Element>
class Union_find_of {
 public:
  explicit Union_find_of(std::size_t n = 0) { reset(n); }

  // n singletons again (reuses the storage).
  void reset(std::size_t n) {
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = element(i);
    classes_ = n;
  }

  std::size_t size() const { return parent_.size(); }
  // The number of classes.
  std::size_t count() const { return classes_; }

  // The smallest element of x's class.
  Element find(Element x) {
    while (parent(x) != x) x = parent(x) = parent(parent(x));
    return x;
  }
  // Joins the classes of a and b; false when they were one already.
  bool unite(Element a, Element b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b)
      parent(b) = a;
    else
      parent(a) = b;
    --classes_;
    return true;
  }

 private:
  static std::size_t index(std::uint32_t x) { return x; }
  template <typename Tag>
  static std::size_t index(Handle<Tag> x) {
    return x.index();
  }
  static Element element(std::size_t i) { return Element(static_cast<std::uint32_t>(i)); }
  Element& parent(Element x) { return parent_[index(x)]; }

  std::vector<Element> parent_;
  std::size_t classes_ = 0;
};

using Union_find = Union_find_of<std::uint32_t>;

}  // namespace hexcomb
