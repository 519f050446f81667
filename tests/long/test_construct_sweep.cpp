// Long sweep of the linear construction: 1,000 random even 3-connected quad
// spheres from 6 to 5,000 quads, and every even sphere of the gmsh corpus,
// with the pillowed and with the fitted templates.  Every mesh must pass the
// certificate, and fitted never has more hexes; hexes per quad are printed.
#include "corpus_path.hpp"

#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/strategy/construct.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <string>

using namespace hexcomb;

namespace {

struct Sweep {
  std::size_t meshed = 0;
  double min_ratio = 1e9, max_ratio = 0, min_fitted = 1e9, max_fitted = 0;

  // The certified hex count of s's construction with templates t (0 when invalid).
  static std::size_t certified(const Quad_surface& s, construct::Templates t) {
    const construct::Construction c = construct::construct_hexes(s, t);
    Quad_soup b;
    b.vertex_count = s.vertex_count();
    b.quads = s.quads();
    const Certificate cert = certify(Hex_mesh::from_hexes(c.hexes, c.vertex_count), &b, 3);
    CHECK_MESSAGE(cert.valid(), s.name(), ": ", cert.violation_count, " violations");
    return cert.valid() ? c.hexes.size() : 0;
  }

  void run(const Quad_surface& s) {
    const std::size_t pillowed = certified(s, construct::Templates::pillowed);
    const std::size_t fitted = certified(s, construct::Templates::fitted);
    if (pillowed == 0 || fitted == 0) return;
    CHECK(fitted <= pillowed);
    ++meshed;
    const auto quads = static_cast<double>(s.quad_count());
    min_ratio = std::min(min_ratio, static_cast<double>(pillowed) / quads);
    max_ratio = std::max(max_ratio, static_cast<double>(pillowed) / quads);
    min_fitted = std::min(min_fitted, static_cast<double>(fitted) / quads);
    max_fitted = std::max(max_fitted, static_cast<double>(fitted) / quads);
  }

  std::string ratios() const {
    return fmt::format("pillowed {:.2f} to {:.2f}, fitted {:.2f} to {:.2f} hexes per quad", min_ratio, max_ratio,
                       min_fitted, max_fitted);
  }
};

}  // namespace

TEST_CASE("construction on 1,000 random even 3-connected spheres with 6 to 5,000 quads") {
  Sweep sweep;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const std::size_t quads = 6 + (seed * 7919 % 4995);
    const Quad_surface s = Quad_surface::from_soup(random_quad_sphere(quads, seed));
    REQUIRE(hexability_problems(s).empty());
    sweep.run(s);
  }
  CHECK(sweep.meshed == 1000);
  MESSAGE(fmt::format("random: {} certified, {}", sweep.meshed, sweep.ratios()));
}

TEST_CASE("construction on every even sphere of the gmsh corpus") {
  Sweep sweep;
  std::size_t spheres = 0;
  for (const char* shape : {"sphere", "box", "cylinder", "lshape", "box_blossom", "cylinder_blossom", "lshape_blossom"})
    for (const char* size : {"q100", "q1k"}) {
      const std::string file = fmt::format("gmsh/{}_{}.txt", shape, size);
      for (const Quad_soup& soup : io::read_surfaces(test::corpus(file))) {
        const Quad_surface s = Quad_surface::from_soup(soup);
        if (!hexability_problems(s).empty()) continue;  // the blossom meshes are odd or not 3-connected
        ++spheres;
        sweep.run(s);
      }
    }
  CHECK(spheres >= 10);
  CHECK(sweep.meshed == spheres);
  MESSAGE(fmt::format("gmsh: {} of {} even spheres certified, {}", sweep.meshed, spheres, sweep.ratios()));
}
