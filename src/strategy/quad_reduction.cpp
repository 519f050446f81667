#include "quad_reduction.hpp"

#include "cavity.hpp"

#include <algorithm>

namespace hexcomb {

namespace {

// The most quads one hex takes off the surface (a cap); closing the last
// cube is left to what meshes the core.
constexpr int best_face_delta = -4;

// Hexes by the quads they take off, most first: the best sequence found
// early bounds the rest of the search.  The other order, fewest first,
// reaches other sequences within the same budget and so another local
// optimum (Reduction_options::fewest_first).
constexpr std::array<Move_type, 6> most_first = {Move_type::cap,    Move_type::wedge,  Move_type::strip,
                                                 Move_type::corner, Move_type::domino, Move_type::face};
constexpr std::array<Move_type, 6> fewest_first = {Move_type::face,  Move_type::domino, Move_type::corner,
                                                   Move_type::strip, Move_type::wedge,  Move_type::cap};

class Reducer {
 public:
  Reducer(const Quad_soup& surface, const std::vector<Hex>& placed, const Reduction_options& options)
      : options_(options),
        surface_(surface),
        vertex_count_(cavity_vertex_count(surface, placed)),
        cavity_(surface.quads.values(), vertex_count_, placed),
        placed_(placed.size()) {}

  Quad_reduction run();

 private:
  // The depth-first search below the sequence so far (seq_, its face
  // change delta), keeping the best in best_.
  void search(int delta);
  // The valid moves whose first glued face holds a vertex of the sequence's
  // hexes (the seed alone when the sequence is empty) and whose face change
  // can still lead below the best.
  void moves_near(std::uint32_t seed, int delta, std::vector<Move>& out);
  void mark(const Hex& h, int by);
  bool full() const { return cavity_.hexes().size() - placed_ >= options_.max_hexes; }

  Reduction_options options_;
  const Quad_soup& surface_;
  std::size_t vertex_count_;  // the cavity's first new id
  Cavity cavity_;
  std::size_t placed_;
  std::uint32_t seed_ = 0;
  std::vector<Move> seq_, best_;
  int best_delta_ = 0;
  std::size_t nodes_ = 0;
  std::vector<std::uint8_t> touched_;  // per vertex: hexes of the sequence through it
  std::vector<std::uint32_t> touched_list_;
  std::vector<std::uint8_t> face_seen_;  // per face slot, scratch of moves_near
};

void Reducer::mark(const Hex& h, int by) {
  for (Vertex_id v : h) {
    if (touched_.size() <= v.index()) touched_.resize(v.index() + 1, 0);
    std::uint8_t& t = touched_[v.index()];
    if (by > 0 && t++ == 0) touched_list_.push_back(v.index());
    if (by < 0 && --t == 0) touched_list_.erase(std::find(touched_list_.begin(), touched_list_.end(), v.index()));
  }
}

void Reducer::moves_near(std::uint32_t seed, int delta, std::vector<Move>& out) {
  out.clear();
  const int left = options_.depth - static_cast<int>(seq_.size());
  std::vector<std::uint32_t> seeds;
  if (seq_.empty()) {
    seeds.push_back(seed);
  } else {
    face_seen_.resize(cavity_.face_slots(), 0);
    for (std::uint32_t v : touched_list_)
      for (const Cavity::Edge_out& e : cavity_.edges_out(vertex_at(v)))
        if (!face_seen_[e.face]) {
          face_seen_[e.face] = 1;
          seeds.push_back(e.face);
        }
    for (std::uint32_t f : seeds) face_seen_[f] = 0;
  }
  for (Move_type t : options_.fewest_first ? fewest_first : most_first) {
    // After this hex, the others take at most best_face_delta each.
    if (delta + (6 - 2 * glued_face_count(t)) + best_face_delta * (left - 1) >= best_delta_) continue;
    const std::size_t first_of_type = out.size();
    for (std::uint32_t f : seeds)
      for (int r = 0; r < first_face_rotations(t); ++r) {
        Move m;
        if (!cavity_.try_move(t, f, r, m) || !meets_surface_in_cells(cavity_, m)) continue;
        if (std::none_of(out.begin() + static_cast<std::ptrdiff_t>(first_of_type), out.end(),
                         [&](const Move& o) { return o.same_faces(m); }))
          out.push_back(m);
      }
  }
}

void Reducer::search(int delta) {
  if (delta < best_delta_ || (delta == best_delta_ && delta < 0 && seq_.size() < best_.size())) {
    best_delta_ = delta;
    best_ = seq_;
  }
  if (static_cast<int>(seq_.size()) >= options_.depth || nodes_ >= options_.seed_nodes) return;
  std::vector<Move> moves;
  moves_near(seed_, delta, moves);
  for (const Move& m : moves) {
    if (nodes_++ >= options_.seed_nodes) return;
    cavity_.apply(m);
    seq_.push_back(m);
    mark(cavity_.hexes().back(), +1);
    search(delta + m.face_delta());
    mark(cavity_.hexes().back(), -1);
    seq_.pop_back();
    cavity_.undo();
  }
}

Quad_reduction Reducer::run() {
  Quad_reduction r;
  r.quads_before = cavity_.face_count();
  // Faces to start a search from, first in, first out; a face is queued
  // again when a sequence lands near it.
  std::vector<std::uint32_t> queue = cavity_.alive_face_ids();
  std::vector<std::uint8_t> queued(cavity_.face_slots(), 1);
  for (std::size_t head = 0; head < queue.size() && !full(); ++head) {
    const std::uint32_t f = queue[head];
    queued[f] = 0;
    if (!cavity_.is_alive(f)) continue;
    seed_ = f;
    best_.clear();
    best_delta_ = 0;
    nodes_ = 0;
    search(0);
    if (best_delta_ >= 0) continue;
    // The search undid every hex it tried, so the moves it kept apply again
    // as they were found.
    for (const Move& m : best_) cavity_.apply(m);
    ++r.sequences;
    queued.resize(cavity_.face_slots(), 0);
    // Two rings of faces around the new hexes.
    std::vector<std::uint32_t> ring;
    for (auto h = cavity_.hexes().end() - static_cast<std::ptrdiff_t>(best_.size()); h != cavity_.hexes().end(); ++h)
      for (Vertex_id v : *h)
        for (const Cavity::Edge_out& e : cavity_.edges_out(v)) ring.push_back(e.face);
    const std::size_t first_ring = ring.size();
    for (std::size_t i = 0; i < first_ring; ++i)
      for (Vertex_id v : cavity_.face(ring[i]))
        for (const Cavity::Edge_out& e : cavity_.edges_out(v)) ring.push_back(e.face);
    for (std::uint32_t g : ring)
      if (!queued[g]) {
        queued[g] = 1;
        queue.push_back(g);
      }
  }
  r.quads_after = cavity_.face_count();
  static_cast<Glued_stage&>(r) = glued_stage(cavity_, surface_, placed_, vertex_count_);
  return r;
}

}  // namespace

Quad_reduction reduce_quads(const Quad_soup& surface, const std::vector<Hex>& placed,
                            const Reduction_options& options) {
  return Reducer(surface, placed, options).run();
}

}  // namespace hexcomb
