// Orbits of a dart set under composite steps (words in the alphas, such as
// the opposite-edge step a1 a0 a1), which Gmap::orbit_labels does not take.
#pragma once

#include "hexcomb/kernel/gmap.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace hexcomb::detail {

// label[d] for every dart (0..count-1 by smallest dart) and the count;
// step(d, emit) calls emit(e) for every neighbour e of d.
template <typename Step>
std::pair<std::vector<std::uint32_t>, std::size_t> orbit_labels(std::size_t darts, Step&& step) {
  constexpr std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> label(darts, unset);
  std::vector<Dart> queue;
  std::uint32_t next = 0;
  for (Dart d = 0; d < darts; ++d) {
    if (label[d] != unset) continue;
    label[d] = next;
    queue.assign(1, d);
    for (std::size_t k = 0; k < queue.size(); ++k)
      step(queue[k], [&](Dart e) {
        if (label[e] == unset) {
          label[e] = next;
          queue.push_back(e);
        }
      });
    ++next;
  }
  return {std::move(label), next};
}

// Distinct values per group, for pairs (group, value) listed in any order:
// e.g. how many orbits of one kind each orbit of a larger kind holds.
inline std::vector<std::size_t> count_distinct(std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs,
                                               std::size_t groups) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::size_t> n(groups, 0);
  for (const auto& p : pairs) ++n[p.first];
  return n;
}

}  // namespace hexcomb::detail
