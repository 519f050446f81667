// Isomorphism of connected G-maps: a bijection of darts that commutes with
// every alpha_i.  A connected G-map's isomorphism is fixed by the image of
// one dart, so trying every dart of b as the image of a's dart 0 and
// propagating breadth-first decides it in O(n^2) -- enough for the small
// complexes of an arrangement (hundreds of darts) that are compared.
#pragma once

#include "hexcomb/kernel/gmap.hpp"

#include <optional>
#include <vector>

namespace hexcomb {

namespace detail {

// The map a -> b sending dart 0 of a to start, or nothing.
template <int D>
std::optional<Dart_map<Dart>> isomorphism_from(const Gmap<D>& a, const Gmap<D>& b, Dart start) {
  Dart_map<Dart> image(a.number_of_darts(), null_dart), preimage(b.number_of_darts(), null_dart);
  std::vector<Dart> queue{Dart(0)};
  image[Dart(0)] = start;
  preimage[start] = Dart(0);
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const Dart d = queue[k];
    for (int i = 0; i <= D; ++i) {
      const Dart n = a.alpha(d, i), m = b.alpha(image[d], i);
      if (image[n] == null_dart && preimage[m] == null_dart) {
        image[n] = m;
        preimage[m] = n;
        queue.push_back(n);
      } else if (image[n] != m || preimage[m] != n) {
        return std::nullopt;
      }
    }
  }
  if (queue.size() != a.number_of_darts()) return std::nullopt;
  return image;
}

}  // namespace detail

// The darts of b, indexed by a's darts; nothing when a and b are not
// isomorphic.  Both must be connected (the search starts from one dart).
template <int D>
std::optional<Dart_map<Dart>> isomorphism(const Gmap<D>& a, const Gmap<D>& b) {
  if (a.number_of_darts() != b.number_of_darts() || a.number_of_darts() == 0) return std::nullopt;
  for (Dart s : b.darts())
    if (auto m = detail::isomorphism_from(a, b, s)) return m;
  return std::nullopt;
}

// Every isomorphism a -> b (a's automorphisms when a == b).
template <int D>
std::vector<Dart_map<Dart>> all_isomorphisms(const Gmap<D>& a, const Gmap<D>& b) {
  std::vector<Dart_map<Dart>> out;
  if (a.number_of_darts() != b.number_of_darts() || a.number_of_darts() == 0) return out;
  for (Dart s : b.darts())
    if (auto m = detail::isomorphism_from(a, b, s)) out.push_back(std::move(*m));
  return out;
}

}  // namespace hexcomb
