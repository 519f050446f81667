// Canonical form of a closed quad surface up to isomorphism, mirror images
// included, by the smallest breadth-first code over all starting flags
// (face, corner, orientation): O(F) per start, O(F^2) in all, no dependency.
// Only starts whose corner degrees are the largest in lexicographic order are
// tried, which keeps the form an invariant and cuts most starts.
//
// Two surfaces have the same code iff they are isomorphic (possibly by a
// mirror); each start reaching the smallest code gives one labelling, and
// two labellings differ by an automorphism.
#pragma once

#include "hexcomb/surface/quad_soup.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hexcomb {

struct Canonical_labelling {
  bool mirrored = false;            // the code reads the faces in reverse orientation
  std::vector<std::uint16_t> label;  // label of vertices[i] (Canonical_form::vertices)
};

struct Canonical_form {
  std::u16string code;
  std::vector<Vertex_id> vertices;  // the surface's vertex ids, ascending
  // Every labelling reaching the code (only the first when not all were asked for).
  std::vector<Canonical_labelling> labellings;
};

// faces: a closed oriented quad surface (every directed edge once, with its
// reverse), any vertex ids.
Canonical_form canonical_form(const std::vector<Quad>& faces, bool all_labellings);
// A surface's quads, in their order.
inline Canonical_form canonical_form(const Quad_map<Quad>& quads, bool all_labellings) {
  return canonical_form(quads.values(), all_labellings);
}

// The isomorphism between two surfaces of the same code that takes labelling
// la of a to labelling lb of b: indexed by a's vertex ids (up to the largest),
// the vertex of b with the same label, or -1 (max) for an id not on a.  It
// reverses orientation when exactly one of the two labellings is mirrored.
Vertex_map<Vertex_id> labelled_isomorphism(const Canonical_form& a, std::size_t la, const Canonical_form& b,
                                           std::size_t lb);

class Cavity;
// A key for the search state (research-algorithms.md §3.4 caveat): the
// cavity's code followed by, for every placed hex with two or more cavity
// vertices, those vertices with the hex's edges and faces among them, in the
// smallest of the labellings of form (which must hold all labellings of the
// cavity's faces).  Every later check (§3.3 (c), (d)) depends on nothing
// else, so states with equal keys have the same futures.
std::u16string cavity_state_key(const Cavity& cavity, const Canonical_form& form);

}  // namespace hexcomb
