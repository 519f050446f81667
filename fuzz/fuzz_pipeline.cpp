// The meshing pipeline on random surfaces: the bytes choose a random quad
// sphere (size, seed, parity, 3-connectivity) and the search budget, then
// mesh_surface(--strategy auto) runs.  Since auto ends with the linear
// construction, every hexable input must come back as a mesh that passes
// the certificate with exactly this surface as boundary, and every other
// input must be rejected with a reason that is true (odd, not 3-connected).
#include "fuzz_support.hpp"

#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/random_surface.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <string>

using namespace hexcomb;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  Random_surface_options random;
  random.odd = in.ConsumeIntegralInRange<int>(0, 7) == 0;
  random.three_connected = in.ConsumeIntegralInRange<int>(0, 5) != 0;
  // Mostly sizes the search handles, sometimes larger ones.
  const std::size_t quads = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::size_t>(6, 24)
                                             : in.ConsumeIntegralInRange<std::size_t>(6, 240);
  const auto seed = in.ConsumeIntegral<std::uint64_t>();
  const Quad_soup soup = random_quad_sphere(quads, seed, random);
  const Quad_surface surface = Quad_surface::from_soup(soup);  // throws (a crash here) if the generator is wrong
  const auto problems = hexability_problems(surface);
  fuzz::require(problems.empty() == (!random.odd && random.three_connected), "generator returned the wrong class");

  Mesh_options options;
  options.strategy = Strategy::automatic;
  options.place_vertices = false;
  // Node limits, not time, keep runs reproducible.
  options.search.node_limit = in.ConsumeIntegralInRange<std::uint64_t>(1, 20000);
  // Bounded well inside libFuzzer's per-input timeout (25 s in CI), with the
  // sanitizers and a loaded machine: 400-quad inputs with 5 s + 3 s took up
  // to 20 s there.
  options.search.time_limit_seconds = 2;
  options.arrangement.time_limit_seconds = 1.5;
  // Sometimes composition's constrained search too (Search_options::accept).
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0) options.arrangement.composition.column_search_seconds = 0.3;
  try {
    const Mesh_result r = mesh_surface(surface, options);
    fuzz::require(problems.empty(), "a mesh was returned for a surface that bounds none");
    fuzz::require(r.certificate.valid(), "the returned certificate is not valid");
    fuzz::require(certify(r.mesh, &soup).valid(), "the returned mesh fails an independent certify()");
    fuzz::require(r.mesh.vertex_count() >= soup.vertex_count, "the mesh lost input vertices");
  } catch (const Mesh_failure& f) {
    const std::string why = f.what();
    if (f.kind() != Mesh_failure::Kind::no_mesh) fuzz::fail("auto failed on a surface with a mesh: " + why);
    fuzz::require(!problems.empty(), "a hexable surface was rejected as having no mesh");
    fuzz::require(why.find(problems.front().message()) != std::string::npos,
                  "the rejection does not name the surface's first problem");
  }
  return 0;
}
