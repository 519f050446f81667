#include "mesh_fields.hpp"

#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/volume/reference_hex.hpp"

namespace hexcomb::cli {

io::Vtk_fields mesh_fields(const Hex_mesh& mesh, const Sheet_labels& sheets, const std::string& strategy) {
  io::Vtk_fields f;
  const std::size_t n = mesh.hex_count();
  // The sheets dual to the edges parallel to 0-1, 0-3 and 0-4.
  constexpr auto direction = [](int a, int b) {
    return static_cast<std::size_t>(
        reference_hex::edge_direction[static_cast<std::size_t>(reference_hex::edge_between(a, b))]);
  };
  constexpr std::array<std::size_t, 3> directions = {direction(0, 1), direction(0, 3), direction(0, 4)};
  const char* names[3] = {"sheet_i", "sheet_j", "sheet_k"};
  for (int d = 0; d < 3; ++d) {
    std::vector<double> ids;
    for (const auto& of_hex : sheets.of_hex) ids.push_back(of_hex[directions[static_cast<std::size_t>(d)]]);
    f.cell_data.emplace_back(names[d], std::move(ids));
  }
  if (mesh.has_points())
    f.cell_data.emplace_back("scaled_jacobian", geometry::scaled_jacobians(mesh.hexes(), mesh.points()).values());
  double code = 0;
  try {
    code = static_cast<double>(strategy_from_string(strategy));
  } catch (const std::invalid_argument&) {
  }
  f.cell_data.emplace_back("strategy", std::vector<double>(n, code));
  std::vector<double> boundary(mesh.vertex_count(), 0.0);
  for (const Quad& q : mesh.boundary().quads)
    for (Vertex_id v : q) boundary[v.index()] = 1;
  f.point_data.emplace_back("boundary", std::move(boundary));
  return f;
}

}  // namespace hexcomb::cli
