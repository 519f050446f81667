// Chords that cross themselves, made simpler by hexes glued onto the boundary.
//
// Two self-crossings p and q of a chord c form a lens when two arcs of c join
// them without crossing c in between, and the closed curve of the two arcs
// bounds a disk with a corner at p and at q on the same side.  The rest of c
// stays out of that disk (it would have to cross an arc); other chords'
// strands pass through it.  Hexes glued onto the boundary act on the chord
// arrangement as the Reidemeister moves act on curves:
//  - a corner flip (a hex onto the three quads at a degree-3 vertex, a
//    triangle of three strands) moves each of the three crossings across the
//    opposite strand;
//  - a wedge flip (a hex onto the four quads around an edge whose ends have
//    degree 3) removes two crossings of the same two strands.
// A lens is emptied by corner flips, each of which moves its apex p across
// the strand next to it or pushes a crossing of two strands inside it out
// across an arc, and closed by a wedge flip that removes p and q.  Each of
// these lowers (strands + 2 * crossings) inside the lens, so a lens they
// empty alone costs that many hexes at most; where none applies, a short
// search and the merge of two odd chords (untangling.cpp) add flips that
// need not.  In the ball, the lens's flips trace the self-
// intersection curve of c's surface that joins p and q (the regular homotopy
// of the chords in Mitchell's existence proof, shelled as in Müller-Hannemann's
// dual cycle elimination), so removing lenses is the pairing of
// self-intersection points, done on the boundary where each step is one hex.
//
// Lenses are taken smallest first.  A chord with an odd number of
// self-crossings keeps one; what cannot be emptied (a flip would break the
// surface's 3-connectivity or meet the hexes placed so far badly) is left.
// Every flip passes the checks of the hex-insertion search (cavity.hpp), so
// the surface stays a polyhedral quad sphere and the hexes a valid partial
// mesh; the caller certifies the whole result once.
#pragma once

#include "glued_stage.hpp"

#include "hexcomb/surface/quad_soup.hpp"
#include "hexcomb/volume/hex_mesh.hpp"

#include <cstddef>
#include <vector>

namespace hexcomb {

struct Untangling_options {
  std::size_t max_hexes = 2'000'000;
  // Above one_flip_per_walk_max_quads: rounds after the fewest
  // self-crossings so far before giving up (up to it: flips, twice the
  // quads).
  // A lens is emptied one flip a round, so a large one takes hundreds.
  std::size_t stall_rounds = 1000;
  // Arcs of lenses looked for: up to first_arc quads, doubled up to max_arc
  // while no lens flips.
  std::size_t first_arc = 32;
  std::size_t max_arc = 512;
  // Up to this many quads, the lens candidates are those of the surface
  // after every flip (the smallest lens first, always; kept up to date
  // through corner flips, found again after the others); above, the chords
  // are walked again after one flip in every lens.
  // One flip per walk leaves smaller cores than rounds on three of the four
  // 10,000-quad gmsh surfaces (8 to 27% fewer quads, notes/issue-16.md),
  // in 9 to 70 s each.
  std::size_t one_flip_per_walk_max_quads = 16'000;
  // When no lens shrinks: a search of up to search_depth flips of any kind
  // around the smallest search_lenses lenses, at most search_nodes flips
  // tried, for fewer self-crossings.
  std::size_t search_lenses = 4;
  int search_depth = 2;
  std::size_t search_nodes = 20'000;
  // Up to this many quads, of the states with the fewest self-crossings the
  // one with the fewest quads is kept (a wedge flip after the last lens
  // closed removes two crossings of other strands and two quads, which the
  // core would cost); above, the first of them.  Over 64 random spheres of
  // 200 to 6,400 quads and the ten q100/q1k gmsh surfaces this keeps fewer
  // hexes on 26 inputs and more on 7 (-0.5% in all, -6.8% on the gmsh ones).
  // Without the bound sphere_10k's second untangling (5,104 quads) stops on
  // a larger core and the mesh gets 8% more hexes; the bound is below it
  // (notes/issue-16.md).
  std::size_t fewest_quads_max_quads = 3200;
};

struct Untangling : Glued_stage {
  // One hex each.  Corner flips move crossings; wedge flips remove two
  // (they close lenses); strip flips reconnect strands (from the search, and
  // the merge of two chords of odd self-crossings into one).
  std::size_t corner_flips = 0;
  std::size_t wedge_flips = 0;
  std::size_t strip_flips = 0;
  std::size_t self_crossings_before = 0;
  std::size_t self_crossings_after = 0;
};

// surface: a closed polyhedral quad sphere, oriented outward.  placed: hexes
// already on its other side that touch it (a shell's inner hexes), with
// surface vertices by their ids and their other vertices numbered from
// surface.vertex_count; every flip is checked against them as against its
// own.  The result numbers its new vertices from surface.vertex_count.
Untangling untangle_chords(const Quad_soup& surface, const std::vector<Hex>& placed = {},
                           const Untangling_options& options = {});

}  // namespace hexcomb
