// Summaries of per-hex scaled Jacobians: the figures a mesh-quality report
// gives (min, mean, a histogram, the count of hexes that are not positive),
// for a whole mesh or for a subset of its hexes such as one sheet.
#pragma once

#include "hexcomb/volume/hex_index.hpp"

#include <array>
#include <cstddef>
#include <span>

namespace hexcomb::geometry {

// Histogram bins [-1,0), [0,0.2), [0.2,0.4), [0.4,0.6), [0.6,0.8), [0.8,1]:
// everything below 0 is unusable, and Knupp's acceptable range starts at 0.5.
inline constexpr std::array<double, 7> quality_bin_edges{-1.0, 0.0, 0.2, 0.4, 0.6, 0.8, 1.0};

struct Quality_summary {
  std::size_t hexes = 0;
  double min = 0;
  double mean = 0;
  double max = 0;
  std::size_t inverted = 0;  // scaled Jacobian <= 0: inverted or degenerate somewhere
  std::array<std::size_t, quality_bin_edges.size() - 1> histogram{};
  double positive_fraction() const { return hexes == 0 ? 1.0 : double(hexes - inverted) / double(hexes); }
};

Quality_summary summarize_quality(const Hex_map<double>& scaled_jacobians);
// Over the listed hexes only.
Quality_summary summarize_quality(const Hex_map<double>& scaled_jacobians, std::span<const Hex_index> hexes);

}  // namespace hexcomb::geometry
