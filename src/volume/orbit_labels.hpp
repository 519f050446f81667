// Counting orbits inside orbits, for the sheets' and chords' surfaces (the
// orbits themselves come from the kernel's orbit_labels).
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace hexcomb::detail {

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
