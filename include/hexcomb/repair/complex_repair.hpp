// Recovery of a hex complex into a valid mesh: the paper's cylinders on its
// arrangement, for the stages a Hex_mesh cannot hold.
//
// While the complex is no mesh (Hex_complex::mesh_problem): a face glued to
// its own hex gets a pillow around it (a closed cylinder crossing that curve
// segment twice, Layer::pillow), or, where the face reaches the boundary,
// its hex is pillowed; otherwise the hex the problem names is pillowed.
// Then repair() pillows the mesh until it certifies.  When that stalls, the
// whole is tried again with a pillow around every hex of the complex first.
// Pillows keep the boundary quads, so the result is bounded by the
// complex's boundary.
#pragma once

#include "hexcomb/repair/repair.hpp"
#include "hexcomb/volume/hex_complex.hpp"

#include <string>

namespace hexcomb {

struct Complex_repair_result {
  Repair_result repair;               // of the mesh, once there was one
  std::size_t complex_pillows = 0;    // pillows before it was a mesh
  std::size_t hexes_as_mesh = 0;      // hexes when it first was one
  bool every_hex_pillowed = false;    // the second try
  std::string reason;                 // why it never became a mesh (repair.reason otherwise)
  bool ok() const { return repair.ok(); }
};

Complex_repair_result repair_complex(const Hex_complex& complex, const Repair_options& options = {});

}  // namespace hexcomb
