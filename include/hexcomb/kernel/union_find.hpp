// Disjoint sets over the indices 0..n-1 (union-find), the one copy every
// layer uses: vertex classes of a collapse, fans of corners, sheets of
// (hex, direction), connected pieces.
//
// The representative of a class is always its smallest index.  Collapses
// return their vertex representatives (Chord_collapse::rep,
// Collapsed_sheet::representative) and sheet_labels numbers classes through
// them, so they must not depend on the order of the unions.  Linking by index
// instead of by size keeps one word per element (sheet_labels holds 3 per
// hex); with path halving a find is O(log n) amortized (Tarjan and van
// Leeuwen 1984), and the callers' classes are short.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hexcomb {

class Union_find {
 public:
  explicit Union_find(std::size_t n = 0) { reset(n); }

  // n singletons again (reuses the storage).
  void reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    classes_ = n;
  }

  std::size_t size() const { return parent_.size(); }
  // The number of classes.
  std::size_t count() const { return classes_; }

  // The smallest index of x's class.
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // Joins the classes of a and b; false when they were one already.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b)
      parent_[b] = a;
    else
      parent_[a] = b;
    --classes_;
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::size_t classes_ = 0;
};

}  // namespace hexcomb
