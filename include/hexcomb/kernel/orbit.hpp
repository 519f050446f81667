// The one orbit traversal of the kernel: a breadth-first walk over darts by
// steps, lazy like CGAL's darts_of_orbit.  A step is what leads from a dart to
// its neighbours: the alpha_i of an Alpha_set (Gmap::darts_of_orbit), or a
// word in the alphas such as the opposite-edge step alpha_1 alpha_0 alpha_1
// that sheets and chords are orbits of.  Labelling every orbit and
// two-colouring darts are written once here on top of it.
#pragma once

#include "hexcomb/kernel/dart.hpp"

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace hexcomb {

// The darts reached from a start, in breadth-first order starting with it.
// step(d, emit) calls emit(e) for every neighbour e of d; claim(e) records
// that e is met and says whether it was new (a mark, a label), so the walk
// holds no visited set of its own.  A dart's steps are taken when iteration
// moves past it: stopping early leaves the rest of the orbit unclaimed.
template <typename Step, typename Claim>
class Orbit_walk {
 public:
  Orbit_walk(Step step, Claim claim) : step_(std::forward<Step>(step)), claim_(std::forward<Claim>(claim)) {}
  Orbit_walk(Dart start, Step step, Claim claim) : Orbit_walk(std::forward<Step>(step), std::forward<Claim>(claim)) {
    restart(start);
  }

  // A new walk from start, reusing the storage; the caller's claims persist.
  void restart(Dart start) {
    queue_.clear();
    expanded_ = 0;
    if (claim_(start)) queue_.push_back(start);
  }

  class iterator {
   public:
    using value_type = Dart;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    Dart operator*() const { return walk_->queue_[k_]; }
    iterator& operator++() {
      walk_->expand_through(k_++);
      return *this;
    }
    void operator++(int) { ++*this; }
    bool operator==(std::default_sentinel_t) const { return k_ == walk_->queue_.size(); }

   private:
    friend class Orbit_walk;
    iterator(Orbit_walk* walk, std::size_t k) : walk_(walk), k_(k) {}
    Orbit_walk* walk_ = nullptr;
    std::size_t k_ = 0;
  };
  iterator begin() { return {this, 0}; }
  std::default_sentinel_t end() const { return {}; }

  // Walks to the end; the darts met, in order.
  const std::vector<Dart>& run() {
    std::size_t k = expanded_;  // a local: emit's push_back would make the member reload
    for (; k < queue_.size(); ++k) take_steps(queue_[k]);
    expanded_ = k;
    return queue_;
  }
  // The darts claimed so far (those visited and those queued).
  const std::vector<Dart>& claimed() const { return queue_; }

 private:
  void expand_through(std::size_t k) {
    for (; expanded_ <= k; ++expanded_) take_steps(queue_[expanded_]);
  }
  void take_steps(Dart d) {
    step_(d, [this](Dart e) {
      if (claim_(e)) queue_.push_back(e);
    });
  }

  Step step_;
  Claim claim_;
  std::vector<Dart> queue_;
  std::size_t expanded_ = 0;  // queue_[0, expanded_) have had their steps taken
};

// label[d] for every dart d < dart_count: the orbits under step numbered 0..count-1
// in order of their smallest dart; and the count.
template <typename Step>
std::pair<Dart_map<std::uint32_t>, std::size_t> orbit_labels(std::size_t dart_count, Step&& step) {
  constexpr std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  Dart_map<std::uint32_t> label(dart_count, unset);
  std::uint32_t next = 0;
  const auto claim = [&](Dart e) {
    if (label[e] != unset) return false;
    label[e] = next;
    return true;
  };
  Orbit_walk<Step&, decltype(claim)> walk(step, claim);
  for (Dart d : darts(dart_count))
    if (label[d] == unset) {
      walk.restart(d);
      walk.run();
      ++next;
    }
  return {std::move(label), next};
}

// Colours 0/1 for darts so that each step keeps or flips the colour as it
// says: step(d, emit) calls emit(e, flip).  Every orbit is coloured from its
// smallest dart (colour 0); conflict(d) is called for every step from d that
// contradicts the colours (an orientation-reversing loop through d).
template <typename Step, typename Conflict>
Dart_map<std::int8_t> two_colouring(std::size_t dart_count, Step&& step, Conflict&& conflict) {
  Dart_map<std::int8_t> colour(dart_count, -1);
  // The walk's step colours the neighbours it emits, so colour doubles as
  // the claim.
  const auto coloured_step = [&](Dart d, auto&& emit) {
    step(d, [&](Dart e, bool flip) {
      const auto c = static_cast<std::int8_t>(colour[d] ^ static_cast<std::int8_t>(flip));
      if (colour[e] < 0) {
        colour[e] = c;
        emit(e);
      } else if (colour[e] != c) {
        conflict(d);
      }
    });
  };
  Orbit_walk walk(coloured_step, [](Dart) { return true; });
  for (Dart d : darts(dart_count))
    if (colour[d] < 0) {
      colour[d] = 0;
      walk.restart(d);
      walk.run();
    }
  return colour;
}

}  // namespace hexcomb
