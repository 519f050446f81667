#include "arrangement_complex.hpp"

#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace hexcomb {

Arrangement_complex Arrangement_complex::from_hex_mesh(const Hex_mesh& mesh) {
  Arrangement_complex a;
  a.map_ = mesh.map().dual();
  a.vertex_count_ = mesh.vertex_count();
  a.chamber_vertex_.resize(mesh.map().number_of_darts());
  for (Dart d : mesh.map().darts()) a.chamber_vertex_[d] = mesh.vertex(d);
  return a;
}

std::size_t Arrangement_complex::boundary_crossings() const {
  std::size_t n = 0;
  for (Dart d : map_.one_dart_per_cell(1))
    for (Dart e : map_.darts_of_orbit(d, cell_alphas<3>(1)))
      if (map_.is_free(e, 0)) {
        ++n;
        break;
      }
  return n;
}

Hex_mesh Arrangement_complex::to_hex_mesh() const {
  // The star of a triple point is matched flag for flag with the one hex of a
  // reference mesh, whose darts are the local darts of reference_hex.hpp.
  static const Hex_mesh reference = Hex_mesh::from_hexes({make_hex({0, 1, 2, 3, 4, 5, 6, 7})}, 8);
  constexpr int unmatched = -1;
  Dart_map<int> local(map_.number_of_darts(), unmatched);
  std::vector<Dart> triple_points;
  for (Dart d : map_.one_dart_per_cell(0)) triple_points.push_back(d);
  std::vector<Hex> hexes;
  for (Dart d0 : triple_points) {
    std::array<Dart, reference_hex::darts> dart_of{};
    dart_of.fill(null_dart);
    std::vector<Dart> queue{d0};
    local[d0] = 0;
    dart_of[0] = d0;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const Dart d = queue[i];
      const int k = local[d];
      for (int j = 0; j < 3; ++j) {
        const Dart e = map_.alpha(d, 3 - j);
        const int l = Hex_mesh::local_dart(reference.map().alpha(Hex_mesh::dart(Hex_index(0), k), j));
        if (local[e] == unmatched && dart_of[static_cast<std::size_t>(l)] == null_dart) {
          local[e] = l;
          dart_of[static_cast<std::size_t>(l)] = e;
          queue.push_back(e);
        } else if (local[e] != l || dart_of[static_cast<std::size_t>(l)] != e) {
          throw std::invalid_argument(
              fmt::format("Arrangement_complex: the triple point of dart {} is not dual to a hex", d0.index()));
        }
      }
    }
    if (queue.size() != reference_hex::darts)
      throw std::invalid_argument(fmt::format("Arrangement_complex: the triple point of dart {} has {} flags, not {}",
                                              d0.index(), queue.size(), reference_hex::darts));
    Hex h{};
    for (int k = 0; k < reference_hex::darts; ++k)
      h[static_cast<std::size_t>(reference_hex::corner_of(k))] = chamber_vertex_[dart_of[static_cast<std::size_t>(k)]];
    hexes.push_back(h);
  }
  return Hex_mesh::from_hexes(std::move(hexes), vertex_count_);
}

Convexity_report convexity(const Arrangement_complex& complex) {
  const Gmap<3>& g = complex.map();
  const auto [point, points] = g.orbit_labels(cell_alphas<3>(0));
  const auto [segment, segments] = g.orbit_labels(cell_alphas<3>(1));
  const auto [patch, patches] = g.orbit_labels(cell_alphas<3>(2));
  // Ends of every curve segment (alpha_0 crosses from one end to the other)
  // and the patches around it.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends(segments, {0, 0});
  std::vector<bool> open_end(segments, false);
  std::vector<std::vector<std::uint32_t>> segments_of_patch(patches);
  for (Dart d : g.darts()) {
    const std::uint32_t s = segment[d];
    if (g.is_free(d, 0)) open_end[s] = true;
    else ends[s] = std::minmax(point[d], point[g.alpha(d, 0)]);
    auto& list = segments_of_patch[patch[d]];
    if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
  }
  Convexity_report report;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> joins;
  for (std::uint32_t s = 0; s < segments; ++s)
    if (!open_end[s] && ++joins[ends[s]] == 2) report.double_edges.push_back(ends[s]);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> shared;
  for (const auto& list : segments_of_patch)
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const auto key = std::minmax(list[i], list[j]);
        if (++shared[key] == 2) report.segments_sharing_patches.push_back(key);
      }
  std::sort(report.double_edges.begin(), report.double_edges.end());
  std::sort(report.segments_sharing_patches.begin(), report.segments_sharing_patches.end());
  return report;
}

}  // namespace hexcomb
