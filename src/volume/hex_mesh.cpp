#include "hexcomb/volume/hex_mesh.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "tuple_index.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace hexcomb {

struct Hex_mesh::Map_cache {
  std::once_flag built;
  Gmap<3> map;
};

namespace {

namespace ref = reference_hex;
using Face_use = Hex_mesh::Face_use;

// The dart of face (h, f) at face corner i on the side towards face corner
// j = i +- 1: dart 2i when j = i + 1, dart 2(i - 1) + 1 when j = i - 1.
int face_dart(int f, int i, int j) { return 8 * f + ((j == (i + 1) % 4) ? 2 * i : 2 * ((i + 3) % 4) + 1); }

Quad quad_of_use(const Hex_map<Hex>& hexes, Face_use u) {
  const Hex& hex = hexes[Hex_mesh::hex_of_use(u)];
  const auto& c = ref::faces[static_cast<std::size_t>(Hex_mesh::face_of_use(u))];
  return {hex[c[0]], hex[c[1]], hex[c[2]], hex[c[3]]};
}

// A face as the sort key among the faces of its smallest vertex: the other
// three vertices, increasing, and which of the three 4-cycles on its four
// vertices it is (named by the vertex opposite the smallest), so that
// gluing reads no hex.
struct Face_key {
  std::array<Vertex_id, 3> rest;
  std::uint32_t use_and_cycle;  // use in the low 30 bits (6 * hexes < 2^29), cycle 1..3 above

  static constexpr std::uint32_t use_bits = 30;
  Face_use use() const { return use_and_cycle & ((1u << use_bits) - 1); }
  std::uint32_t cycle() const { return use_and_cycle >> use_bits; }
  bool operator<(const Face_key& o) const {
    if (rest[0] != o.rest[0]) return rest[0] < o.rest[0];
    if (rest[1] != o.rest[1]) return rest[1] < o.rest[1];
    if (rest[2] != o.rest[2]) return rest[2] < o.rest[2];
    return use() < o.use();
  }
  bool same_vertices(const Face_key& o) const {
    return rest[0] == o.rest[0] && rest[1] == o.rest[1] && rest[2] == o.rest[2];
  }
};

// The key of a face, and its smallest vertex (the bucket).
std::pair<Vertex_id, Face_key> face_key(const Quad& q, Face_use u) {
  const Quad k = detail::sorted(q);
  const auto smallest = std::find(q.begin(), q.end(), k[0]) - q.begin();
  const Vertex_id opposite = q[static_cast<std::size_t>((smallest + 2) % 4)];
  const std::uint32_t cycle = opposite == k[1] ? 1 : opposite == k[2] ? 2 : 3;
  return {k[0], Face_key{{k[1], k[2], k[3]}, u | cycle << Face_key::use_bits}};
}

}  // namespace

Vertex_id Hex_mesh::vertex(Dart d) const {
  return hexes_[hex_of(d)][static_cast<std::size_t>(ref::corner_of(local_dart(d)))];
}

Quad Hex_mesh::face(Hex_index h, int f) const { return quad_of_use(hexes_, face_use(h, f)); }

void Hex_mesh::set_points(Vertex_map<Point> points) {
  if (!points.empty() && points.size() != vertex_count_)
    throw std::invalid_argument(fmt::format("Hex_mesh: {} points for {} vertices", points.size(), vertex_count_));
  points_ = std::move(points);
}

std::size_t Hex_mesh::memory_bytes() const {
  return hexes_.size() * sizeof(Hex) + (glued_.size() + clash_start_.size() + clash_faces_.size()) * sizeof(Face_use);
}

Hex_mesh Hex_mesh::from_hexes(std::vector<Hex> hexes, std::size_t vertex_count, Vertex_map<Point> points) {
  if (hexes.size() > (null_dart.index() - 1) / ref::darts)
    throw std::invalid_argument("Hex_mesh: too many hexes for 32-bit darts");
  Hex_mesh m;
  m.hexes_ = Hex_map<Hex>(std::move(hexes));
  for (Hex_index h : m.hex_indices())
    for (Vertex_id v : m.hexes_[h])
      if (v.index() >= vertex_count)
        throw std::invalid_argument(
            fmt::format("Hex_mesh: hex {} uses vertex {}, but there are {} vertices", h, v, vertex_count));
  m.vertex_count_ = vertex_count;
  m.set_points(std::move(points));
  m.map_ = std::make_shared<Map_cache>();

  // The faces bucketed by their smallest vertex (a counting sort), then each
  // bucket sorted by the other three: linear in the faces for bounded
  // vertex degrees, and a few flat arrays.  Degenerate faces (a repeated
  // vertex) take no part.
  const Hex_map<Hex>& hx = m.hexes_;
  const std::size_t uses = ref::faces.size() * hx.size();
  auto degenerate = [](const Quad& k) { return k[0] == k[1] || k[1] == k[2] || k[2] == k[3]; };
  std::vector<std::uint32_t> start(vertex_count + 1, 0);
  for (Face_use u = 0; u < uses; ++u)
    if (const Quad k = detail::sorted(quad_of_use(hx, u)); !degenerate(k)) ++start[k[0].index() + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Face_key> keys(start[vertex_count]);
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (Face_use u = 0; u < uses; ++u) {
      const Quad q = quad_of_use(hx, u);
      if (degenerate(detail::sorted(q))) continue;
      const auto [bucket, key] = face_key(q, u);
      keys[next[bucket.index()]++] = key;
    }
  }

  m.glued_.assign(uses, no_face);
  m.clash_start_.push_back(0);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto bucket = keys.begin() + start[v], end = keys.begin() + start[v + 1];
    if (end - bucket < 2) continue;
    std::sort(bucket, end);
    for (auto i = bucket; i != end;) {
      auto j = i + 1;
      while (j != end && j->same_vertices(*i)) ++j;
      if (j - i >= 2) {
        // The first face is glued to the first later one with its 4-cycle
        // (not a twisted copy of its vertices).
        const Face_use first = i->use();
        for (auto k = i + 1; k != j && m.glued_[first] == no_face; ++k)
          if (k->cycle() == i->cycle()) {
            m.glued_[first] = k->use();
            m.glued_[k->use()] = first;
          }
        if (j - i > 2 || m.glued_[first] == no_face) {
          for (auto k = i; k != j; ++k) m.clash_faces_.push_back(k->use());
          m.clash_start_.push_back(static_cast<std::uint32_t>(m.clash_faces_.size()));
        }
      }
      i = j;
    }
  }
  if (m.clash_faces_.empty()) m.clash_start_.clear();
  m.clash_start_.shrink_to_fit();
  return m;
}

const Gmap<3>& Hex_mesh::map() const {
  std::call_once(map_->built, [this] {
    Gmap<3>& g = map_->map;
    g.create_darts(ref::darts * hexes_.size());
    for (Hex_index h : hex_indices())
      for (int k = 0; k < ref::darts; ++k)
        for (int i = 0; i < 3; ++i) {
          const int l = ref::local_alpha[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
          if (k < l) g.link_alpha(dart(h, k), dart(h, l), i);
        }
    // alpha_3 of each glued pair, corner to corner by vertex id.
    for (Face_use u = 0; u < glued_.size(); ++u) {
      const Face_use w = glued_[u];
      if (w == no_face || w < u) continue;
      const Hex_index h = hex_of_use(u), h2 = hex_of_use(w);
      const int f = face_of_use(u), f2 = face_of_use(w);
      const Quad q = face(h, f), q2 = face(h2, f2);
      std::array<int, 4> at{};  // position in q2 of each corner of q
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (q2[static_cast<std::size_t>(j)] == q[static_cast<std::size_t>(i)]) at[static_cast<std::size_t>(i)] = j;
      for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        const int a = at[static_cast<std::size_t>(i)];
        const int b = at[static_cast<std::size_t>(j)];
        // Dart at corner i towards j, and its partner at corner j towards i.
        g.link_alpha(dart(h, face_dart(f, i, j)), dart(h2, face_dart(f2, a, b)), 3);
        g.link_alpha(dart(h, face_dart(f, j, i)), dart(h2, face_dart(f2, b, a)), 3);
      }
    }
  });
  return map_->map;
}

Quad_soup Hex_mesh::boundary() const {
  Quad_soup soup;
  soup.vertex_count = vertex_count_;
  soup.points = points_;
  for (Hex_index h : hex_indices())
    for (int f = 0; f < 6; ++f)
      if (is_boundary_face(h, f)) soup.quads.push_back(face(h, f));
  return soup;
}

}  // namespace hexcomb
