// The paper's central claim (Suzuki, Takahashi & Shepherd 2005, sections 3
// and 4.1), checked on the sheets of a hex mesh: an interior surface bounded
// by one chord with exactly two self-intersecting points, joined by one
// self-intersection curve, is orientable if and only if the two points have
// identical type (equal minimum orders in a window).
//
// In a hex mesh the interior surfaces are the sheets, the chords their
// boundary chords, and a self-intersection curve a column of hexes (a hex
// chord) along which the sheet meets itself, ending on the boundary in the two
// quads where the chord crosses itself.
#pragma once

#include "hexcomb/surface/point_type.hpp"
#include "hexcomb/volume/hex_chords.hpp"
#include "hexcomb/volume/hex_mesh.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <cstddef>
#include <vector>

namespace hexcomb {

struct Sheet_claim_case {
  std::size_t sheet = 0;              // index in sheets(mesh)
  Quad_index boundary_quads[2] = {};  // the two self-intersecting points, as boundary quads
  Point_type type = Point_type::identical;
  bool orientable = true;
  long euler_characteristic = 1;
  std::size_t triple_points = 0;      // hexes the sheet crosses in three directions
  bool agrees() const { return orientable == (type == Point_type::identical); }
  // The relation found to hold where the claim fails (notes/issue-7.md): the
  // type decides the parity of the Euler characteristic plus the triple
  // points, identical for odd.  For a disk with one self-intersection curve
  // (odd) and a Möbius band (even), both without triple points, it is the
  // paper's claim; a surface with more topology, such as a Klein bottle less
  // a disk (Euler characteristic -1, non-orientable), can have identical type.
  bool parity_agrees() const {
    return (type == Point_type::identical) == ((euler_characteristic + static_cast<long>(triple_points)) % 2 != 0);
  }
};

// A sheet bounded by one chord whose self-intersecting points (four or more)
// are all joined in pairs by columns.  Recorded, not judged: the paper
// composes such surfaces from basic surfaces of triple-circuits (section 5),
// whose base points need not be the pairs the columns join, so the types of
// the joined pairs are not claimed to decide orientability.
struct Sheet_pairs_case {
  std::size_t sheet = 0;
  std::size_t pairs = 0;
  std::size_t identical_pairs = 0;
  bool orientable = true;
};

struct Sheet_claim_report {
  std::size_t sheets = 0;             // all sheets of the mesh
  std::size_t one_chord_two_points = 0;  // bounded by one chord with exactly two self-intersecting points
  std::vector<Sheet_claim_case> cases;   // of those, the ones joined by exactly one column: the claim's scope
  std::vector<Sheet_pairs_case> paired;  // four or more points, all joined in pairs by columns
  std::size_t counterexamples() const;
};

// The claim on every sheet of a mesh whose boundary is a quad sphere (throws
// Surface_error otherwise).  Boundary quads are numbered as in
// Hex_mesh::boundary().
Sheet_claim_report check_sheet_claim(const Hex_mesh& mesh);
// The same with the mesh's sheets and hex chords already analysed.
Sheet_claim_report check_sheet_claim(const Hex_mesh& mesh, const Sheet_analysis& sheets, const Hex_chord_analysis& columns);

}  // namespace hexcomb
