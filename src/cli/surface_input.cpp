#include "surface_input.hpp"

#include "command.hpp"
#include "hexcomb/io/surface_io.hpp"

namespace hexcomb::cli {

Quad_surface load_surface(const std::string& path, std::size_t mesh) {
  return Quad_surface::from_soup(io::read_surface(path, mesh));
}

void add_mesh_option(CLI::App* sub, std::size_t& mesh) {
  sub->add_option("--mesh", mesh, "Which mesh of a multi-mesh file (0-based)")->capture_default_str()->check(non_negative());
}

nlohmann::json to_json(const Surface_problem& p) {
  return {{"rule", to_string(p.rule)}, {"detail", p.detail}, {"message", p.message()}};
}

}  // namespace hexcomb::cli
