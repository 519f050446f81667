#include "hexcomb/surface/quad_surface.hpp"

#include "hexcomb/kernel/handle_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <unordered_map>

namespace hexcomb {

const char* to_string(Surface_rule rule) {
  switch (rule) {
    case Surface_rule::parse: return "parse error";
    case Surface_rule::not_a_quad: return "not a quad";
    case Surface_rule::index_out_of_range: return "index out of range";
    case Surface_rule::repeated_vertex: return "repeated vertex in a quad";
    case Surface_rule::duplicated_quad: return "duplicated quad";
    case Surface_rule::unused_vertex: return "unused vertex";
    case Surface_rule::non_manifold_edge: return "non-manifold edge";
    case Surface_rule::open_boundary: return "open boundary";
    case Surface_rule::non_orientable: return "non-orientable";
    case Surface_rule::inconsistent_orientation: return "inconsistent orientation";
    case Surface_rule::non_manifold_vertex: return "non-manifold vertex";
    case Surface_rule::several_components: return "several components";
    case Surface_rule::empty: return "empty";
    case Surface_rule::not_a_sphere: return "not a sphere";
    case Surface_rule::odd: return "odd";
    case Surface_rule::not_three_connected: return "not 3-connected";
  }
  return "unknown";
}

std::string Surface_problem::message() const {
  std::string m = where.empty() ? std::string() : where + ": ";
  m += to_string(rule);
  // A parenthesized detail qualifies the rule: "not a sphere (genus 1): ...".
  if (!detail.empty()) m += (detail[0] == '(' ? " " : ": ") + detail;
  return m;
}

std::string Quad_soup::where(Quad_index q) const {
  const std::string file = source.empty() ? std::string("<input>") : source;
  if (quad_line.contains(q) && quad_line[q] > 0) return fmt::format("{}:{}", file, quad_line[q]);
  return file;
}

Quad_soup compacted(const Quad_soup& soup) {
  Vertex_map<Vertex_id> id(soup.vertex_count, no_vertex);
  Quad_soup out;
  out.name = soup.name;
  out.source = soup.source;
  out.quad_line = soup.quad_line;
  out.quads.reserve(soup.quads.size());
  for (Quad q : soup.quads) {
    for (Vertex_id& v : q) {
      if (id[v] == no_vertex) {
        id[v] = vertex_at(out.vertex_count++);
        out.vertex_labels.push_back(soup.label(v));
        if (soup.has_points()) out.points.push_back(soup.points[v]);
      }
      v = id[v];
    }
    out.quads.push_back(q);
  }
  return out;
}

namespace {

[[noreturn]] void fail(const Quad_soup& soup, Surface_rule rule, Quad_index quad, std::string detail) {
  throw Surface_error(Surface_problem{rule, std::move(detail), soup.where(quad)});
}

// One side of one quad, keyed by its undirected edge.
struct Side {
  std::uint64_t key;
  Quad_index quad;
  std::uint8_t side;
};

// A quad's cyclic vertex sequence rotated to start at its smallest id, for
// detecting the same quad listed twice in the same orientation.
std::array<Vertex_id, 4> rotated(const Quad& q) {
  const auto m = static_cast<std::size_t>(std::min_element(q.begin(), q.end()) - q.begin());
  return {q[m], q[(m + 1) % 4], q[(m + 2) % 4], q[(m + 3) % 4]};
}

}  // namespace

Quad_surface Quad_surface::from_quads(Quad_map<Quad> quads, std::string name) {
  Quad_soup soup;
  soup.name = std::move(name);
  std::size_t top = 0;
  for (const Quad& q : quads)
    for (Vertex_id v : q) top = std::max<std::size_t>(top, v.index() + 1);
  soup.vertex_count = top;
  soup.quads = std::move(quads);
  return from_soup(soup);
}

Quad_surface Quad_surface::from_soup(const Quad_soup& soup) {
  const std::size_t nq = soup.quads.size();
  const std::size_t nv = soup.vertex_count;
  constexpr Quad_index nowhere = no_quad;
  if (nq == 0) fail(soup, Surface_rule::empty, nowhere, "no quads");
  if (nq > (std::size_t{1} << 28)) fail(soup, Surface_rule::parse, nowhere, "more than 2^28 quads");
  // Checked before the per-vertex tables are sized, so that an announced
  // count from a file header cannot request an unbounded allocation.
  if (nv > 4 * nq)
    fail(soup, Surface_rule::unused_vertex, nowhere,
         fmt::format("{} vertices announced, but {} quads use at most {}", nv, nq, 4 * nq));

  // Per-quad rules.
  Vertex_map<std::uint32_t> uses(nv, 0);
  for (Quad_index q : soup.quads.keys()) {
    const Quad& quad = soup.quads[q];
    for (Vertex_id v : quad)
      if (v.index() >= nv)
        fail(soup, Surface_rule::index_out_of_range, q,
             fmt::format("quad {} uses vertex {}, but there are {} vertices", q, soup.label(v), nv));
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (quad[i] == quad[j])
          fail(soup, Surface_rule::repeated_vertex, q,
               fmt::format("quad {} ({} {} {} {}) uses vertex {} twice", q, soup.label(quad[0]), soup.label(quad[1]),
                           soup.label(quad[2]), soup.label(quad[3]), soup.label(quad[i])));
    for (Vertex_id v : quad) ++uses[v];
  }
  for (Vertex_id v : hexcomb::vertices(nv))
    if (uses[v] == 0)
      fail(soup, Surface_rule::unused_vertex, nowhere, fmt::format("vertex {} is in no quad", soup.label(v)));

  // The same quad twice, in the same orientation.
  {
    std::vector<std::pair<std::array<Vertex_id, 4>, Quad_index>> keys;
    keys.reserve(nq);
    for (Quad_index q : soup.quads.keys()) keys.emplace_back(rotated(soup.quads[q]), q);
    std::sort(keys.begin(), keys.end());
    for (std::size_t k = 1; k < nq; ++k)
      if (keys[k].first == keys[k - 1].first)
        fail(soup, Surface_rule::duplicated_quad, keys[k].second,
             fmt::format("quad {} repeats quad {}", keys[k].second, keys[k - 1].second));
  }

  // Pair up the sides by undirected edge.
  std::vector<Side> sides;
  sides.reserve(4 * nq);
  for (Quad_index q : soup.quads.keys())
    for (int i = 0; i < 4; ++i)
      sides.push_back({undirected_key(soup.quads[q][i], soup.quads[q][(i + 1) % 4]), q, static_cast<std::uint8_t>(i)});
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
    return a.key != b.key ? a.key < b.key : a.quad < b.quad;
  });

  Quad_surface s;
  s.name_ = soup.name;
  s.quads_ = soup.quads;
  s.points_ = soup.points;
  s.labels_ = soup.vertex_labels;
  s.vertex_count_ = nv;
  s.map_.create_darts(8 * nq);
  for (Quad_index q : soup.quads.keys())
    for (int i = 0; i < 4; ++i) {
      s.map_.link_alpha(dart(q, 2 * i), dart(q, 2 * i + 1), 0);
      s.map_.link_alpha(dart(q, 2 * i + 1), dart(q, (2 * i + 2) % 8), 1);
    }

  auto edge_text = [&](std::uint64_t key) {
    return fmt::format("({},{})", soup.label(vertex_at(key >> 32)), soup.label(vertex_at(key & 0xffffffffu)));
  };
  // Edges in three or more quads are reported before open edges: a stray quad
  // glued onto a closed surface is a non-manifold edge, not a hole.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) in sides
  for (std::size_t k = 0; k < sides.size();) {
    std::size_t e = k;
    while (e < sides.size() && sides[e].key == sides[k].key) ++e;
    groups.emplace_back(k, e);
    k = e;
  }
  for (auto [k, e] : groups)
    if (e - k > 2) {
      std::string list;
      for (std::size_t t = k; t < e; ++t) list += fmt::format("{}{}", t == k ? "" : ", ", sides[t].quad);
      fail(soup, Surface_rule::non_manifold_edge, sides[k + 2].quad,
           fmt::format("edge {} is in {} quads ({})", edge_text(sides[k].key), e - k, list));
    }
  for (auto [k, e] : groups)
    if (e - k == 1)
      fail(soup, Surface_rule::open_boundary, sides[k].quad,
           fmt::format("edge {} of quad {} is in no other quad", edge_text(sides[k].key), sides[k].quad));

  // Glue the two sides of every edge at matching vertices.
  bool consistent = true;
  std::uint64_t inconsistent_edge = 0;
  Quad_index inconsistent_q1{}, inconsistent_q2{};
  for (auto [k, e] : groups) {
    const Side& a = sides[k];
    const Side& b = sides[k + 1];
    const Vertex_id a_from = soup.quads[a.quad][a.side];
    const Vertex_id b_from = soup.quads[b.quad][b.side];
    const Dart a0 = dart(a.quad, 2 * a.side), a1 = dart(a.quad, 2 * a.side + 1);
    const Dart b0 = dart(b.quad, 2 * b.side), b1 = dart(b.quad, 2 * b.side + 1);
    if (a_from == b_from) {
      s.map_.link_alpha(a0, b0, 2);
      s.map_.link_alpha(a1, b1, 2);
      if (consistent) {
        consistent = false;
        inconsistent_edge = a.key;
        inconsistent_q1 = a.quad;
        inconsistent_q2 = b.quad;
      }
    } else {
      s.map_.link_alpha(a0, b1, 2);
      s.map_.link_alpha(a1, b0, 2);
    }
  }

  // Vertex manifoldness: each vertex id must be exactly one <alpha_1, alpha_2> orbit.
  s.vertex_dart_.assign(nv, null_dart);
  {
    Vertex_map<std::uint32_t> fans(nv, 0);
    for (Dart d : s.map_.one_dart_per_cell(0)) {
      const Vertex_id v = s.vertex(d);
      ++fans[v];
      s.vertex_dart_[v] = d;
    }
    for (Vertex_id v : hexcomb::vertices(nv))
      if (fans[v] > 1)
        fail(soup, Surface_rule::non_manifold_vertex, nowhere,
             fmt::format("the quads around vertex {} form {} separate fans (pinched vertex)", soup.label(v), fans[v]));
    s.degree_ = uses;
  }

  if (!s.map_.is_orientable())
    fail(soup, Surface_rule::non_orientable, nowhere, "the surface contains a Moebius band");
  if (!consistent)
    fail(soup, Surface_rule::inconsistent_orientation, inconsistent_q2,
         fmt::format("quads {} and {} both run along edge {} in the same direction", inconsistent_q1,
                     inconsistent_q2, edge_text(inconsistent_edge)));
  const std::size_t components = s.map_.number_of_connected_components();
  if (components > 1)
    fail(soup, Surface_rule::several_components, nowhere,
         fmt::format("{} connected components", components));
  return s;
}

std::vector<Quad_index> Quad_surface::quads_around(Vertex_id v) const {
  std::vector<Quad_index> out;
  const Dart start = vertex_dart_[v];
  Dart d = start;
  do {
    out.push_back(quad_of(d));
    d = map_.alpha(d, 1, 2);
  } while (d != start && out.size() <= 8 * quads_.size());
  return out;
}

Dart_map<std::uint32_t> Quad_surface::edge_labels() const { return map_.orbit_labels(cell_alphas<2>(1)).first; }

namespace {

// The first pair of quads sharing a pair of opposite corners, if any.
struct Shared_diagonal {
  Quad_index q1, q2;
  Vertex_id u, w;
};

std::optional<Shared_diagonal> find_shared_diagonal(const Quad_surface& s) {
  std::unordered_map<std::uint64_t, Quad_index> owner;
  owner.reserve(4 * s.quad_count());
  for (Quad_index q : s.quad_indices()) {
    const Quad& quad = s.quads()[q];
    for (int i = 0; i < 2; ++i) {
      const auto key = undirected_key(quad[i], quad[i + 2]);
      auto [it, fresh] = owner.emplace(key, q);
      if (!fresh) return Shared_diagonal{it->second, q, std::min(quad[i], quad[i + 2]), std::max(quad[i], quad[i + 2])};
    }
  }
  return std::nullopt;
}

}  // namespace

bool is_three_connected(const Quad_surface& s) {
  return !find_shared_diagonal(s).has_value();
}

std::vector<Surface_problem> hexability_problems(const Quad_surface& s) {
  std::vector<Surface_problem> out;
  const bool sphere = s.euler_characteristic() == 2;
  if (!sphere)
    out.push_back({Surface_rule::not_a_sphere,
                   fmt::format("(genus {}): Euler characteristic {}, so it does not bound a ball", s.genus(),
                               s.euler_characteristic()),
                   {}});
  if (s.quad_count() % 2 == 1)
    out.push_back({Surface_rule::odd,
                   fmt::format("{} quads; every hex pairs its faces, so an odd count admits no hex mesh",
                               s.quad_count()),
                   {}});
  if (sphere) {
    const auto& deg = s.degrees();
    const auto low = std::find_if(s.vertices().begin(), s.vertices().end(), [&](Vertex_id v) { return deg[v] < 3; });
    if (low != s.vertices().end()) {
      out.push_back(
          {Surface_rule::not_three_connected, fmt::format("vertex {} has degree {}", s.label(*low), deg[*low]), {}});
    } else if (auto sd = find_shared_diagonal(s)) {
      out.push_back({Surface_rule::not_three_connected,
                     fmt::format("quads {} and {} share opposite corners {} and {} (a 2-vertex cut)", sd->q1, sd->q2,
                                 s.label(sd->u), s.label(sd->w)),
                     {}});
    }
  }
  return out;
}

}  // namespace hexcomb
