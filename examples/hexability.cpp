// Reads a quad surface, says whether a hex mesh can have it as its boundary
// (and, when not, why), and lists its chords: the dual cycles whose interior
// surfaces the paper's method inserts one after another.
//
//   example_hexability SURFACE
//
// Exit 0 when hexable, 4 when not (the codes of `hexcomb info`), 3 when the
// file is malformed.
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/surface/chord_analysis.hpp"
#include "hexcomb/surface/quad_surface.hpp"

#include <fmt/format.h>

#include <exception>

using namespace hexcomb;

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: {} SURFACE\n", argv[0]);
    return 2;
  }
  try {
    // from_soup checks the structural rules (closed, manifold, oriented,
    // connected) and throws Surface_error naming the first that fails.
    const Quad_surface s = Quad_surface::from_soup(io::read_surface(argv[1]));
    const std::vector<Surface_problem> problems = hexability_problems(s);
    fmt::print("{}: {} quads, hexable: {}\n", argv[1], s.quad_count(), problems.empty() ? "yes" : "no");
    for (const Surface_problem& p : problems) fmt::print("  why not: {}\n", p.message());
    // Window orders need a sphere; without one, the chords alone still exist.
    if (s.genus() != 0) return 4;

    const Chord_analysis a = analyze_chords(s);
    fmt::print("{} chords\n", a.chords.size());
    for (std::size_t c = 0; c < a.chords.size(); ++c) {
      const Chord_report& r = a.reports[c];
      fmt::print("  chord {}: length {}, {} self-intersections, surface {}", c, a.chords.length(c), r.points.size(),
                 to_string(r.surface_class));
      // The minimum order of each self-intersecting point; equal ones are of
      // identical type, the pairs between which a surface can cross itself.
      for (const Self_intersection_point& p : r.points) fmt::print(" [quad {}: order {}]", p.quad, p.minimum_order);
      fmt::print("\n");
    }
    return problems.empty() ? 0 : 4;
  } catch (const std::exception& e) {  // io::Input_error, Surface_error
    fmt::print(stderr, "{}\n", e.what());
    return 3;
  }
}
