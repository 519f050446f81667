#include "hexcomb/geometry/mesh_quality.hpp"

#include <algorithm>
#include <iterator>

namespace hexcomb::geometry {

namespace {
void add(Quality_summary& s, double v) {
  if (s.hexes == 0) s.min = s.max = v;
  s.min = std::min(s.min, v);
  s.max = std::max(s.max, v);
  s.mean += v;
  if (v <= 0) ++s.inverted;
  // The last bin is closed so that 1.0 is counted.
  auto bin = std::upper_bound(quality_bin_edges.begin() + 1, quality_bin_edges.end() - 1, v) - quality_bin_edges.begin() - 1;
  ++s.histogram[static_cast<std::size_t>(bin)];
  ++s.hexes;
}
void finish(Quality_summary& s) {
  if (s.hexes != 0) s.mean /= double(s.hexes);
}
}  // namespace

Quality_summary summarize_quality(const Hex_map<double>& scaled_jacobians) {
  Quality_summary s;
  for (double v : scaled_jacobians) add(s, v);
  finish(s);
  return s;
}

Quality_summary summarize_quality(const Hex_map<double>& scaled_jacobians, std::span<const Hex_index> hexes) {
  Quality_summary s;
  for (Hex_index h : hexes) add(s, scaled_jacobians[h]);
  finish(s);
  return s;
}

}  // namespace hexcomb::geometry
