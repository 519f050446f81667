#include "untangling.hpp"

#include "cavity.hpp"
#include "glued_stage.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace hexcomb {

namespace {

constexpr std::uint32_t none = 0xffffffffu;

// A chord's pass through a face: in through side `entry`, out through side
// entry + 2 (side k runs from corner k to corner k + 1).
struct Passage {
  std::uint32_t face;
  std::uint8_t entry;
};

int corner_of(const Quad& q, Vertex_id v) {
  int k = 0;
  while (q[static_cast<std::size_t>(k)] != v) ++k;
  return k;
}

// The side of the neighbouring face across each side of a cavity face, as
// one number 4g + j (side j of g runs the other way), kept up to date as
// flips are applied and undone.  A chord's walk crosses one side a step, and
// looking each next face up by its edge took most of the walks on surfaces
// of thousands of quads.
class Face_sides {
 public:
  explicit Face_sides(const Cavity& c) {
    for (std::uint32_t f : c.alive_face_ids()) link(c, f);
  }
  std::uint32_t across(std::uint32_t face, int side) const {
    return across_[4 * face + static_cast<std::uint32_t>(side)];
  }
  // Face f's sides and those facing them, once f is on the cavity (added, or
  // revived by an undo).
  void link(const Cavity& c, std::uint32_t f) {
    across_.resize(4 * c.face_slots(), none);
    const Quad& q = c.face(f);
    for (int k = 0; k < 4; ++k) {
      const Vertex_id a = q[static_cast<std::size_t>(k)], b = q[static_cast<std::size_t>((k + 1) % 4)];
      const std::uint32_t g = c.face_of_edge(b, a);
      const auto j = static_cast<std::uint32_t>(corner_of(c.face(g), b));
      across_[4 * f + static_cast<std::uint32_t>(k)] = 4 * g + j;
      across_[4 * g + j] = 4 * f + static_cast<std::uint32_t>(k);
    }
  }

 private:
  std::vector<std::uint32_t> across_;
};

Passage next_passage(const Face_sides& sides, Passage p) {
  const std::uint32_t s = sides.across(p.face, (p.entry + 2) % 4);
  return {s / 4, static_cast<std::uint8_t>(s % 4)};
}

// Calls visit on each passage of the chord through start, start first, once
// around.
template <class Visit>
void for_each_passage(const Face_sides& sides, Passage start, Visit&& visit) {
  Passage p = start;
  do {
    visit(p);
    p = next_passage(sides, p);
  } while (p.face != start.face || p.entry % 2 != start.entry % 2);
}

// The chords of the cavity's faces as they are now.
struct Walks {
  std::vector<std::vector<Passage>> chords;
  // Per chord and step, whether the face is a self-crossing of the chord
  // (mark_crossings).  The lens candidates' arcs look only at those, and
  // reading the flags along the chord is much cheaper than looking each
  // face up.  Apart from the steps: a third member in Passage made every
  // walk a quarter slower.
  std::vector<std::vector<std::uint8_t>> crossing;
  std::vector<std::array<std::uint32_t, 2>> chord_of;  // per face slot and side parity
  std::vector<std::array<std::uint32_t, 2>> step_of;
  std::size_t self_crossings = 0;

  bool is_self_crossing(std::uint32_t f) const { return chord_of[f][0] == chord_of[f][1]; }
};

// Into w, whose storage is reused: flips leave ever more dead face slots
// behind, and a walk clears only the entries its last walk set.
void walk_chords(const Cavity& c, const Face_sides& sides, Walks& w) {
  for (const auto& walk : w.chords)
    for (const Passage& p : walk) w.chord_of[p.face] = w.step_of[p.face] = {none, none};
  w.chord_of.resize(c.face_slots(), {none, none});
  w.step_of.resize(c.face_slots(), {none, none});
  w.self_crossings = 0;
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> alive = c.alive_face_ids();
  for (std::uint32_t f : alive)
    for (std::uint8_t parity = 0; parity < 2; ++parity) {
      if (w.chord_of[f][parity] != none) continue;
      const std::uint32_t id = count++;
      if (id == w.chords.size()) w.chords.emplace_back();
      std::vector<Passage>& walk = w.chords[id];
      walk.clear();
      for_each_passage(sides, {f, parity}, [&](Passage p) {
        w.chord_of[p.face][p.entry % 2] = id;
        w.step_of[p.face][p.entry % 2] = static_cast<std::uint32_t>(walk.size());
        walk.push_back(p);
      });
    }
  w.chords.resize(count);
  for (std::uint32_t f : alive)
    if (w.is_self_crossing(f)) ++w.self_crossings;
}

// The crossing flags of w's steps, for the lens candidates; the search's
// walks, most of all walks, count self-crossings only.
void mark_crossings(Walks& w) {
  w.crossing.resize(w.chords.size());
  for (std::size_t c = 0; c < w.chords.size(); ++c) {
    w.crossing[c].resize(w.chords[c].size());
    for (std::size_t k = 0; k < w.chords[c].size(); ++k) w.crossing[c][k] = w.is_self_crossing(w.chords[c][k].face);
  }
}

// The first of the face slots that the cavity's last move m added.
std::uint32_t first_new_face(const Cavity& c, const Move& m) {
  return static_cast<std::uint32_t>(c.face_slots() - static_cast<std::size_t>(m.new_face_count()));
}

// The chords' steps through the faces a flip glues (chord, step), read
// from the walk before the flip.
std::vector<std::pair<std::uint32_t, std::size_t>> steps_through(const Walks& w, const Move& m) {
  std::vector<std::pair<std::uint32_t, std::size_t>> out;
  for (int i = 0; i < m.face_count; ++i)
    for (std::size_t parity = 0; parity < 2; ++parity) {
      const std::uint32_t f = m.faces[static_cast<std::size_t>(i)];
      out.emplace_back(w.chord_of[f][parity], w.step_of[f][parity]);
    }
  return out;
}

// The walk after corner flip m, whose new faces take the cavity's last face
// slots, with every chord on the steps it had: the faces the flip glued
// are replaced, step for step, by the ones it adds.  `steps` are those
// steps (steps_through before the flip).  False, with the walk to be made
// again, where some strand does not pass as many new faces as old ones.
bool patch_corner_flip(const Cavity& c, const Face_sides& sides, const Move& m,
                       const std::vector<std::pair<std::uint32_t, std::size_t>>& steps, Walks& w) {
  if (m.type != Move_type::corner) return false;
  const std::uint32_t first_new = first_new_face(c, m);
  for (int i = 0; i < m.face_count; ++i) {
    const std::uint32_t f = m.faces[static_cast<std::size_t>(i)];
    if (w.is_self_crossing(f)) --w.self_crossings;
    w.chord_of[f] = w.step_of[f] = {none, none};
  }
  w.chord_of.resize(c.face_slots(), {none, none});
  w.step_of.resize(c.face_slots(), {none, none});
  for (const auto& [chord, k] : steps) {
    auto& walk = w.chords[chord];
    const std::size_t n = walk.size();
    const std::size_t before = (k + n - 1) % n;
    if (m.glues(walk[before].face)) continue;  // not where the strand comes in
    std::size_t run = 0;
    while (run < n && m.glues(walk[(k + run) % n].face)) ++run;
    if (run == n) return false;
    Passage p = next_passage(sides, walk[before]);
    for (std::size_t i = 0; i < run; ++i, p = next_passage(sides, p)) {
      if (p.face < first_new) return false;
      const std::size_t at = (k + i) % n;
      walk[at] = p;
      w.chord_of[p.face][p.entry % 2] = chord;
      w.step_of[p.face][p.entry % 2] = static_cast<std::uint32_t>(at);
    }
    const Passage next = walk[(k + run) % n];
    if (p.face != next.face || p.entry != next.entry) return false;
  }
  for (auto f = first_new; f < c.face_slots(); ++f) {
    if (w.chord_of[f][0] == none || w.chord_of[f][1] == none) return false;
    const bool crossing = w.is_self_crossing(f);
    if (crossing) ++w.self_crossings;
    for (std::size_t parity = 0; parity < 2; ++parity)
      w.crossing[w.chord_of[f][parity]][w.step_of[f][parity]] = crossing;
  }
  return true;
}

// Two arcs of one chord between self-crossings p and q: alpha is steps
// alpha_from .. alpha_to going forward, beta runs from p's other step to q's
// other step, forward or backward.  Neither crosses the chord in between.
struct Lens_arcs {
  std::uint32_t chord = 0;
  std::size_t alpha_from = 0, alpha_to = 0;
  std::size_t beta_from = 0, beta_to = 0;
  bool beta_forward = true;
  std::size_t length = 0;  // quads strictly inside both arcs
};

std::size_t forward_distance(std::size_t from, std::size_t to, std::size_t n) {
  return to >= from ? to - from : to + n - from;
}

// The stamps that lens_candidates_from() marks the arcs' faces with, per face
// slot, kept from one call to the next: a fresh pair each call would cost
// every slot, dead ones included.
struct Arc_stamps {
  std::vector<std::uint32_t> alpha, beta;
  std::uint32_t alpha_round = 0, beta_round = 0;
};

// The lens candidates whose first arc starts at step t of chord c, into
// out: pairs of self-crossings p (at t), q of c joined by two arcs that cross
// neither themselves nor each other, each at most max_arc quads.  Other
// parts of the chord may cross the arcs: inside the lens they are strands
// like any other.  Whether the arcs bound a lens (a disk with its corners at
// p and q on one side) is decided by lens_region.
void lens_candidates_from(const Walks& w, std::uint32_t c, std::size_t t, std::size_t max_arc, Arc_stamps& stamps,
                          std::vector<Lens_arcs>& out) {
  const auto& walk = w.chords[c];
  const std::size_t n = walk.size();
  const std::vector<std::uint8_t>& crossing = w.crossing[c];
  if (!crossing[t]) return;
  const std::uint32_t p = walk[t].face;
  std::vector<std::uint32_t>& alpha_stamp = stamps.alpha;
  std::vector<std::uint32_t>& beta_stamp = stamps.beta;
  alpha_stamp.resize(w.chord_of.size(), 0);
  beta_stamp.resize(w.chord_of.size(), 0);
  std::uint32_t& stamp = stamps.alpha_round;
  std::uint32_t& beta_round = stamps.beta_round;
  auto other = [&](std::size_t k) {
    const std::uint32_t f = walk[k].face;
    const std::uint32_t a = w.step_of[f][0], b = w.step_of[f][1];
    return a == k ? b : a;
  };
  const std::size_t u = other(t);
  ++stamp;
  alpha_stamp[p] = stamp;
  // Steps are stepped with a wrap, not a division: these loops are the
  // inner loops of untangling at scale.
  std::size_t t2 = t;
  for (std::size_t d = 1; d <= max_arc && d < n; ++d) {
    if (++t2 == n) t2 = 0;
    // A face the chord crosses once is on one arc only: the arcs are
    // checked at self-crossings alone.
    if (!crossing[t2]) continue;
    const std::uint32_t q = walk[t2].face;
    if (alpha_stamp[q] == stamp) break;  // alpha would cross itself
    alpha_stamp[q] = stamp;
    const std::size_t u2 = other(t2);
    // Beta runs between u and u2 in the part of the chord that alpha
    // leaves out.
    Lens_arcs l;
    l.chord = c;
    l.alpha_from = t;
    l.alpha_to = t2;
    l.beta_from = u;
    l.beta_to = u2;
    l.beta_forward = forward_distance(t2, u, n) < forward_distance(t2, u2, n);
    const std::size_t beta_start = l.beta_forward ? u : u2, beta_end = l.beta_forward ? u2 : u;
    // Each lens is found from both of its arcs; keep the one found from
    // the arc that starts first.
    if (beta_start < t) continue;
    const std::size_t beta = forward_distance(beta_start, beta_end, n);
    if (beta > max_arc) continue;
    bool simple = true;
    ++beta_round;
    for (std::size_t k = 1, at = beta_start; k < beta && simple; ++k) {
      if (++at == n) at = 0;
      if (!crossing[at]) continue;
      const std::uint32_t f = walk[at].face;
      simple = beta_stamp[f] != beta_round && alpha_stamp[f] != stamp;
      beta_stamp[f] = beta_round;
    }
    if (!simple) continue;
    l.length = d - 1 + beta - 1;
    out.push_back(l);
  }
}

// Every lens candidate, smallest first.
std::vector<Lens_arcs> lens_candidates(const Walks& w, std::size_t max_arc, Arc_stamps& stamps) {
  std::vector<Lens_arcs> out;
  for (std::uint32_t c = 0; c < w.chords.size(); ++c)
    for (std::size_t t = 0; t < w.chords[c].size(); ++t) lens_candidates_from(w, c, t, max_arc, stamps, out);
  std::stable_sort(out.begin(), out.end(), [](const Lens_arcs& a, const Lens_arcs& b) { return a.length < b.length; });
  return out;
}

// The lens candidates of a walk, smallest first, kept up to date through
// corner flips.  A corner flip replaces three faces by three, and each of
// its three strands passes two of them before and after, so every chord
// keeps its steps: only the six steps through the new faces change
// (patch_corner_flip).  A candidate that meets none of them keeps its faces, and
// its ends their other steps; one that meets step s has its first arc
// starting within max_arc steps before s, or its second arc does, at a
// self-crossing b whose other step is an end of the first arc.  The
// candidates from those starts, before and after the flip, are all that
// change.  Walking and sorting everything again after every flip took most
// of the time on surfaces of thousands of quads.
class Lens_queue {
 public:
  void rebuild(const Walks& w, std::size_t max_arc) {
    max_arc_ = max_arc;
    ordered_.clear();
    by_start_.clear();
    std::vector<Lens_arcs> found;
    for (std::uint32_t c = 0; c < w.chords.size(); ++c)
      for (std::size_t t = 0; t < w.chords[c].size(); ++t) add_from(w, c, t, found);
  }
  std::size_t max_arc() const { return max_arc_; }
  // The first arcs' starts on chord c whose candidates can meet `steps`:
  // the self-crossings within max_arc steps before a step s, and before the
  // other step of each such crossing.  The windows overlap heavily (one per
  // crossing near s), so their ends are gathered first and each step of
  // their union is read once.
  void starts_near(const Walks& w, std::uint32_t c, const std::vector<std::size_t>& steps,
                   std::vector<std::size_t>& out) const {
    if (steps.empty()) return;
    const auto& walk = w.chords[c];
    const auto n = static_cast<std::ptrdiff_t>(walk.size());
    const std::ptrdiff_t reach = std::min(static_cast<std::ptrdiff_t>(max_arc_), n - 1);
    const std::vector<std::uint8_t>& crossing = w.crossing[c];
    std::vector<std::ptrdiff_t> ends;
    for (std::size_t s : steps) {
      ends.push_back(static_cast<std::ptrdiff_t>(s));
      for (std::ptrdiff_t d = 0, b = static_cast<std::ptrdiff_t>(s); d <= reach; ++d, b = b == 0 ? n - 1 : b - 1) {
        if (!crossing[static_cast<std::size_t>(b)]) continue;
        const std::array<std::uint32_t, 2>& at = w.step_of[walk[static_cast<std::size_t>(b)].face];
        ends.push_back(static_cast<std::ptrdiff_t>(at[0]) == b ? at[1] : at[0]);
      }
    }
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    // Window e is steps e - reach .. e (cyclic); each one adds the steps
    // after the previous end, the first after the last end less n.
    std::ptrdiff_t previous = ends.back() - n;
    for (std::ptrdiff_t e : ends) {
      for (std::ptrdiff_t k = std::max(previous + 1, e - reach); k <= e; ++k) {
        const auto t = static_cast<std::size_t>(k < 0 ? k + n : k);
        if (crossing[t]) out.push_back(t);
      }
      previous = e;
    }
  }
  // The candidates from these starts of chord c found again.
  void refresh(const Walks& w, std::uint32_t c, std::vector<std::size_t>& starts) {
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    std::vector<Lens_arcs> found;
    for (std::size_t t : starts) {
      const auto it = by_start_.find(key(c, t));
      if (it != by_start_.end()) {
        for (const Lens_arcs& l : it->second) ordered_.erase(l);
        by_start_.erase(it);
      }
      add_from(w, c, t, found);
    }
  }
  auto begin() const { return ordered_.begin(); }
  auto end() const { return ordered_.end(); }

 private:
  struct By_length {
    bool operator()(const Lens_arcs& a, const Lens_arcs& b) const {
      return std::tie(a.length, a.chord, a.alpha_from, a.alpha_to) <
             std::tie(b.length, b.chord, b.alpha_from, b.alpha_to);
    }
  };
  static std::uint64_t key(std::uint32_t c, std::size_t t) { return (std::uint64_t{c} << 32) | t; }
  void add_from(const Walks& w, std::uint32_t c, std::size_t t, std::vector<Lens_arcs>& found) {
    found.clear();
    lens_candidates_from(w, c, t, max_arc_, stamps_, found);
    if (found.empty()) return;
    ordered_.insert(found.begin(), found.end());
    by_start_[key(c, t)] = found;
  }

  std::size_t max_arc_ = 0;
  std::set<Lens_arcs, By_length> ordered_;
  std::unordered_map<std::uint64_t, std::vector<Lens_arcs>> by_start_;
  Arc_stamps stamps_;
};

// Lens candidates that were tried and did not flip, remembered until a flip
// changes the surface near them.  On a large surface most candidates are
// stuck lenses or curves whose small side is the outside, and the walk after
// every flip would try each of them again: what a try reads (the fill over
// its region, the moves around it and their checks) lies within a few rings
// of the vertices it filled and its arcs' corners, so a flip farther away
// leaves its outcome as it was.
class Failed_tries {
 public:
  struct Key {
    std::uint32_t p, q, alpha_first, beta_first, alpha_steps, beta_steps;
    bool neutral;
    bool operator==(const Key&) const = default;
  };

  bool has(const Key& k, std::size_t cap) const {
    const auto it = index_.find(k);
    return it != index_.end() && valid_[it->second] && cap_[it->second] == cap;
  }
  // A failed try and the vertices it read.  What is remembered is bounded:
  // past max_reads vertices read in all, everything is forgotten.
  void add(const Key& k, std::size_t cap, const std::vector<Vertex_id>& read) {
    if (reads_ + read.size() > max_reads) *this = {};
    reads_ += read.size();
    const auto e = static_cast<std::uint32_t>(valid_.size());
    index_[k] = e;
    valid_.push_back(1);
    cap_.push_back(cap);
    for (Vertex_id v : read) {
      if (!at_.contains(v)) at_.resize(v.index() + 1);
      at_[v].push_back(e);
    }
  }
  // Forgets every try that read a vertex of `changed`.
  void forget_at(const std::vector<Vertex_id>& changed) {
    for (Vertex_id v : changed) {
      if (!at_.contains(v)) continue;
      for (std::uint32_t e : at_[v]) valid_[e] = 0;
      at_[v].clear();
    }
  }

 private:
  struct Key_hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.neutral;
      for (std::uint32_t x : {k.p, k.q, k.alpha_first, k.beta_first, k.alpha_steps, k.beta_steps})
        h = (h ^ x) * 0x100000001b3ull;
      return static_cast<std::size_t>(h);
    }
  };
  static constexpr std::size_t max_reads = std::size_t{1} << 24;
  std::size_t reads_ = 0;
  std::unordered_map<Key, std::uint32_t, Key_hash> index_;
  std::vector<std::uint8_t> valid_;
  std::vector<std::size_t> cap_;
  Vertex_map<std::vector<std::uint32_t>> at_;  // per vertex, the tries that read it
};

// The corner shared by sides s and t (adjacent) of q.
Vertex_id shared_corner(const Quad& q, int s, int t) {
  if ((s + 1) % 4 == t) return q[static_cast<std::size_t>(t)];
  return q[static_cast<std::size_t>(s)];
}

class Untangler {
 public:
  Untangler(const Quad_soup& surface, const std::vector<Hex>& placed, const Untangling_options& options)
      : options_(options),
        surface_(surface),
        vertex_count_(cavity_vertex_count(surface, placed)),
        cavity_(surface.quads.values(), vertex_count_, placed),
        sides_(cavity_),
        placed_(placed.size()) {}

  Untangling run();

 private:
  struct Lens {
    std::uint32_t p = 0, q = 0;
    Vertex_id corner_p{0}, corner_q{0};
    std::vector<std::uint32_t> alpha, beta;  // quads strictly inside the arcs, from p to q
    std::vector<Vertex_id> region;           // the vertices inside
    std::vector<std::uint32_t> crossed;  // faces with a side marked in crossed_side_
  };
  // Fills lens from the arcs, marking its region and arcs in the scratch
  // marks; true when the arcs bound a lens.  clear() undoes the marks.
  bool lens_region(const Walks& w, const Lens_arcs& a, Lens& lens);
  // How many vertices the fill of a's region may reach before it is taken
  // for the outside.
  std::size_t fill_cap(const Lens_arcs& a) const;
  // What identifies a's try across walks, and the vertices a try read.
  static Failed_tries::Key try_key(const Walks& w, const Lens_arcs& a, bool neutral);
  std::vector<Vertex_id> read_by(const Lens& lens) const;
  // The vertices within four rings of faces around h: where a flip of h can
  // change what a try reads.
  std::vector<Vertex_id> near(const Hex& h);
  void clear(const Lens& lens);
  // One flip that shrinks the lens; with neutral, one that only changes
  // it when none shrinks it.
  bool flip_in(const Lens& lens, bool neutral);
  bool apply_if(Move_type t, std::uint32_t seed, Vertex_id corner, const std::vector<std::uint32_t>& wanted);
  bool arcs_alive(const Walks& w, const Lens_arcs& a) const;
  bool merge_odd_chords(const Walks& w);
  // Whether a's lens, whose arcs are alive, is tried (unless a try that
  // cannot have changed failed before) and takes a flip.
  bool flipped_in(const Walks& w, const Lens_arcs& a, bool neutral);
  // After the last flip, w and queue as a new walk would find them, where
  // the flip is a corner flip; false otherwise (w is then stale).
  bool follow_flip(Walks& w, Lens_queue& queue);
  bool full() const { return cavity_.hexes().size() - placed_ >= options_.max_hexes; }
  bool search_near(const Walks& w, const std::vector<Lens_arcs>& candidates);
  // The chord labels a flip changed, and where its new faces start, to
  // take the flip back.
  struct Relabel {
    std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 2>>> labels;  // old faces, labels before
    std::uint32_t first_new = 0;
    std::size_t self_crossings = 0;
  };
  // After flip m (the last applied), w's chord labels and self-crossings as
  // a walk would count them; labels are compared, never looked up, so a
  // changed chord takes a fresh one.  Corner and wedge flips reconnect no
  // chord: each new face takes the labels of the strands coming into it.
  // A strip flip joins or splits chords, and the chords through its new
  // faces are walked again (the rest keep their labels).
  void relabel_after_flip(const Move& m, Walks& w, Relabel& saved);
  static void restore_labels(const Move& m, Walks& w, const Relabel& saved);
  // labels: the chord labels of the faces as they are now.
  bool search_from(std::vector<Vertex_id> near, int depth, std::size_t target, std::size_t& nodes, Walks& labels);

  Untangling_options options_;
  const Quad_soup& surface_;
  std::size_t vertex_count_;  // the cavity's first new id
  Cavity cavity_;
  Face_sides sides_;
  std::size_t placed_;
  Vertex_map<char> in_region_;              // per vertex
  std::vector<std::uint8_t> on_arc_;        // per face slot: 1 alpha, 2 beta
  std::vector<std::uint8_t> crossed_side_;  // per face slot: the sides the lens's arcs cross
  Vertex_map<std::uint32_t> near_mark_;     // per vertex, for near()
  std::uint32_t near_round_ = 0;
  Failed_tries failed_;
  Walks search_walk_;                         // search_from's chord labels, apart from the round's
  std::uint32_t fresh_label_ = 0;             // search_from's next chord label
  std::vector<std::uint32_t> relabel_stamp_;  // per face slot: relabel_round_ once saved in a relabel
  std::uint32_t relabel_round_ = 0;
  Arc_stamps arc_stamps_;
  // The flips applied, in order (the cavity's history after the placed hexes).
  std::vector<Move> flips_;
  // Applies m when it meets every quad left on the surface in a cell of
  // both, beyond the cavity's own checks; see meets_surface_in_cells.
  bool apply(const Move& m) {
    if (!meets_surface_in_cells(cavity_, m)) return false;
    const auto slots = static_cast<std::uint32_t>(cavity_.face_slots());
    cavity_.apply(m);
    for (auto f = slots; f < cavity_.face_slots(); ++f) sides_.link(cavity_, f);
    flips_.push_back(m);
    failed_.forget_at(near(cavity_.hexes().back()));
    return true;
  }
  void undo() {
    const Hex h = cavity_.hexes().back();
    const Move m = flips_.back();
    cavity_.undo();
    flips_.pop_back();
    for (int i = 0; i < m.face_count; ++i) sides_.link(cavity_, m.faces[static_cast<std::size_t>(i)]);
    failed_.forget_at(near(h));
  }
};

bool Untangler::arcs_alive(const Walks& w, const Lens_arcs& a) const {
  const auto& walk = w.chords[a.chord];
  const std::size_t n = walk.size();
  auto alive = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from;; k = (k + 1) % n) {
      if (!cavity_.is_alive(walk[k].face)) return false;
      if (k == to) return true;
    }
  };
  return alive(a.alpha_from, a.alpha_to) &&
         (a.beta_forward ? alive(a.beta_from, a.beta_to) : alive(a.beta_to, a.beta_from));
}

void Untangler::clear(const Lens& lens) {
  for (Vertex_id v : lens.region) in_region_[v] = 0;
  for (std::uint32_t f : lens.alpha) on_arc_[f] = 0;
  for (std::uint32_t f : lens.beta) on_arc_[f] = 0;
  for (std::uint32_t f : lens.crossed) crossed_side_[f] = 0;
}

bool Untangler::lens_region(const Walks& w, const Lens_arcs& a, Lens& lens) {
  const auto& walk = w.chords[a.chord];
  const std::size_t n = walk.size();
  const Passage at_p = walk[a.alpha_from], at_q = walk[a.alpha_to];
  const Passage beta_p = walk[a.beta_from], beta_q = walk[a.beta_to];
  lens.p = at_p.face;
  lens.q = at_q.face;
  const Quad& qp = cavity_.face(lens.p);
  const Quad& qq = cavity_.face(lens.q);
  // Alpha leaves p through its exit side and enters q through its entry
  // side; beta leaves p and enters q through the sides its direction gives.
  const int beta_out = a.beta_forward ? (beta_p.entry + 2) % 4 : beta_p.entry;
  const int beta_in = a.beta_forward ? beta_q.entry : (beta_q.entry + 2) % 4;
  lens.corner_p = shared_corner(qp, (at_p.entry + 2) % 4, beta_out);
  lens.corner_q = shared_corner(qq, at_q.entry, beta_in);

  crossed_side_.resize(cavity_.face_slots(), 0);
  auto cross = [&](std::uint32_t f, int side) {
    if (crossed_side_[f] == 0) lens.crossed.push_back(f);
    crossed_side_[f] = static_cast<std::uint8_t>(crossed_side_[f] | (1u << side));
  };
  auto add_arc = [&](std::size_t from, std::size_t to, std::vector<std::uint32_t>& inner, bool forward) {
    // Steps from .. to - 1 going forward: their exit sides are crossed, in
    // the face left and in the face entered.
    for (std::size_t k = from; k != to; k = (k + 1) % n) {
      const Passage s = walk[k], next = walk[(k + 1) % n];
      cross(s.face, (s.entry + 2) % 4);
      cross(next.face, next.entry);
      if (k != from) inner.push_back(s.face);
    }
    if (!forward) std::reverse(inner.begin(), inner.end());
  };
  add_arc(a.alpha_from, a.alpha_to, lens.alpha, true);
  if (a.beta_forward)
    add_arc(a.beta_from, a.beta_to, lens.beta, true);
  else
    add_arc(a.beta_to, a.beta_from, lens.beta, false);

  in_region_.resize(cavity_.vertex_count(), 0);
  on_arc_.resize(cavity_.face_slots(), 0);
  for (std::uint32_t f : lens.alpha) on_arc_[f] = 1;
  for (std::uint32_t f : lens.beta) on_arc_[f] = 2;
  // The side of the arcs' closed curve that holds p's corner.
  lens.region.assign(1, lens.corner_p);
  in_region_[lens.corner_p] = 1;
  const std::size_t cap = fill_cap(a);
  for (std::size_t i = 0; i < lens.region.size(); ++i) {
    const Vertex_id v = lens.region[i];
    for (const Cavity::Edge_out& e : cavity_.edges_out(v)) {
      // The edge v -> e.to is side corner_of(v) of its face.
      if (in_region_[e.to] || (crossed_side_[e.face] >> corner_of(cavity_.face(e.face), v)) & 1u) continue;
      in_region_[e.to] = 1;
      lens.region.push_back(e.to);
    }
    if (lens.region.size() > cap) return false;  // the big side: not taken as a lens
  }
  return in_region_[lens.corner_q] != 0;
}

std::size_t Untangler::fill_cap(const Lens_arcs& a) const {
  // A disk of perimeter P holds about P^2 / 16 vertices when it is a grid;
  // a fill past four times that has found the outside.  The perimeter is
  // the quads inside the arcs, p and q.
  const std::size_t perimeter = a.length + 2;
  return std::min(cavity_.face_count() / 2 + 2, perimeter * perimeter / 4 + 16);
}

Failed_tries::Key Untangler::try_key(const Walks& w, const Lens_arcs& a, bool neutral) {
  const auto& walk = w.chords[a.chord];
  const std::size_t n = walk.size();
  const std::size_t beta_next = a.beta_forward ? (a.beta_from + 1) % n : (a.beta_from + n - 1) % n;
  const std::size_t beta_steps =
      a.beta_forward ? forward_distance(a.beta_from, a.beta_to, n) : forward_distance(a.beta_to, a.beta_from, n);
  return {walk[a.alpha_from].face,
          walk[a.alpha_to].face,
          walk[(a.alpha_from + 1) % n].face,
          walk[beta_next].face,
          static_cast<std::uint32_t>(forward_distance(a.alpha_from, a.alpha_to, n)),
          static_cast<std::uint32_t>(beta_steps),
          neutral};
}

std::vector<Vertex_id> Untangler::read_by(const Lens& lens) const {
  std::vector<Vertex_id> out = lens.region;
  for (const auto* arc : {&lens.alpha, &lens.beta})
    for (std::uint32_t f : *arc) out.insert(out.end(), cavity_.face(f).begin(), cavity_.face(f).end());
  for (std::uint32_t f : {lens.p, lens.q}) out.insert(out.end(), cavity_.face(f).begin(), cavity_.face(f).end());
  return out;
}

std::vector<Vertex_id> Untangler::near(const Hex& h) {
  near_mark_.resize(cavity_.vertex_count(), 0);
  ++near_round_;
  std::vector<Vertex_id> out;
  for (Vertex_id v : h)
    if (near_mark_.contains(v) && near_mark_[v] != near_round_) {
      near_mark_[v] = near_round_;
      out.push_back(v);
    }
  // A try reads the faces within three rings of what it filled (the moves it
  // tries and their checks); a flip changes the faces at its hex's vertices.
  for (std::size_t ring = 0, begin = 0; ring < 4; ++ring) {
    const std::size_t end = out.size();
    for (std::size_t i = begin; i < end; ++i)
      for (const Cavity::Edge_out& e : cavity_.edges_out(out[i]))
        for (Vertex_id x : cavity_.face(e.face))
          if (near_mark_[x] != near_round_) {
            near_mark_[x] = near_round_;
            out.push_back(x);
          }
    begin = end;
  }
  return out;
}

bool Untangler::apply_if(Move_type t, std::uint32_t seed, Vertex_id corner, const std::vector<std::uint32_t>& wanted) {
  Move m;
  if (!cavity_.try_move(t, seed, corner_of(cavity_.face(seed), corner), m)) return false;
  std::vector<std::uint32_t> glued(m.faces.begin(), m.faces.begin() + m.face_count);
  if (!wanted.empty()) {
    std::vector<std::uint32_t> w = wanted;
    std::sort(w.begin(), w.end());
    if (glued != w) return false;
  }
  return apply(m);
}

bool Untangler::flip_in(const Lens& lens, bool neutral) {
  enum Where : std::uint8_t { outside, on_alpha, on_beta, inside };
  auto where = [&](std::uint32_t f) {
    if (on_arc_[f] == 1) return on_alpha;
    if (on_arc_[f] == 2) return on_beta;
    for (Vertex_id v : cavity_.face(f))
      if (!in_region_[v]) return outside;
    return inside;
  };
  std::size_t inner_crossings = 0;
  for (Vertex_id v : lens.region)
    for (const Cavity::Edge_out& e : cavity_.edges_out(v))
      if (where(e.face) == inside && cavity_.face(e.face)[0] == v) ++inner_crossings;

  // Closing: one strand left, nothing inside: remove p and q.
  if (lens.alpha.size() == 1 && lens.beta.size() == 1 && inner_crossings == 0 && cavity_.degree(lens.corner_p) == 3 &&
      cavity_.degree(lens.corner_q) == 3) {
    for (const Cavity::Edge_out& e : cavity_.edges_out(lens.corner_p))
      if (apply_if(Move_type::wedge, e.face, lens.corner_p, {lens.p, lens.q, lens.alpha[0], lens.beta[0]})) return true;
  }
  // Two crossings of the same two strands inside the lens or on one arc.
  for (Vertex_id v : lens.region) {
    if (cavity_.degree(v) != 3) continue;
    for (const Cavity::Edge_out& s : cavity_.edges_out(v)) {
      Move m;
      if (!cavity_.try_move(Move_type::wedge, s.face, corner_of(cavity_.face(s.face), v), m)) continue;
      bool in_lens = true;
      for (int i = 0; i < m.face_count && in_lens; ++i) {
        const std::uint32_t f = m.faces[static_cast<std::size_t>(i)];
        in_lens = f != lens.p && f != lens.q && where(f) != outside;
      }
      if (!in_lens || !apply(m)) continue;
      return true;
    }
  }
  // The apex across the strand next to it.
  if (cavity_.degree(lens.corner_p) == 3 &&
      apply_if(Move_type::corner, lens.p, lens.corner_p, {lens.p, lens.alpha.front(), lens.beta.front()}))
    return true;
  if (cavity_.degree(lens.corner_q) == 3 &&
      apply_if(Move_type::corner, lens.q, lens.corner_q, {lens.q, lens.alpha.back(), lens.beta.back()}))
    return true;
  // The strand next to the apex crosses the chord's other arc a second time
  // just outside the apex (the apex flip would leave that vertex in two
  // quads): a wedge around the apex's edge to that vertex removes both of
  // those crossings, and the strand leaves the lens across one arc only.
  for (const auto& [corner, apex, a, b] : {std::tuple{lens.corner_p, lens.p, lens.alpha.front(), lens.beta.front()},
                                           std::tuple{lens.corner_q, lens.q, lens.alpha.back(), lens.beta.back()}}) {
    if (cavity_.degree(corner) != 3) continue;
    for (const Cavity::Edge_out& e : cavity_.edges_out(corner)) {
      Move m;
      if (!cavity_.try_move(Move_type::wedge, e.face, corner_of(cavity_.face(e.face), corner), m)) continue;
      if (m.glues(apex) && m.glues(a) && m.glues(b) && apply(m)) return true;
    }
  }
  // A crossing inside pushed out across an arc.
  for (Vertex_id v : lens.region) {
    if (cavity_.degree(v) != 3) continue;
    int on_a = 0, on_b = 0, in = 0;
    for (const Cavity::Edge_out& e : cavity_.edges_out(v)) {
      const Where x = where(e.face);
      on_a += x == on_alpha;
      on_b += x == on_beta;
      in += x == inside;
    }
    if (in == 1 && (on_a == 2 || on_b == 2) && apply_if(Move_type::corner, cavity_.edges_out(v).front().face, v, {}))
      return true;
  }
  // Nothing above fits: a triangle of three strands inside turned over,
  // which moves none out but changes which of the above fit.
  if (!neutral) return false;
  for (Vertex_id v : lens.region) {
    if (cavity_.degree(v) != 3) continue;
    int in = 0;
    for (const Cavity::Edge_out& e : cavity_.edges_out(v)) in += where(e.face) == inside;
    if (in == 3 && apply_if(Move_type::corner, cavity_.edges_out(v).front().face, v, {})) return true;
  }
  return false;
}

// A chord that crosses itself an odd number of times keeps one crossing
// whatever lenses close: every sheet's boundary chords cross themselves an
// even number of times in all, so such a chord shares its sheet with
// another one.  A strip flip (a hex onto three quads in a row along a chord
// u) joins the strands that cross its two end quads across u, the left ends
// to each other and the right ends to each other: when those strands belong
// to two odd chords, they become one chord, whose self-crossings (theirs
// and all their mutual crossings, an even number) are even, and its lenses
// can close.  The flip's three end faces take the merged strand across the
// middle quad's strand, twice.
bool Untangler::merge_odd_chords(const Walks& w) {
  std::vector<std::size_t> self(w.chords.size(), 0);
  for (std::uint32_t f : cavity_.alive_face_ids())
    if (w.is_self_crossing(f)) ++self[w.chord_of[f][0]];
  auto strand = [&](Vertex_id a, Vertex_id b) {  // the chord crossing the cavity side a -> b
    const std::uint32_t f = cavity_.face_of_edge(a, b);
    return w.chord_of[f][static_cast<std::size_t>(corner_of(cavity_.face(f), a) % 2)];
  };
  for (std::uint32_t f : cavity_.alive_face_ids())
    for (int r = 0; r < 4; ++r) {
      Move m;
      if (!cavity_.try_move(Move_type::strip, f, r, m)) continue;
      // The pattern glues bottom (0 3 2 1), front (0 1 5 4) and top (4 5 6 7):
      // the strands across bottom and top cross sides 0 -> 3 and 5 -> 6.
      const Hex& h = m.hex;
      const std::uint32_t a = strand(h[0], h[3]), b = strand(h[5], h[6]);
      if (a == b || self[a] % 2 == 0 || self[b] % 2 == 0 || !apply(m)) continue;
      return true;
    }
  return false;
}

// When no lens shrinks by the flips above: a short search over flips of any
// kind on the quads around the smallest lenses, for at most search_depth
// flips after which the chords cross themselves less.  Tangles of short
// lenses are rigid: each flip that would shrink one leaves a vertex beside
// it in two quads, or meets the hexes placed so far badly, and what frees it
// may be a flip elsewhere around it, or two.  Kept only when the count
// falls.
bool Untangler::search_near(const Walks& w, const std::vector<Lens_arcs>& candidates) {
  std::vector<Vertex_id> near;
  std::size_t lenses = 0;
  for (const Lens_arcs& a : candidates) {
    if (lenses == options_.search_lenses) break;
    Lens lens;
    if (lens_region(w, a, lens) && !lens.alpha.empty() && !lens.beta.empty()) {
      ++lenses;
      near.insert(near.end(), lens.region.begin(), lens.region.end());
      for (const auto* arc : {&lens.alpha, &lens.beta})
        for (std::uint32_t f : *arc)
          for (Vertex_id v : cavity_.face(f)) near.push_back(v);
      for (Vertex_id v : cavity_.face(lens.p)) near.push_back(v);
      for (Vertex_id v : cavity_.face(lens.q)) near.push_back(v);
    }
    clear(lens);
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  std::size_t nodes = 0;
  search_walk_.chord_of = w.chord_of;
  search_walk_.self_crossings = w.self_crossings;
  fresh_label_ = static_cast<std::uint32_t>(w.chords.size());
  return search_from(near, options_.search_depth, w.self_crossings, nodes, search_walk_);
}

void Untangler::relabel_after_flip(const Move& m, Walks& w, Relabel& saved) {
  const auto slots = static_cast<std::uint32_t>(cavity_.face_slots());
  saved.first_new = first_new_face(cavity_, m);
  saved.self_crossings = w.self_crossings;
  saved.labels.clear();
  w.chord_of.resize(slots, {none, none});
  relabel_stamp_.resize(slots, 0);
  if (++relabel_round_ == 0) {
    std::fill(relabel_stamp_.begin(), relabel_stamp_.end(), 0);
    relabel_round_ = 1;
  }
  const auto save = [&](std::uint32_t f) {
    if (relabel_stamp_[f] == relabel_round_) return;
    relabel_stamp_[f] = relabel_round_;
    saved.labels.emplace_back(f, w.chord_of[f]);
    if (w.is_self_crossing(f)) --w.self_crossings;
  };
  for (int i = 0; i < m.face_count; ++i) {
    const std::uint32_t f = m.faces[static_cast<std::size_t>(i)];
    save(f);
    w.chord_of[f] = {none, none};
  }
  for (std::uint32_t g = saved.first_new; g < slots; ++g) w.chord_of[g] = {none, none};
  // Inherited labels: those of the first old face along each strand from a
  // new face; false for a chord on the new faces alone.
  const auto inherit = [&](Passage p, std::uint32_t& label) {
    for (int steps = 0; steps < 4; ++steps) {
      p = next_passage(sides_, p);
      if (p.face < saved.first_new) {
        label = w.chord_of[p.face][p.entry % 2];
        return true;
      }
    }
    return false;
  };
  bool inherited = m.type == Move_type::corner || m.type == Move_type::wedge;
  std::array<std::array<std::uint32_t, 2>, 3> labels{};
  for (std::uint32_t g = saved.first_new; inherited && g < slots; ++g)
    for (std::uint8_t parity = 0; parity < 2 && inherited; ++parity)
      inherited = inherit({g, parity}, labels[g - saved.first_new][parity]);
  if (inherited) {
    for (std::uint32_t g = saved.first_new; g < slots; ++g) w.chord_of[g] = labels[g - saved.first_new];
  } else {
    for (std::uint32_t g = saved.first_new; g < slots; ++g)
      for (std::uint8_t parity = 0; parity < 2; ++parity) {
        if (w.chord_of[g][parity] != none) continue;
        const std::uint32_t id = fresh_label_++;
        for_each_passage(sides_, {g, parity}, [&](Passage p) {
          if (p.face < saved.first_new) save(p.face);
          w.chord_of[p.face][p.entry % 2] = id;
        });
      }
  }
  // The glued faces, saved first, are no longer on the surface.
  for (std::size_t i = static_cast<std::size_t>(m.face_count); i < saved.labels.size(); ++i)
    if (w.is_self_crossing(saved.labels[i].first)) ++w.self_crossings;
  for (std::uint32_t g = saved.first_new; g < slots; ++g)
    if (w.is_self_crossing(g)) ++w.self_crossings;
}

void Untangler::restore_labels(const Move& m, Walks& w, const Relabel& saved) {
  for (std::size_t g = saved.first_new; g < saved.first_new + static_cast<std::size_t>(m.new_face_count()); ++g)
    w.chord_of[g] = {none, none};
  for (const auto& [f, labels] : saved.labels) w.chord_of[f] = labels;
  w.self_crossings = saved.self_crossings;
}

bool Untangler::search_from(std::vector<Vertex_id> near, int depth, std::size_t target, std::size_t& nodes,
                            Walks& labels) {
  std::vector<Move> moves;
  for (Vertex_id v : near) {
    if (v.index() >= cavity_.vertex_count()) continue;
    for (const Cavity::Edge_out& e : cavity_.edges_out(v))
      for (Move_type t : {Move_type::corner, Move_type::wedge, Move_type::strip})
        for (int r = 0; r < 4; ++r) {
          Move m;
          if (!cavity_.try_move(t, e.face, r, m)) continue;
          if (std::none_of(moves.begin(), moves.end(), [&](const Move& o) { return o.same_faces(m); }))
            moves.push_back(m);
        }
  }
  Relabel saved;
  for (const Move& m : moves) {
    if (nodes++ >= options_.search_nodes) return false;
    if (!apply(m)) continue;
    relabel_after_flip(m, labels, saved);
    if (labels.self_crossings < target) return true;
    if (depth > 1) {
      std::vector<Vertex_id> next = near;
      next.insert(next.end(), cavity_.hexes().back().begin(), cavity_.hexes().back().end());
      if (search_from(std::move(next), depth - 1, target, nodes, labels)) return true;
    }
    undo();
    restore_labels(m, labels, saved);
  }
  return false;
}

bool Untangler::flipped_in(const Walks& w, const Lens_arcs& a, bool neutral) {
  const Failed_tries::Key key = try_key(w, a, neutral);
  const std::size_t cap = fill_cap(a);
  if (failed_.has(key, cap)) return false;
  Lens lens;
  const bool is_lens = lens_region(w, a, lens) && !lens.alpha.empty() && !lens.beta.empty();
  const bool done = is_lens && flip_in(lens, neutral);
  if (!done) failed_.add(key, cap, read_by(lens));
  clear(lens);
  return done;
}

bool Untangler::follow_flip(Walks& w, Lens_queue& queue) {
  const Move& m = flips_.back();
  if (m.type != Move_type::corner) return false;
  const std::vector<std::pair<std::uint32_t, std::size_t>> steps = steps_through(w, m);
  // Per chord the flip passes: its steps there, and the candidates' starts
  // that can meet them before the flip and after.
  struct Chord_steps {
    std::uint32_t chord;
    std::vector<std::size_t> steps, starts;
  };
  std::vector<Chord_steps> chords;
  for (const auto& [c, k] : steps) {
    auto it = std::find_if(chords.begin(), chords.end(), [c = c](const Chord_steps& x) { return x.chord == c; });
    if (it == chords.end()) it = chords.insert(chords.end(), {c, {}, {}});
    it->steps.push_back(k);
  }
  for (Chord_steps& c : chords) queue.starts_near(w, c.chord, c.steps, c.starts);
  if (!patch_corner_flip(cavity_, sides_, m, steps, w)) return false;
  for (Chord_steps& c : chords) {
    queue.starts_near(w, c.chord, c.steps, c.starts);
    queue.refresh(w, c.chord, c.starts);
  }
  return true;
}

Untangling Untangler::run() {
  Untangling r;
  Walks w;
  walk_chords(cavity_, sides_, w);
  mark_crossings(w);
  r.self_crossings_before = w.self_crossings;
  // The best state: the fewest self-crossings so far and, on surfaces of up
  // to fewest_quads_max_quads, of those the fewest quads (the second member
  // stays 0 above it).
  const bool fewest_quads = cavity_.face_count() <= options_.fewest_quads_max_quads;
  using State = std::pair<std::size_t, std::size_t>;
  const auto state = [&] { return State{w.self_crossings, fewest_quads ? cavity_.face_count() : 0}; };
  State best = state();
  std::size_t best_flips = 0, stalled = 0;
  // Rounds: one flip in each lens whose arcs are still there, then the
  // chords again.  A lens whose quads are all alive has the same arcs as
  // when it was found: flips elsewhere took none of its quads, and corner
  // and wedge flips reconnect no chord (its region is filled again on the
  // cavity as it is now).  On small surfaces a round
  // is one flip in the smallest lens, which then stays the smallest until it
  // closes: lenses flipped side by side block each other more often.
  const bool one_per_round = cavity_.face_count() <= options_.one_flip_per_walk_max_quads;
  // Flips after the last closed lens before giving up: a lens that keeps
  // some strand or crossing it cannot push out would otherwise keep the
  // flips going around it.  In rounds, rounds.
  const std::size_t stall_limit = one_per_round ? 2 * cavity_.face_count() + 16 : options_.stall_rounds;
  // Lenses are looked for with short arcs first, longer ones when no short
  // lens flips.
  std::size_t arc = std::min(options_.first_arc, options_.max_arc);
  Lens_queue queue;  // one flip per walk: the candidates, kept through corner flips
  bool queued = false;
  while (w.self_crossings > 0 && stalled <= stall_limit) {
    bool flipped = false, patched = false;
    std::vector<Lens_arcs> candidates;
    // A neutral flip only when no lens shrinks, and one at a time.
    if (one_per_round) {
      if (!queued || queue.max_arc() != arc) {
        queue.rebuild(w, arc);
        queued = true;
      }
      for (int neutral = 0; neutral < 2 && !flipped; ++neutral)
        for (const Lens_arcs& a : queue)
          if (full() || (flipped = flipped_in(w, a, neutral == 1))) break;
      if (flipped)
        patched = follow_flip(w, queue);
      else
        candidates.assign(queue.begin(), queue.end());
    } else {
      candidates = lens_candidates(w, arc, arc_stamps_);
      for (int neutral = 0; neutral < 2 && !flipped; ++neutral)
        for (const Lens_arcs& a : candidates) {
          if (full()) break;
          // Flips earlier in the round may have taken a's quads.  (With one
          // flip per walk, the walk is patched or made again after every
          // flip, so every face on it is alive.)
          if (arcs_alive(w, a) && flipped_in(w, a, neutral == 1)) {
            flipped = true;
            if (neutral == 1) break;
          }
        }
    }
    if (!flipped) flipped = search_near(w, candidates) || merge_odd_chords(w);
    if (!flipped) {
      if (arc >= options_.max_arc) break;
      arc = std::min(2 * arc, options_.max_arc);
      continue;
    }
    ++stalled;
    if (!patched) {
      walk_chords(cavity_, sides_, w);
      mark_crossings(w);
      queued = false;
    }
    if (const auto now = state(); now < best) {
      if (now.first < best.first) stalled = 0;
      best = now;
      best_flips = flips_.size();
    }
  }
  // The flips after the best state (a merge of two odd chords whose lenses
  // then did not close, corner flips that led to no wedge) are taken back.
  while (flips_.size() > best_flips) undo();
  r.self_crossings_after = best.first;
  for (const Move& f : flips_) {
    const Move_type t = f.type;
    std::size_t& n = t == Move_type::corner ? r.corner_flips : t == Move_type::wedge ? r.wedge_flips : r.strip_flips;
    ++n;
  }
  static_cast<Glued_stage&>(r) = glued_stage(cavity_, surface_, placed_, vertex_count_);
  return r;
}

}  // namespace

Untangling untangle_chords(const Quad_soup& surface, const std::vector<Hex>& placed,
                           const Untangling_options& options) {
  return Untangler(surface, placed, options).run();
}

}  // namespace hexcomb
