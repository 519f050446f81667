// Independent agreement: gmsh's Plugin(AnalyseMeshQuality) IGE measure ("the
// scaled Jacobian for quads and hexes", gmsh manual) on our .msh output
// against our scaled Jacobian, hex by hex.  Without gmsh each case says so
// and ctest reports it as skipped, not passed (tests/CMakeLists.txt).
#include <doctest/doctest.h>

#include "needs_program.hpp"

#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/geometry/scaled_jacobian.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using namespace hexcomb;

namespace {


// gmsh's per-element IGE values, in element order, read back from the view
// the plugin creates ("SH(coordinates){value, ...};" one line per hex).
std::vector<double> gmsh_ige(const std::filesystem::path& msh) {
  const auto dir = msh.parent_path();
  {
    std::ofstream geo(dir / "quality.geo");
    geo << "Merge \"" << msh.string() << "\";\n"
        << "Plugin(AnalyseMeshQuality).JacobianDeterminant = 0;\n"
        << "Plugin(AnalyseMeshQuality).IGEMeasure = 1;\n"
        << "Plugin(AnalyseMeshQuality).ICNMeasure = 0;\n"
        << "Plugin(AnalyseMeshQuality).DimensionOfElements = 3;\n"
        << "Plugin(AnalyseMeshQuality).CreateView = 1;\n"
        << "Plugin(AnalyseMeshQuality).Run;\n"
        << "Save View[0] \"" << (dir / "ige.pos").string() << "\";\n";
  }
  const std::string cmd = "gmsh -nopopup " + (dir / "quality.geo").string() + " - > " + (dir / "gmsh.log").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream pos(dir / "ige.pos");
  REQUIRE(pos);
  std::vector<double> values;
  std::string line;
  while (std::getline(pos, line)) {
    if (line.rfind("SH(", 0) != 0) continue;
    const auto brace = line.find('{');
    REQUIRE(brace != std::string::npos);
    values.push_back(std::stod(line.substr(brace + 1)));
  }
  return values;
}

void check_agreement(const Hex_mesh& mesh, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexcomb_gmsh_" + name);
  std::filesystem::create_directories(dir);
  const auto msh = dir / (name + ".msh");
  io::write_hex_mesh(msh.string(), mesh);
  const std::vector<double> ige = gmsh_ige(msh);
  const std::vector<double> sj = geometry::scaled_jacobians(mesh.hexes(), mesh.points()).values();
  REQUIRE(ige.size() == sj.size());
  for (std::size_t h = 0; h < sj.size(); ++h) {
    CAPTURE(h);
    CAPTURE(sj[h]);
    CAPTURE(ige[h]);
    CHECK(std::abs(ige[h] - sj[h]) <= 1e-3);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST_CASE("gmsh's IGE equals our scaled Jacobian on distorted hexes") {
  if (!test::needs_program("gmsh")) return;
  // Every vertex of a 4^3 grid moved at random: hexes of many shapes, all
  // still positive (moves below a quarter of the spacing).
  Hex_mesh mesh = hex_grid(4, 4, 4);
  Vertex_map<Point> points = mesh.points();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.24, 0.24);
  for (Point& p : points)
    for (double& x : p) x += u(rng);
  mesh.set_points(points);
  const auto sj = geometry::scaled_jacobians(mesh.hexes(), mesh.points());
  REQUIRE(*std::min_element(sj.begin(), sj.end()) > 0);
  REQUIRE(*std::max_element(sj.begin(), sj.end()) < 0.999);
  check_agreement(mesh, "distorted_grid");
}

TEST_CASE("gmsh's IGE equals our scaled Jacobian after placement on a curved boundary") {
  if (!test::needs_program("gmsh")) return;
  // A grid bent into a half annulus, interior placed by the library.
  Hex_mesh mesh = hex_grid(3, 6, 2);
  Vertex_map<Point> points = mesh.points();
  for (Point& p : points) {
    const double r = 1.5 + p[0], phi = p[1] * M_PI / 6;
    p = {r * std::cos(phi), r * std::sin(phi), 0.7 * p[2]};
  }
  mesh.set_points(points);
  geometry::place_interior_vertices(mesh);
  check_agreement(mesh, "half_annulus");
}
