// Repair of an invalid hex mesh by pillowing (cylinder insertion), keeping its
// boundary quads: the paper's convexity recovery (Suzuki, Takahashi &
// Shepherd 2005, section 6) and doublet removal (Mitchell & Tautges 1995).
//
// The loop certifies the mesh, turns the violations of rules 2 and 4 (hex
// pairs sharing two faces, hexes meeting in something other than one face,
// edge and vertex links) into candidate shrink sets, pillows the candidate
// that removes the most violations per inserted hex, and certifies again,
// until the mesh is valid or no candidate helps.  Violations no pillow can
// remove stop it at once with the reason: a malformed hex (rule 1), a face in
// three hexes, a boundary other than the given surface, a domain that is not
// a ball, inconsistent orientation, or a boundary that is not 3-connected (no
// valid mesh of it exists at all).
#pragma once

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hexcomb {

struct Pillow_step;

struct Repair_options {
  std::size_t max_pillows = 64;        // pillow layers inserted at most
  std::size_t max_hexes = 200000;      // the repaired mesh never grows beyond this
  std::size_t max_candidates = 96;     // shrink sets tried per step
  double time_limit_seconds = 60.0;
  std::function<void(const Pillow_step&)> on_step;  // called after each pillow (progress)
};

enum class Repair_status {
  valid,          // certified (possibly with no pillow needed)
  unrepairable,   // a violation pillowing cannot remove; see reason
  no_boundary_mesh,  // the boundary admits no valid hex mesh at all (odd, not a sphere, not 3-connected)
  stalled,        // no candidate shrink set reduces the violations
  limit,          // a pillow, hex or time limit was reached
};
const char* to_string(Repair_status status);

struct Pillow_step {
  std::vector<Hex_index> shrink_set;    // hexes of the mesh before this step
  std::size_t hexes_added = 0;          // = quads of the shrink set's boundary
  std::size_t violations_before = 0;
  std::size_t violations_after = 0;
};

struct Repair_result {
  Repair_status status = Repair_status::stalled;
  std::optional<Hex_mesh> mesh;  // present only when status == valid; certified
  std::string reason;            // why not valid, empty when valid
  std::vector<Pillow_step> steps;
  Certificate certificate;       // of the last mesh reached (valid or not)
  std::size_t hexes_before = 0;
  bool ok() const { return status == Repair_status::valid; }
};

// Pillows mesh until it certifies with boundary (or, without one, with its
// own boundary quads, which pillowing never changes).
Repair_result repair(const Hex_mesh& mesh, const Quad_soup* boundary = nullptr, const Repair_options& options = {});

}  // namespace hexcomb
