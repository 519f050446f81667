#include "hexcomb/surface/self_intersection_pairing.hpp"

#include "hexcomb/kernel/assert.hpp"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace hexcomb {

namespace {

constexpr std::size_t none = static_cast<std::size_t>(-1);

struct Loop {
  std::size_t first = 0, second = 0;  // indices into the working sequence
};

// The points of seq visited twice, by first visit: (first, second) indices.
std::vector<Loop> doubles(const Closed_curve& curve, const std::vector<std::size_t>& seq) {
  std::unordered_map<Quad_index, std::size_t> first;
  std::vector<Loop> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const auto [it, fresh] = first.try_emplace(curve.quads[seq[i]], i);
    if (!fresh) out.push_back({it->second, i});
  }
  std::sort(out.begin(), out.end(), [](const Loop& a, const Loop& b) { return a.first < b.first; });
  return out;
}

// The innermost loops: in order of second visits, a loop is innermost
// exactly when no loop closed before it opened after it.
std::vector<Loop> innermost(const std::vector<Loop>& loops) {
  std::vector<Loop> by_close = loops;
  std::sort(by_close.begin(), by_close.end(), [](const Loop& a, const Loop& b) { return a.second < b.second; });
  std::vector<Loop> out;
  std::size_t latest_open = none;
  for (const Loop& l : by_close) {
    if (latest_open == none || latest_open < l.first) out.push_back(l);
    latest_open = latest_open == none ? l.first : std::max(latest_open, l.first);
  }
  return out;  // by close, and so by first visit too: innermost loops do not nest
}

Point_type type_of(const Closed_curve& curve, Quad_index p, Quad_index q) {
  return point_type(curve.minimum_order.at(p), curve.minimum_order.at(q));
}

}  // namespace

const char* to_string(Point_pair::Kind kind) {
  switch (kind) {
    case Point_pair::Kind::triple_circuit: return "triple_circuit";
    case Point_pair::Kind::interleaved: return "interleaved";
    case Point_pair::Kind::crossing: return "crossing";
  }
  return "unknown";
}

Self_intersection_pairing pair_self_intersections(const Closed_curve& curve) {
  Self_intersection_pairing out;
  out.piece.assign(curve.quads.size(), 0);
  std::vector<std::size_t> seq(curve.quads.size());  // positions still on the rest, in curve order
  for (std::size_t i = 0; i < seq.size(); ++i) seq[i] = i;
  for (;;) {
    const std::vector<Loop> loops = innermost(doubles(curve, seq));
    // A largest set of pairwise disjoint loops (by earliest close), pairs of
    // consecutive ones.
    std::vector<Loop> kept;
    for (const Loop& l : loops)
      if (kept.empty() || kept.back().second < l.first) kept.push_back(l);
    if (kept.size() % 2 == 1) kept.pop_back();
    if (kept.empty()) break;
    ++out.rounds;
    std::vector<bool> cut(seq.size(), false);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const std::size_t piece = out.pieces++;
      // The loop's visits after the base's first one go with the loop; the
      // base stays on the rest, visited once.
      for (std::size_t i = kept[k].first + 1; i <= kept[k].second; ++i) {
        out.piece[seq[i]] = piece;
        cut[i] = true;
      }
      if (k % 2 == 1) {
        const Quad_index p = curve.quads[seq[kept[k - 1].first]], q = curve.quads[seq[kept[k].first]];
        out.pairs.push_back({Point_pair::Kind::triple_circuit, p, q, type_of(curve, p, q), piece - 1, piece});
      }
    }
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < seq.size(); ++i)
      if (!cut[i]) rest.push_back(seq[i]);
    seq = std::move(rest);
  }
  // What is left: interleaved points, in order of first visit.
  const std::vector<Loop> left = doubles(curve, seq);
  for (std::size_t k = 0; k + 1 < left.size(); k += 2) {
    const Quad_index p = curve.quads[seq[left[k].first]], q = curve.quads[seq[left[k + 1].first]];
    out.pairs.push_back({Point_pair::Kind::interleaved, p, q, type_of(curve, p, q), 0, 0});
  }
  if (left.size() % 2 == 1) out.unpaired = curve.quads[seq[left.back().first]];
  // Every other point's two visits lie on two pieces: crossings of two
  // pieces, grouped by the pair of pieces, in curve order along the earlier
  // piece (the lower number's visits come first along it).
  std::unordered_set<Quad_index> paired;
  for (const Point_pair& pair : out.pairs) paired.insert({pair.p, pair.q});
  if (out.unpaired) paired.insert(*out.unpaired);
  std::unordered_map<Quad_index, std::size_t> first_visit;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, Quad_index>>> between;
  for (std::size_t i = 0; i < curve.quads.size(); ++i) {
    const auto [it, fresh] = first_visit.try_emplace(curve.quads[i], i);
    if (fresh || paired.contains(curve.quads[i])) continue;
    const std::size_t a = out.piece[it->second], b = out.piece[i];
    if (a == b) continue;
    // Ordered by the visit on the lower-numbered piece.
    const std::size_t along = a < b ? it->second : i;
    between[{std::min(a, b), std::max(a, b)}].push_back({along, curve.quads[i]});
  }
  for (auto& [pieces, crossings] : between) {
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const Quad_index p = crossings[k].second, q = crossings[k + 1].second;
      out.pairs.push_back({Point_pair::Kind::crossing, p, q, type_of(curve, p, q), pieces.first, pieces.second});
    }
    // Two closed curves on a sphere cross an even number of times (Jordan).
    HEXCOMB_ASSERT(crossings.size() % 2 == 0);
  }
  return out;
}

}  // namespace hexcomb
