#include "hexcomb/volume/face_surfaces.hpp"

#include <algorithm>

namespace hexcomb {

std::size_t for_each_face_surface(const Hex_complex& complex, const Face_surface_rules& rules,
                                  const std::function<bool(std::span<const std::uint32_t>)>& found) {
  const Gmap<3>& g = complex.map();
  const Hex_complex::Cells faces = complex.faces();
  const Hex_complex::Cells edges = complex.edges();
  std::vector<bool> is_border(edges.size(), false);
  for (std::uint32_t e : rules.border)
    if (e < edges.size()) is_border[e] = true;

  // The edges of each candidate face, with multiplicity (a face glued to
  // itself may hold an edge twice), and the faces at each edge.
  std::vector<std::vector<std::uint32_t>> edges_of(faces.size());
  std::vector<std::vector<std::uint32_t>> faces_at(edges.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    if (faces.on_boundary[f] && !rules.boundary_faces) continue;
    Dart d = faces.dart[f];
    for (int s = 0; s < 4; ++s, d = g.alpha(d, 0, 1)) {
      edges_of[f].push_back(edges.of_dart[d]);
      faces_at[edges.of_dart[d]].push_back(f);
    }
  }

  // Breadth-first order through shared edges, from the border first, then
  // from any face not reached yet (closed surfaces).
  std::vector<std::uint32_t> order;
  {
    std::vector<bool> queued(faces.size(), false);
    auto queue_face = [&](std::uint32_t f) {
      if (queued[f] || edges_of[f].empty()) return;
      queued[f] = true;
      order.push_back(f);
    };
    for (std::uint32_t e : rules.border)
      if (e < edges.size())
        for (std::uint32_t f : faces_at[e]) queue_face(f);
    std::size_t head = 0;
    auto drain = [&] {
      for (; head < order.size(); ++head)
        for (std::uint32_t e : edges_of[order[head]])
          for (std::uint32_t f : faces_at[e]) queue_face(f);
    };
    for (std::uint32_t seed = 0; seed < faces.size(); ++seed) {
      drain();
      queue_face(seed);
    }
    drain();
  }

  std::vector<int> count(edges.size(), 0), undecided(edges.size(), 0);
  for (std::uint32_t f : order)
    for (std::uint32_t e : edges_of[f]) ++undecided[e];
  auto allowed_final = [&](std::uint32_t e) {
    if (rules.folds) return edges.on_boundary[e] ? count[e] == 0 : count[e] <= 2;
    return is_border[e] ? count[e] == 1 : count[e] == 0 || count[e] == 2;
  };
  auto too_many = [&](std::uint32_t e) { return count[e] > (is_border[e] ? 1 : 2); };
  for (std::uint32_t e : rules.border)
    if (e < edges.size() && undecided[e] == 0) return 0;  // a border edge no face can reach

  std::vector<std::uint32_t> chosen;
  std::size_t reported = 0;
  bool stop = false;
  // Decide face order[k]: taken (with) or not.
  std::function<void(std::size_t)> decide = [&](std::size_t k) {
    if (stop) return;
    if (k == order.size()) {
      if (chosen.empty()) return;
      std::vector<std::uint32_t> sorted = chosen;
      std::sort(sorted.begin(), sorted.end());
      ++reported;
      if (!found(sorted)) stop = true;
      return;
    }
    const std::uint32_t f = order[k];
    for (int take = 1; take >= 0 && !stop; --take) {
      if (take && chosen.size() >= rules.max_faces) continue;
      bool ok = true;
      for (std::uint32_t e : edges_of[f]) {
        --undecided[e];
        if (take) ++count[e];
      }
      for (std::uint32_t e : edges_of[f])
        if (too_many(e) || (undecided[e] == 0 && !allowed_final(e))) ok = false;
      if (ok) {
        if (take) chosen.push_back(f);
        decide(k + 1);
        if (take) chosen.pop_back();
      }
      for (std::uint32_t e : edges_of[f]) {
        ++undecided[e];
        if (take) --count[e];
      }
    }
  };
  decide(0);
  return reported;
}

}  // namespace hexcomb
