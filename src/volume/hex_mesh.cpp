#include "hexcomb/volume/hex_mesh.hpp"

#include "hexcomb/volume/reference_hex.hpp"
#include "tuple_index.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace hexcomb {

namespace {

namespace ref = reference_hex;


// The dart of face (h, f) at face corner i on the side towards face corner
// j = i +- 1: dart 2i when j = i + 1, dart 2(i - 1) + 1 when j = i - 1.
int face_dart(int f, int i, int j) {
  return 8 * f + ((j == (i + 1) % 4) ? 2 * i : 2 * ((i + 3) % 4) + 1);
}

}  // namespace

Vertex_id Hex_mesh::vertex(Dart d) const { return hexes_[hex_of(d)][static_cast<std::size_t>(ref::corner_of(local_dart(d)))]; }

Quad Hex_mesh::face(std::size_t h, int f) const {
  const Hex& hex = hexes_[h];
  const auto& c = ref::faces[static_cast<std::size_t>(f)];
  return {hex[c[0]], hex[c[1]], hex[c[2]], hex[c[3]]};
}

void Hex_mesh::set_points(std::vector<Point> points) {
  if (!points.empty() && points.size() != vertex_count_)
    throw std::invalid_argument(
        fmt::format("Hex_mesh: {} points for {} vertices", points.size(), vertex_count_));
  points_ = std::move(points);
}

Hex_mesh Hex_mesh::from_hexes(std::vector<Hex> hexes, std::size_t vertex_count, std::vector<Point> points) {
  if (hexes.size() > (std::numeric_limits<Dart>::max() - 1) / ref::darts)
    throw std::invalid_argument("Hex_mesh: too many hexes for 32-bit darts");
  for (std::size_t h = 0; h < hexes.size(); ++h)
    for (Vertex_id v : hexes[h])
      if (v >= vertex_count)
        throw std::invalid_argument(
            fmt::format("Hex_mesh: hex {} uses vertex {}, but there are {} vertices", h, v, vertex_count));
  Hex_mesh m;
  m.hexes_ = std::move(hexes);
  m.vertex_count_ = vertex_count;
  m.set_points(std::move(points));

  const std::size_t n = m.hexes_.size();
  Gmap<3>& g = m.map_;
  g.create_darts(ref::darts * n);
  for (std::size_t h = 0; h < n; ++h)
    for (int k = 0; k < ref::darts; ++k)
      for (int i = 0; i < 3; ++i) {
        const int l = ref::local_alpha[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
        if (k < l) g.link_alpha(dart(h, k), dart(h, l), i);
      }

  // alpha_3: the first two faces with the same vertex set are glued when they
  // are the same 4-cycle; a third one stays free (certify() reports it).
  detail::Tuple_index<4> index(3 * n + 16);
  constexpr std::uint32_t none = detail::Tuple_index<4>::absent;
  std::vector<std::uint32_t> first;  // per face id: 6h + f of its first hex face, then none once glued
  first.reserve(3 * n + 16);
  for (std::size_t h = 0; h < n; ++h)
    for (int f = 0; f < 6; ++f) {
      const Quad q = m.face(h, f);
      const auto key = detail::sorted(q);
      if (key[0] == key[1] || key[1] == key[2] || key[2] == key[3]) continue;  // degenerate face
      const std::uint32_t id = index.insert(key);
      const auto here = static_cast<std::uint32_t>(6 * h + static_cast<std::size_t>(f));
      if (id == first.size()) {
        first.push_back(here);
        continue;
      }
      if (first[id] == none) continue;
      const std::size_t h2 = first[id] / 6;
      const int f2 = static_cast<int>(first[id] % 6);
      const Quad q2 = m.face(h2, f2);
      std::array<int, 4> at{};  // position in q2 of each corner of q
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (q2[static_cast<std::size_t>(j)] == q[static_cast<std::size_t>(i)]) at[static_cast<std::size_t>(i)] = j;
      const int step = (at[1] - at[0] + 4) % 4;
      bool cycle = step == 1 || step == 3;
      for (int i = 0; i < 4 && cycle; ++i)
        cycle = (at[static_cast<std::size_t>((i + 1) % 4)] - at[static_cast<std::size_t>(i)] + 4) % 4 == step;
      if (!cycle) continue;  // same vertices, different edges: a twisted face
      first[id] = none;
      for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        const int a = at[static_cast<std::size_t>(i)];
        const int b = at[static_cast<std::size_t>(j)];
        // Dart at corner i towards j, and its partner at corner j towards i.
        g.link_alpha(dart(h, face_dart(f, i, j)), dart(h2, face_dart(f2, a, b)), 3);
        g.link_alpha(dart(h, face_dart(f, j, i)), dart(h2, face_dart(f2, b, a)), 3);
      }
    }
  return m;
}

Quad_soup Hex_mesh::boundary() const {
  Quad_soup soup;
  soup.vertex_count = vertex_count_;
  soup.points = points_;
  for (std::size_t h = 0; h < hexes_.size(); ++h)
    for (int f = 0; f < 6; ++f)
      if (map_.is_free(dart(h, 8 * f), 3)) soup.quads.push_back(face(h, f));
  return soup;
}

}  // namespace hexcomb
