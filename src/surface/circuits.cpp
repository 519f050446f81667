#include "hexcomb/surface/circuits.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <utility>

namespace hexcomb {

Closed_curve chord_curve(const Chords& chords, const Window_orders& window, std::size_t c) {
  Closed_curve curve;
  for (std::size_t k = 0; k < chords.length(c); ++k) curve.quads.push_back(chords.quad(c, k));
  for (const auto& p : self_intersection_points(chords, window, c)) curve.minimum_order[p.quad] = p.minimum_order;
  return curve;
}

namespace {

// A curve being decomposed: positions into the original curve, in cyclic order.
struct Working_curve {
  const Closed_curve* curve;
  std::vector<std::size_t> positions;

  Quad_index quad(std::size_t i) const { return curve->quads[positions[i]]; }
  std::size_t size() const { return positions.size(); }
  // The indices (into positions) of each quad visited twice.
  std::unordered_map<Quad_index, std::pair<std::size_t, std::size_t>> doubles() const {
    std::unordered_map<Quad_index, std::pair<std::size_t, std::size_t>> first, both;
    for (std::size_t i = 0; i < size(); ++i) {
      auto [it, fresh] = first.try_emplace(quad(i), i, i);
      if (!fresh) both[quad(i)] = {it->second.first, i};
    }
    return both;
  }
};

// The cyclic index range from i to j (both included), as indices.
std::vector<std::size_t> arc(std::size_t i, std::size_t j, std::size_t n) {
  std::vector<std::size_t> out;
  for (std::size_t k = i;; k = (k + 1) % n) {
    out.push_back(k);
    if (k == j) break;
  }
  return out;
}

// The circuit on the arc from index i to index j (visits of its base), when
// no quad strictly inside is visited twice; `twice` holds the curve's points.
bool make_circuit(const Working_curve& w, std::size_t i, std::size_t j,
                  const std::unordered_map<Quad_index, std::pair<std::size_t, std::size_t>>& twice, Circuit& out) {
  std::set<Quad_index> inside;
  out.visits.clear();
  out.crossings.clear();
  out.base = w.quad(i);
  for (std::size_t k : arc(i, j, w.size())) {
    out.visits.push_back(w.positions[k]);
    if (k == i || k == j) continue;
    if (!inside.insert(w.quad(k)).second) return false;
    if (twice.count(w.quad(k))) out.crossings.push_back(w.quad(k));
  }
  std::sort(out.crossings.begin(), out.crossings.end());
  return true;
}

bool strictly_inside(std::size_t k, std::size_t i, std::size_t j) { return i < k && k < j; }

// Every triple-circuit of the working curve.
std::vector<Triple_circuit> triples_of(const Working_curve& w) {
  const auto twice = w.doubles();
  std::vector<std::pair<Quad_index, std::pair<std::size_t, std::size_t>>> points(twice.begin(), twice.end());
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
  std::vector<Triple_circuit> out;
  const std::size_t n = w.size();
  for (std::size_t x = 0; x < points.size(); ++x)
    for (std::size_t y = x + 1; y < points.size(); ++y) {
      const auto [a1, a2] = points[x].second;
      const auto [b1, b2] = points[y].second;
      const bool b1_in = strictly_inside(b1, a1, a2), b2_in = strictly_inside(b2, a1, a2);
      if (b1_in != b2_in) continue;  // interleaved: no two disjoint loops
      Triple_circuit t;
      t.p = points[x].first;
      t.q = points[y].first;
      // L: the arc of P that does not hold Q; R: the arc of Q that does not hold P.
      const bool left_ok = b1_in ? make_circuit(w, a2, a1, twice, t.left) : make_circuit(w, a1, a2, twice, t.left);
      if (!left_ok) continue;
      const bool a_in = strictly_inside(a1, b1, b2);
      const bool right_ok = a_in ? make_circuit(w, b2, b1, twice, t.right) : make_circuit(w, b1, b2, twice, t.right);
      if (!right_ok) continue;
      // M: what is left, P and Q once each.
      std::set<std::size_t> cut;
      for (std::size_t k : t.left.visits) cut.insert(k);
      for (std::size_t k : t.right.visits) cut.insert(k);
      std::set<Quad_index> seen;
      t.middle_is_circuit = true;
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t pos = w.positions[k];
        const bool is_base_visit = (k == a1 || k == b1);
        if (cut.count(pos) && !is_base_visit) continue;
        t.middle.push_back(pos);
        if (!seen.insert(w.quad(k)).second) t.middle_is_circuit = false;
      }
      // The other points whose two visits lie in different circuits.
      std::vector<char> part(w.curve->quads.size(), 1);  // by position: 0 left, 1 middle, 2 right
      for (std::size_t pos : t.left.visits) part[pos] = 0;
      for (std::size_t pos : t.right.visits) part[pos] = 2;
      for (const auto& [quad, where] : twice)
        if (quad != t.p && quad != t.q && part[w.positions[where.first]] != part[w.positions[where.second]])
          t.crossings.push_back(quad);
      std::sort(t.crossings.begin(), t.crossings.end());
      t.type = point_type(w.curve->minimum_order.at(t.p), w.curve->minimum_order.at(t.q));
      out.push_back(std::move(t));
    }
  return out;
}

struct Search {
  const Closed_curve& curve;
  const Decomposition_options& options;
  std::size_t steps = 0;
  std::set<std::set<std::pair<Quad_index, Quad_index>>> seen, visited;
  std::vector<Decomposition> found;
  std::vector<Triple_circuit> path;

  std::set<std::pair<Quad_index, Quad_index>> pairs() const {
    std::set<std::pair<Quad_index, Quad_index>> key;
    for (const auto& t : path) key.insert({std::min(t.p, t.q), std::max(t.p, t.q)});
    return key;
  }

  void record() {
    if (!seen.insert(pairs()).second) return;
    std::set<Quad_index> used;
    for (const auto& t : path) {
      used.insert(t.p);
      used.insert(t.q);
    }
    Decomposition d;
    d.triples = path;
    for (const auto& [quad, order] : curve.minimum_order)
      if (!used.count(quad)) d.unpaired.push_back(quad);
    found.push_back(std::move(d));
  }

  void run(const Working_curve& w) {
    if (found.size() >= options.max_decompositions || steps >= options.max_steps) return;
    // The same pairs cut off in another order leave the same middle.
    if (!path.empty() && !visited.insert(pairs()).second) return;
    std::vector<Triple_circuit> choices = triples_of(w);
    // Orientable basic surfaces first, as the paper prefers them.
    std::stable_sort(choices.begin(), choices.end(),
                     [](const Triple_circuit& a, const Triple_circuit& b) { return a.orientable() && !b.orientable(); });
    if (choices.empty()) {
      record();
      return;
    }
    for (Triple_circuit& t : choices) {
      if (found.size() >= options.max_decompositions || ++steps > options.max_steps) return;
      Working_curve next{w.curve, t.middle};
      path.push_back(std::move(t));
      run(next);
      path.pop_back();
    }
  }
};

}  // namespace

std::vector<Circuit> circuits(const Closed_curve& curve) {
  Working_curve w{&curve, {}};
  for (std::size_t i = 0; i < curve.quads.size(); ++i) w.positions.push_back(i);
  const auto twice = w.doubles();
  std::vector<std::pair<Quad_index, std::pair<std::size_t, std::size_t>>> points(twice.begin(), twice.end());
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
  std::vector<Circuit> out;
  for (const auto& [quad, where] : points) {
    Circuit c;
    if (make_circuit(w, where.first, where.second, twice, c)) out.push_back(c);
    if (make_circuit(w, where.second, where.first, twice, c)) out.push_back(c);
  }
  return out;
}

std::vector<Triple_circuit> triple_circuits(const Closed_curve& curve) {
  Working_curve w{&curve, {}};
  for (std::size_t i = 0; i < curve.quads.size(); ++i) w.positions.push_back(i);
  return triples_of(w);
}

std::size_t Decomposition::orientable_count() const {
  return static_cast<std::size_t>(
      std::count_if(triples.begin(), triples.end(), [](const Triple_circuit& t) { return t.orientable(); }));
}

std::vector<Decomposition> decompositions(const Closed_curve& curve, const Decomposition_options& options) {
  Search search{curve, options, 0, {}, {}, {}, {}};
  Working_curve w{&curve, {}};
  for (std::size_t i = 0; i < curve.quads.size(); ++i) w.positions.push_back(i);
  search.run(w);
  std::stable_sort(search.found.begin(), search.found.end(), [](const Decomposition& a, const Decomposition& b) {
    if (a.unpaired.size() != b.unpaired.size()) return a.unpaired.size() < b.unpaired.size();
    return a.triples.size() - a.orientable_count() < b.triples.size() - b.orientable_count();
  });
  return std::move(search.found);
}

}  // namespace hexcomb
