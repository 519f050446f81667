#include "quality_json.hpp"

#include "hexcomb/geometry/scaled_jacobian.hpp"

#include <fmt/format.h>

namespace hexcomb::cli {

nlohmann::json to_json(const geometry::Quality_summary& q) {
  nlohmann::json bins = nlohmann::json::array();
  for (std::size_t i = 0; i < q.histogram.size(); ++i)
    bins.push_back({{"from", geometry::quality_bin_edges[i]}, {"to", geometry::quality_bin_edges[i + 1]}, {"hexes", q.histogram[i]}});
  return {{"hexes", q.hexes},
          {"min_scaled_jacobian", q.min},
          {"mean_scaled_jacobian", q.mean},
          {"max_scaled_jacobian", q.max},
          {"inverted", q.inverted},
          {"positive_fraction", q.positive_fraction()},
          {"histogram", bins}};
}

std::optional<Mesh_quality> mesh_quality(const Hex_mesh& mesh, const Sheet_labels& sheets) {
  if (!mesh.has_points()) return std::nullopt;
  const Hex_map<double> sj = geometry::scaled_jacobians(mesh.hexes(), mesh.points());
  Mesh_quality q{geometry::summarize_quality(sj), {}};
  for (const std::vector<Hex_index>& hexes : sheets.hexes_of_sheets())
    q.sheets.push_back(geometry::summarize_quality(sj, hexes));
  return q;
}

nlohmann::json to_json(const std::optional<Mesh_quality>& q) {
  if (!q) return nullptr;
  nlohmann::json j = to_json(q->mesh);
  nlohmann::json per_sheet = nlohmann::json::array();
  // Per sheet the histogram is the counts alone, over the bins listed once.
  for (std::size_t s = 0; s < q->sheets.size(); ++s) {
    const geometry::Quality_summary& sq = q->sheets[s];
    per_sheet.push_back({{"sheet", s},
                         {"hexes", sq.hexes},
                         {"min_scaled_jacobian", sq.min},
                         {"mean_scaled_jacobian", sq.mean},
                         {"inverted", sq.inverted},
                         {"histogram", sq.histogram}});
  }
  j["histogram_edges"] = geometry::quality_bin_edges;
  j["sheets"] = std::move(per_sheet);
  return j;
}

nlohmann::json quality_json(const Hex_mesh& mesh, const Sheet_labels& sheets) {
  return to_json(mesh_quality(mesh, sheets));
}

nlohmann::json quality_json(const Hex_mesh& mesh) { return quality_json(mesh, sheet_labels(mesh)); }

std::string geometry_verdict(const std::optional<Mesh_quality>& q) {
  if (!q) return "geometry: none (no coordinates)";
  return fmt::format("geometry: {} of {} hexes inverted, min scaled Jacobian {:.4g}", q->mesh.inverted, q->mesh.hexes,
                     q->mesh.min);
}

}  // namespace hexcomb::cli
