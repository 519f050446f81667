// Meshes a quad surface with the strategy facade, checks the certificate
// again against the input surface itself, says how the mesh was made, and
// writes it.
//
//   example_mesh_and_certify SURFACE OUT.vtk|.msh|.nas|.mesh
//
// Exit 0 when the mesh certifies and is written, 1 when it does not certify,
// 3 for a malformed file, 4 when no mesh exists, 5 when a limit was reached.
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/volume/certificate.hpp"

#include <fmt/format.h>

#include <exception>

using namespace hexcomb;

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: {} SURFACE OUT\n", argv[0]);
    return 2;
  }
  try {
    const Quad_soup soup = io::read_surface(argv[1]);
    Mesh_options options;  // Strategy::automatic: search, then arrangement, then construction
    const Mesh_result r = mesh_surface(Quad_surface::from_soup(soup), options);
    fmt::print("{} hexes by {} in {:.2f} s; source: {}\n", r.mesh.hex_count(), r.strategy, r.seconds, source_of(r));
    if (r.stored_hexes > 0) fmt::print("  {} of them from a stored mesh\n", r.stored_hexes);

    // mesh_surface only returns certified meshes; certifying once more with
    // the input's quads also checks that the boundary is that surface,
    // vertex for vertex (output meshes keep the input's vertex ids).
    const Certificate c = certify(r.mesh, &soup);
    if (!c.valid()) {
      fmt::print("not certified: {} violations, first: {}\n", c.violation_count, c.violations.front().detail);
      return 1;
    }
    fmt::print("certified: yes, boundary equal to {}\n", argv[1]);
    io::write_hex_mesh(argv[2], r.mesh);  // atomic: nothing is left on failure
    fmt::print("written to {}\n", argv[2]);
    return 0;
  } catch (const Mesh_failure& e) {
    fmt::print(stderr, "{}\n", e.what());
    return e.kind() == Mesh_failure::Kind::no_mesh ? 4 : 1;  // 4 as the CLI says "no mesh exists"
  } catch (const std::exception& e) {  // io::Input_error, Surface_error, io::Output_error
    fmt::print(stderr, "{}\n", e.what());
    return 3;
  }
}
