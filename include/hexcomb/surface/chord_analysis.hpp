// The whole chord analysis of a quad sphere in one call (what `hexcomb
// chords` reports): chords, window orders, self-intersecting points and their
// types, the surface class of every chord, circuit decompositions (enumerated
// up to a few points, and one greedy pairing at any number), and the
// connected cycles of chord pairs that must bound one surface together.
#pragma once

#include "hexcomb/surface/circuits.hpp"
#include "hexcomb/surface/connected_cycle.hpp"
#include "hexcomb/surface/self_intersection_pairing.hpp"

#include <optional>
#include <vector>

namespace hexcomb {

struct Chord_analysis_options {
  // Chords (or connected cycles) with more self-intersecting points than this
  // are classified but not decomposed (the enumeration grows fast).
  std::size_t max_points = 16;
  Decomposition_options decomposition;
  // At most this many pairs of chords with an odd number of self-intersections
  // are connected (§4.2), in lexicographic order, and only pairs whose
  // connected cycle has at most max_points self-intersecting points.
  std::size_t max_connected_pairs = 8;
};

struct Circuit_report {
  Closed_curve curve;
  bool decomposed = false;  // false when over max_points or without points
  std::vector<Circuit> circuits;
  std::vector<Triple_circuit> triple_circuits;  // on the whole curve
  std::vector<Decomposition> decompositions;    // best first
};

struct Chord_report {
  std::vector<Self_intersection_point> points;
  Surface_class surface_class = Surface_class::disk;
  Circuit_report circuits;
  Self_intersection_pairing pairing;  // at any number of points
};

struct Connected_report {
  Connected_cycle cycle;
  Surface_class surface_class = Surface_class::disk;
  std::optional<Point_type> pair_type;  // when the connected cycle has exactly two points
  Circuit_report circuits;
};

struct Chord_analysis {
  Chords chords;
  std::optional<Window_orders> window;      // empty when the surface is not a sphere
  std::vector<Chord_report> reports;        // per chord, when there is a window
  std::vector<Connected_report> connected;  // pairs of chords with odd self-intersection counts (see options)
};

// window: a quad, or the default_window_quad; corner: where infinity lies in it.
Chord_analysis analyze_chords(const Quad_surface& surface, std::optional<Quad_index> window = std::nullopt,
                              int corner = 0, const Chord_analysis_options& options = {});

// Circuits, triple-circuits and decompositions of a closed curve, within the limits.
Circuit_report report_circuits(Closed_curve curve, const Chord_analysis_options& options);

}  // namespace hexcomb
