#include "hexcomb/volume/face_surfaces.hpp"

#include <algorithm>

namespace hexcomb {

std::size_t for_each_face_surface(const Hex_complex& complex, const Face_surface_rules& rules,
                                  const std::function<bool(std::span<const std::uint32_t>)>& found) {
  return for_each_face_surface(complex, rules,
                               [&](std::span<const std::uint32_t> faces, std::span<const std::uint8_t>) { return found(faces); });
}

std::size_t for_each_face_surface(
    const Hex_complex& complex, const Face_surface_rules& rules,
    const std::function<bool(std::span<const std::uint32_t> faces, std::span<const std::uint8_t> copies)>& found) {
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
  const bool multiple = rules.max_copies > 1;
  auto allowed_final = [&](std::uint32_t e) {
    if (multiple) return count[e] % 2 == (is_border[e] ? 1 : 0);
    if (rules.folds) return edges.on_boundary[e] ? count[e] == 0 : count[e] <= 2;
    return is_border[e] ? count[e] == 1 : count[e] == 0 || count[e] == 2;
  };
  auto too_many = [&](std::uint32_t e) {
    return count[e] > (multiple ? 4 * rules.max_copies : is_border[e] ? 1 : 2);
  };
  for (std::uint32_t e : rules.border)
    if (e < edges.size() && undecided[e] == 0) return 0;  // a border edge no face can reach

  std::vector<std::uint32_t> chosen;
  std::vector<std::uint8_t> copies;
  std::size_t total = 0;
  std::size_t reported = 0;
  bool stop = false;
  const int most = std::max<int>(1, rules.max_copies);
  // Decide face order[k]: crossed `take` times, most first.
  std::function<void(std::size_t)> decide = [&](std::size_t k) {
    if (stop) return;
    if (k == order.size()) {
      if (chosen.empty()) return;
      std::vector<std::size_t> by_face(chosen.size());
      for (std::size_t i = 0; i < by_face.size(); ++i) by_face[i] = i;
      std::sort(by_face.begin(), by_face.end(), [&](std::size_t a, std::size_t b) { return chosen[a] < chosen[b]; });
      std::vector<std::uint32_t> sorted_faces;
      std::vector<std::uint8_t> sorted_copies;
      for (std::size_t i : by_face) {
        sorted_faces.push_back(chosen[i]);
        sorted_copies.push_back(copies[i]);
      }
      ++reported;
      if (!found(sorted_faces, sorted_copies)) stop = true;
      return;
    }
    const std::uint32_t f = order[k];
    for (int take = most; take >= 0 && !stop; --take) {
      if (take > 0 && total + (multiple ? static_cast<std::size_t>(take) : 1) > rules.max_faces) continue;
      bool ok = true;
      for (std::uint32_t e : edges_of[f]) {
        --undecided[e];
        count[e] += take;
      }
      for (std::uint32_t e : edges_of[f])
        if (too_many(e) || (undecided[e] == 0 && !allowed_final(e))) ok = false;
      if (ok) {
        if (take) {
          chosen.push_back(f);
          copies.push_back(static_cast<std::uint8_t>(take));
          total += multiple ? static_cast<std::size_t>(take) : 1;
        }
        decide(k + 1);
        if (take) {
          chosen.pop_back();
          copies.pop_back();
          total -= multiple ? static_cast<std::size_t>(take) : 1;
        }
      }
      for (std::uint32_t e : edges_of[f]) {
        ++undecided[e];
        count[e] -= take;
      }
    }
  };
  decide(0);
  return reported;
}

}  // namespace hexcomb
