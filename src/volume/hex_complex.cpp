#include "hexcomb/volume/hex_complex.hpp"

#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/volume/reference_hex.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>
#include <variant>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

constexpr Alpha_set alphas(std::initializer_list<int> is) {
  Alpha_set s = 0;
  for (int i : is) s = static_cast<Alpha_set>(s | (1u << i));
  return s;
}

// Distinct labels of `inner` per label of `outer`.
std::vector<long> distinct_per(const std::vector<std::uint32_t>& outer, std::size_t outer_count,
                               const std::vector<std::uint32_t>& inner) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  pairs.reserve(outer.size());
  for (std::size_t d = 0; d < outer.size(); ++d) pairs.emplace_back(outer[d], inner[d]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<long> n(outer_count, 0);
  for (const auto& p : pairs) ++n[p.first];
  return n;
}

}  // namespace

std::size_t Hex_complex::add_hex() {
  const std::size_t h = hex_count();
  map_.create_darts(ref::darts);
  for (int k = 0; k < ref::darts; ++k)
    for (int i = 0; i < 3; ++i) {
      const int l = ref::local_alpha[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      if (k < l) map_.link_alpha(dart(h, k), dart(h, l), i);
    }
  return h;
}

bool Hex_complex::glue(Dart a, Dart b) {
  if (!map_.is_sewable(a, b, 3)) return false;
  map_.sew(a, b, 3);
  return true;
}

Hex_complex::Boundary Hex_complex::boundary() const {
  Boundary out;
  const std::size_t n = map_.number_of_darts();
  std::vector<Dart> index(n, static_cast<Dart>(-1));
  for (Dart d = 0; d < n; ++d)
    if (map_.is_free(d, 3)) {
      index[d] = static_cast<Dart>(out.of_dart.size());
      out.of_dart.push_back(d);
    }
  out.map.create_darts(out.of_dart.size());
  for (Dart k = 0; k < out.of_dart.size(); ++k) {
    const Dart d = out.of_dart[k];
    Dart e = map_.alpha(d, 2);
    while (!map_.is_free(e, 3)) e = map_.alpha(e, 3, 2);
    const Dart links[3] = {map_.alpha(d, 0), map_.alpha(d, 1), e};
    for (int i = 0; i < 3; ++i)
      if (k < index[links[i]]) out.map.link_alpha(k, index[links[i]], i);
  }
  return out;
}

namespace {

Hex_complex::Cells cells(const Gmap<3>& g, Alpha_set s) {
  Hex_complex::Cells out;
  std::size_t count = 0;
  std::tie(out.of_dart, count) = g.orbit_labels(s);
  out.dart.assign(count, static_cast<Dart>(-1));
  out.on_boundary.assign(count, false);
  for (Dart d = 0; d < g.number_of_darts(); ++d) {
    auto& first = out.dart[out.of_dart[d]];
    if (first == static_cast<Dart>(-1)) first = d;
    if (g.is_free(d, 3)) out.on_boundary[out.of_dart[d]] = true;
  }
  return out;
}

}  // namespace

Hex_complex::Cells Hex_complex::faces() const { return cells(map_, alphas({0, 1, 3})); }
Hex_complex::Cells Hex_complex::edges() const { return cells(map_, cell_alphas<3>(1)); }

long Hex_complex::euler_characteristic() const {
  return static_cast<long>(map_.number_of_cells(0)) - static_cast<long>(map_.number_of_cells(1)) +
         static_cast<long>(map_.number_of_cells(2)) - static_cast<long>(map_.number_of_cells(3));
}

std::optional<std::string> Hex_complex::manifold_problem() const {
  // The link of a vertex is the surface of its hex corners (triangles,
  // <a1, a2>), glued along face corners (<a1, a3>), with one vertex per
  // incident edge end (<a2, a3>).
  const auto [vertex, vertices] = map_.orbit_labels(cell_alphas<3>(0));
  const auto vl = distinct_per(vertex, vertices, map_.orbit_labels(alphas({2, 3})).first);
  const auto el = distinct_per(vertex, vertices, map_.orbit_labels(alphas({1, 3})).first);
  const auto fl = distinct_per(vertex, vertices, map_.orbit_labels(alphas({1, 2})).first);
  std::vector<bool> on_boundary(vertices, false);
  for (Dart d = 0; d < map_.number_of_darts(); ++d)
    if (map_.is_free(d, 3)) on_boundary[vertex[d]] = true;
  for (std::size_t v = 0; v < vertices; ++v) {
    const long chi = vl[v] - el[v] + fl[v];
    if (chi != (on_boundary[v] ? 1 : 2))
      return fmt::format("vertex {} ({}) has a link of Euler characteristic {} ({} corners), not a {}", v,
                         on_boundary[v] ? "boundary" : "interior", chi, fl[v], on_boundary[v] ? "disk" : "sphere");
  }
  return std::nullopt;
}

namespace {

// The mesh a complex stands for, or the first hex that keeps it from one.
std::variant<Hex_mesh, Hex_complex::Mesh_problem> as_mesh(const Hex_complex& c) {
  const Gmap<3>& g = c.map();
  // A mesh's hexes are oriented alike; a complex may hold mirror images.
  const auto colour = g.orientation();
  if (!colour) return Hex_complex::Mesh_problem{0, 0, "the complex is not orientable"};
  const auto [vertex, vertices] = g.orbit_labels(cell_alphas<3>(0));
  std::vector<Hex> hexes(c.hex_count());
  std::vector<bool> flip(c.hex_count(), false);
  for (std::size_t h = 0; h < hexes.size(); ++h) {
    flip[h] = (*colour)[Hex_complex::dart(h, 0)] != (*colour)[0];
    for (int k = 0; k < ref::darts; ++k)
      hexes[h][static_cast<std::size_t>(ref::corner_of(k))] = vertex[Hex_complex::dart(h, k)];
    if (flip[h]) hexes[h] = inverted(hexes[h]);
    Hex s = hexes[h];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) return Hex_complex::Mesh_problem{h, h, "two corners are one vertex"};
  }
  // The mesh's dart for each of the complex's darts.
  auto in_mesh = [&](Dart d) {
    const std::size_t h = Hex_mesh::hex_of(d);
    const int k = Hex_mesh::local_dart(d);
    return Hex_complex::dart(h, flip[h] ? ref::mirrored(k) : k);
  };
  Hex_mesh mesh = Hex_mesh::from_hexes(std::move(hexes), vertices);
  for (Dart d = 0; d < g.number_of_darts(); ++d)
    if (mesh.map().alpha(in_mesh(d), 3) != in_mesh(g.alpha(d, 3)))
      return Hex_complex::Mesh_problem{Hex_mesh::hex_of(d), Hex_mesh::hex_of(g.alpha(d, 3)),
                                       "a face is glued otherwise than its vertices say"};
  return mesh;
}

}  // namespace

std::optional<Hex_mesh> Hex_complex::to_hex_mesh() const {
  auto m = as_mesh(*this);
  if (auto* mesh = std::get_if<Hex_mesh>(&m)) return std::move(*mesh);
  return std::nullopt;
}

std::optional<Hex_complex::Mesh_problem> Hex_complex::mesh_problem() const {
  auto m = as_mesh(*this);
  if (auto* p = std::get_if<Mesh_problem>(&m)) return *p;
  return std::nullopt;
}

bool isomorphic(const Hex_complex& a, const Hex_complex& b) { return isomorphism(a.map(), b.map()).has_value(); }

}  // namespace hexcomb
