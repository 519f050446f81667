#include "hexcomb/volume/hex_complex.hpp"

#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "orbit_labels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

namespace hexcomb {

namespace {

namespace ref = reference_hex;

constexpr Alpha_set alphas(std::initializer_list<int> is) {
  Alpha_set s = 0;
  for (int i : is) s = static_cast<Alpha_set>(s | (1u << i));
  return s;
}

}  // namespace

Dart Hex_complex::opposite(Dart d) { return dart(Hex_mesh::hex_of(d), ref::opposite(Hex_mesh::local_dart(d))); }

Hex_index Hex_complex::add_hex() {
  const Hex_index h = hex_at(hex_count());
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
  for (Dart d : map_.darts())
    if (map_.is_free(d, 3)) out.of_dart.push_back(d);
  out.map.create_darts(out.of_dart.size());
  Dart_map<Dart> index(map_.number_of_darts(), null_dart);
  for (Dart k : out.map.darts()) index[out.of_dart[k]] = k;
  for (Dart k : out.map.darts()) {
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
  out.dart.assign(count, null_dart);
  out.on_boundary.assign(count, false);
  for (Dart d : g.darts()) {
    auto& first = out.dart[out.of_dart[d]];
    if (first == null_dart) first = d;
    if (g.is_free(d, 3)) out.on_boundary[out.of_dart[d]] = true;
  }
  return out;
}

}  // namespace

Hex_complex::Cells Hex_complex::faces() const { return cells(map_, cell_alphas<3>(2)); }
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
  auto per_vertex = [&, &vertex = vertex, vertices = vertices](Alpha_set s) {
    const Dart_map<std::uint32_t> inner = map_.orbit_labels(s).first;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(inner.size());
    for (Dart d : map_.darts()) pairs.emplace_back(vertex[d], inner[d]);
    return detail::count_distinct(std::move(pairs), vertices);
  };
  const auto vl = per_vertex(alphas({2, 3})), el = per_vertex(alphas({1, 3})), fl = per_vertex(alphas({1, 2}));
  std::vector<bool> on_boundary(vertices, false);
  for (Dart d : map_.darts())
    if (map_.is_free(d, 3)) on_boundary[vertex[d]] = true;
  for (std::size_t v = 0; v < vertices; ++v) {
    const long chi = static_cast<long>(vl[v]) - static_cast<long>(el[v]) + static_cast<long>(fl[v]);
    if (chi != (on_boundary[v] ? 1 : 2))
      return fmt::format("vertex {} ({}) has a link of Euler characteristic {} ({} corners), not a {}", v,
                         on_boundary[v] ? "boundary" : "interior", chi, fl[v], on_boundary[v] ? "disk" : "sphere");
  }
  return std::nullopt;
}

std::optional<Hex_mesh> Hex_complex::to_hex_mesh(Mesh_problem* problem) const {
  auto fail = [&](Hex_index hex, Hex_index across, const char* why) -> std::optional<Hex_mesh> {
    if (problem) *problem = {hex, across, why};
    return std::nullopt;
  };
  // A mesh's hexes are oriented alike; a complex may hold mirror images.
  const auto colour = map_.orientation();
  if (!colour) return fail(Hex_index(0), Hex_index(0), "the complex is not orientable");
  const auto [vertex, vertices] = map_.orbit_labels(cell_alphas<3>(0));
  Hex_map<Hex> hexes(hex_count());
  Hex_map<bool> flip(hex_count(), false);
  for (Hex_index h : hex_indices()) {
    flip[h] = (*colour)[dart(h, 0)] != (*colour)[dart(Hex_index(0), 0)];
    for (int k = 0; k < ref::darts; ++k)
      hexes[h][static_cast<std::size_t>(ref::corner_of(k))] = Vertex_id(vertex[dart(h, k)]);
    if (flip[h]) hexes[h] = inverted(hexes[h]);
    Hex s = hexes[h];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) return fail(h, h, "two corners are one vertex");
  }
  // The mesh's dart for each of the complex's darts.
  auto in_mesh = [&](Dart d) {
    const Hex_index h = Hex_mesh::hex_of(d);
    const int k = Hex_mesh::local_dart(d);
    return dart(h, flip[h] ? ref::mirrored(k) : k);
  };
  Hex_mesh mesh = Hex_mesh::from_hexes(std::move(hexes).values(), vertices);
  for (Dart d : map_.darts())
    if (mesh.map().alpha(in_mesh(d), 3) != in_mesh(map_.alpha(d, 3)))
      return fail(Hex_mesh::hex_of(d), Hex_mesh::hex_of(map_.alpha(d, 3)), "a face is glued otherwise than its vertices say");
  return mesh;
}

std::optional<Dart> Hex_complex::face_glued_to_own_hex() const {
  for (Hex_index h : hex_indices())
    for (int f = 0; f < 6; ++f) {  // one dart per hex face
      const Dart d = dart(h, 8 * f);
      if (map_.alpha(d, 3) != d && Hex_mesh::hex_of(map_.alpha(d, 3)) == h) return d;
    }
  return std::nullopt;
}

std::optional<Hex_mesh> Hex_complex::to_hex_mesh_bounded_by(const Quad_surface& surface,
                                                             std::optional<Anchor> anchor) const {
  const std::optional<Hex_mesh> mesh = to_hex_mesh();
  if (!mesh) return std::nullopt;
  const Boundary b = boundary();
  const std::size_t n = b.map.number_of_darts();
  if (n != surface.map().number_of_darts() || n == 0) return std::nullopt;
  // The isomorphism: boundary dart 0 onto each surface dart in turn, until
  // one works (and, with an anchor, lands the anchor where asked).
  std::optional<Dart> anchored;
  if (anchor) {
    for (Dart k : b.map.darts())
      if (b.of_dart[k] == anchor->complex_dart) {
        anchored = k;
        break;
      }
    if (!anchored) return std::nullopt;
  }
  std::optional<Dart_map<Dart>> iso;
  for (Dart s : b.map.darts()) {
    iso = detail::isomorphism_from(b.map, surface.map(), s);
    if (iso && anchored && (*iso)[*anchored] != anchor->surface_dart) iso.reset();
    if (iso) break;
  }
  if (!iso) return std::nullopt;
  // Mesh vertex ids are the complex's vertex orbits (to_hex_mesh()).
  const Dart_map<std::uint32_t> vertex = map_.orbit_labels(cell_alphas<3>(0)).first;
  Vertex_map<Vertex_id> id(mesh->vertex_count(), no_vertex);
  for (Dart k : b.map.darts()) {
    Vertex_id& v = id[Vertex_id(vertex[b.of_dart[k]])];
    const Vertex_id want = surface.vertex((*iso)[k]);
    if (v != no_vertex && v != want) return std::nullopt;
    v = want;
  }
  auto next = static_cast<std::uint32_t>(surface.vertex_count());
  for (Vertex_id& v : id)
    if (v == no_vertex) v = vertex_at(next++);
  // The isomorphism may mirror: then the mesh's outward boundary runs
  // against the surface.
  const Quad_soup faces = mesh->boundary();
  if (faces.quads.empty()) return std::nullopt;
  Quad f = faces.quads[Quad_index(0)];
  for (Vertex_id& v : f) v = id[v];
  bool mirrored = false;
  for (const Quad& q : surface.quads()) {
    const auto at = static_cast<std::size_t>(std::find(q.begin(), q.end(), f[0]) - q.begin());
    if (at == 4 || !std::is_permutation(q.begin(), q.end(), f.begin())) continue;
    mirrored = q[(at + 1) % 4] != f[1];
    break;
  }
  std::vector<Hex> hexes = mesh->hexes().values();
  for (Hex& h : hexes) {
    for (Vertex_id& v : h) v = id[v];
    if (mirrored) h = inverted(h);
  }
  return Hex_mesh::from_hexes(std::move(hexes), next);
}

bool isomorphic(const Hex_complex& a, const Hex_complex& b) { return isomorphism(a.map(), b.map()).has_value(); }

}  // namespace hexcomb
