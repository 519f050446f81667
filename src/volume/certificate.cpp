#include "hexcomb/volume/certificate.hpp"

#include "hex_incidence.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "tuple_index.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bit>
#include <numeric>

namespace hexcomb {

const char* to_string(Hex_rule rule) {
  switch (rule) {
    case Hex_rule::hex_structure: return "hex structure";
    case Hex_rule::intersection: return "intersection";
    case Hex_rule::face_multiplicity: return "face multiplicity";
    case Hex_rule::boundary_mismatch: return "boundary mismatch";
    case Hex_rule::edge_link: return "edge link";
    case Hex_rule::vertex_link: return "vertex link";
    case Hex_rule::euler: return "euler";
    case Hex_rule::orientation: return "orientation";
  }
  return "unknown";
}

namespace {

namespace ref = reference_hex;
using detail::Hex_incidence;

// Union-find over a few local indices.
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }
  std::size_t count() {
    std::size_t c = 0;
    for (std::uint32_t x = 0; x < parent_.size(); ++x) c += find(x) == x;
    return c;
  }
  void reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0u);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

class Checker {
 public:
  Checker(const Hex_mesh& mesh, const Quad_soup* boundary, std::size_t cap)
      : mesh_(mesh), hexes_(mesh.hexes()), boundary_(boundary), cap_(cap), cx_(hexes_, mesh.vertex_count()) {}

  Certificate run() {
    hex_structure();
    faces();
    if (boundary_) boundary_match();
    intersections();
    edge_links();
    vertex_links();
    euler();
    return std::move(cert_);
  }

 private:
  void report(Hex_rule rule, std::vector<std::size_t> hexes, std::vector<Vertex_id> vertices, std::string detail) {
    ++cert_.violation_count;
    if (cert_.violations.size() < cap_)
      cert_.violations.push_back({rule, std::move(hexes), std::move(vertices), std::move(detail)});
  }

  void hex_structure() {
    for (std::size_t h = 0; h < hexes_.size(); ++h) {
      if (cx_.proper[h]) continue;
      Hex s = detail::sorted(hexes_[h]);
      std::vector<Vertex_id> repeated;
      for (std::size_t i = 1; i < 8; ++i)
        if (s[i] == s[i - 1] && (repeated.empty() || repeated.back() != s[i])) repeated.push_back(s[i]);
      report(Hex_rule::hex_structure, {h}, repeated,
             fmt::format("hex {} ({}) repeats vertex {}", h, fmt::join(hexes_[h], " "), fmt::join(repeated, ", ")));
    }
  }

  void faces() {
    for (std::uint32_t f = 0; f < cx_.faces.size(); ++f) {
      const std::size_t k = cx_.uses_of_face(f);
      const auto* use = cx_.face_uses.begin(f);
      if (k >= 3) {
        std::vector<std::size_t> hs;
        for (std::size_t i = 0; i < k; ++i) hs.push_back(use[i] / 6);
        report(Hex_rule::face_multiplicity, hs, {cx_.faces[f].begin(), cx_.faces[f].end()},
               fmt::format("face {} is in {} hexes ({})", fmt::join(cx_.faces[f], " "), k, fmt::join(hs, ", ")));
      } else if (k == 2) {
        const Quad a = mesh_.face(use[0] / 6, static_cast<int>(use[0] % 6));
        const Quad b = mesh_.face(use[1] / 6, static_cast<int>(use[1] % 6));
        // A twisted pair (same vertices, different edges) is an intersection
        // problem, reported with the pair of hexes below.
        if (detail::same_cycle(a, b) == 1)
          report(Hex_rule::orientation, {use[0] / 6, use[1] / 6}, {a.begin(), a.end()},
                 fmt::format("hexes {} and {} list their shared face {} in the same cyclic order", use[0] / 6,
                             use[1] / 6, fmt::join(a, " ")));
      }
    }
  }

  void boundary_match() {
    const Quad_soup& s = *boundary_;
    std::vector<bool> matched(cx_.faces.size(), false);
    std::vector<std::size_t> reversed;
    std::size_t on_boundary = 0;
    detail::Tuple_index<4> face_index(cx_.faces.size());
    for (const auto& f : cx_.faces) face_index.insert(f);
    for (std::size_t q = 0; q < s.quads.size(); ++q) {
      const Quad& quad = s.quads[q];
      const std::uint32_t f = face_index.find(detail::sorted(quad));
      const std::vector<Vertex_id> vs(quad.begin(), quad.end());
      if (f == detail::Tuple_index<4>::absent) {
        report(Hex_rule::boundary_mismatch, {}, vs,
               fmt::format("{}: quad {} ({}) is no face of the mesh", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      const std::uint32_t use = *cx_.face_uses.begin(f);
      if (cx_.uses_of_face(f) != 1) {
        report(Hex_rule::boundary_mismatch, {use / 6}, vs,
               fmt::format("{}: quad {} ({}) is an interior face of the mesh", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      if (matched[f]) {
        report(Hex_rule::boundary_mismatch, {use / 6}, vs,
               fmt::format("{}: quad {} ({}) is given twice", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      matched[f] = true;
      ++on_boundary;
      const Quad face = mesh_.face(use / 6, static_cast<int>(use % 6));
      const int way = detail::same_cycle(face, quad);
      if (way == 0)
        report(Hex_rule::boundary_mismatch, {use / 6}, vs,
               fmt::format("{}: quad {} ({}) has the vertices of boundary face {} of hex {} but other edges",
                           s.where(q), q, fmt::join(quad, " "), fmt::join(face, " "), use / 6));
      else if (way == -1)
        reversed.push_back(q);
    }
    for (std::uint32_t f = 0; f < cx_.faces.size(); ++f)
      if (cx_.uses_of_face(f) == 1 && !matched[f]) {
        const std::uint32_t use = *cx_.face_uses.begin(f);
        const Quad face = mesh_.face(use / 6, static_cast<int>(use % 6));
        report(Hex_rule::boundary_mismatch, {use / 6}, {face.begin(), face.end()},
               fmt::format("boundary face {} of hex {} is not a quad of the surface", fmt::join(face, " "), use / 6));
      }
    if (!reversed.empty() && reversed.size() == on_boundary && on_boundary == s.quads.size())
      report(Hex_rule::orientation, {}, {},
             "every boundary face runs opposite to its surface quad: the hexes are oriented inward");
    else
      for (std::size_t q : reversed)
        report(Hex_rule::orientation, {}, {s.quads[q].begin(), s.quads[q].end()},
               fmt::format("{}: quad {} ({}) runs opposite to its boundary face", s.where(q), q,
                           fmt::join(s.quads[q], " ")));
  }

  // Any two hexes meet in nothing, a vertex, an edge or a face of both.  The
  // pairs sharing a vertex are found through the vertex incidences, and the
  // number of times a hex is met is the number of vertices it shares.  Only
  // pairs sharing two or more vertices need a check, and such a pair shares
  // a vertex other than the busiest vertex of either hex; so each hex skips
  // its busiest vertex.  That keeps the pass linear when one vertex is in
  // very many hexes (the apex of the construction's cone is in 2n).
  void intersections() {
    const std::size_t n = hexes_.size();
    std::vector<std::uint8_t> shared(n, 0);
    std::vector<std::uint32_t> met;
    for (std::size_t a = 0; a < n; ++a) {
      if (!cx_.proper[a]) continue;
      const Hex& ha = hexes_[a];
      Vertex_id busiest = ha[0];
      for (Vertex_id v : ha)
        if (cx_.vertex_uses.size(v) > cx_.vertex_uses.size(busiest)) busiest = v;
      met.clear();
      for (Vertex_id v : ha) {
        if (v == busiest) continue;
        for (const std::uint32_t* u = cx_.vertex_uses.begin(v); u != cx_.vertex_uses.end(v); ++u) {
          const std::uint32_t b = *u / 8;
          if (b <= a) continue;
          if (shared[b]++ == 0) met.push_back(b);
        }
      }
      for (std::uint32_t b : met) {
        const Hex& hb = hexes_[b];
        const int m = shared[b] + (std::find(hb.begin(), hb.end(), busiest) != hb.end() ? 1 : 0);
        if (m >= 2) check_pair(a, b, m);
        shared[b] = 0;
      }
    }
  }

  void check_pair(std::size_t a, std::size_t b, int m) {
    const Hex& ha = hexes_[a];
    const Hex& hb = hexes_[b];
    unsigned mask_a = 0, mask_b = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        if (ha[static_cast<std::size_t>(i)] == hb[static_cast<std::size_t>(j)]) {
          mask_a |= 1u << i;
          mask_b |= 1u << j;
        }
    if (m == 2) {
      const int ia = std::countr_zero(mask_a), ja = 31 - std::countl_zero(mask_a);
      const int ib = std::countr_zero(mask_b), jb = 31 - std::countl_zero(mask_b);
      if (ref::edge_between(ia, ja) >= 0 && ref::edge_between(ib, jb) >= 0) return;
    } else if (m == 4) {
      const int fa = ref::face_with_corners(mask_a), fb = ref::face_with_corners(mask_b);
      if (fa >= 0 && fb >= 0 && detail::same_cycle(mesh_.face(a, fa), mesh_.face(b, fb)) != 0) return;
    }
    std::vector<Vertex_id> common;
    for (int i = 0; i < 8; ++i)
      if (mask_a & (1u << i)) common.push_back(ha[static_cast<std::size_t>(i)]);
    std::sort(common.begin(), common.end());
    report(Hex_rule::intersection, {a, b}, common,
           fmt::format("hexes {} and {} share {} vertices ({}), which are not a vertex, an edge or a face of both", a,
                       b, m, fmt::join(common, " ")));
  }

  // Around an edge each hex has two faces; faces in at most two hexes make
  // the hexes a union of paths and cycles, so one fan means connected.
  void edge_links() {
    Components comp(0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> around;  // (face, incidence)
    for (std::uint32_t e = 0; e < cx_.edges.size(); ++e) {
      const std::size_t k = cx_.edge_uses.size(e);
      const std::uint32_t* use = cx_.edge_uses.begin(e);
      around.clear();
      bool fin = false;
      for (std::uint32_t i = 0; i < k; ++i) {
        const std::size_t h = use[i] / 12;
        for (int f : ref::faces_of_edge(static_cast<int>(use[i] % 12))) {
          const std::uint32_t fid = cx_.face_id[6 * h + static_cast<std::size_t>(f)];
          fin |= cx_.uses_of_face(fid) > 2;
          around.emplace_back(fid, i);
        }
      }
      if (fin) continue;  // reported as a face in three or more hexes
      comp.reset(k);
      std::sort(around.begin(), around.end());
      for (std::size_t j = 1; j < around.size(); ++j)
        if (around[j].first == around[j - 1].first) comp.join(around[j].second, around[j - 1].second);
      const std::size_t fans = comp.count();
      if (fans == 1) continue;
      std::vector<std::size_t> hs;
      for (std::size_t i = 0; i < k; ++i) hs.push_back(use[i] / 12);
      report(Hex_rule::edge_link, hs, {cx_.edges[e][0], cx_.edges[e][1]},
             fmt::format("the {} hexes around edge {}-{} form {} separate fans", k, cx_.edges[e][0], cx_.edges[e][1],
                         fans));
    }
  }

  // The link of a vertex: one triangle per hex corner there, its sides the
  // faces at the vertex, its corners the edges at the vertex.
  void vertex_links() {
    Components comp(0);
    std::vector<std::uint32_t> link_vertices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> link_edges;  // (face, triangle)
    std::vector<std::uint32_t> rim;  // edges at the vertex, once per boundary face through them
    for (Vertex_id v = 0; v < mesh_.vertex_count(); ++v) {
      const std::size_t k = cx_.vertex_uses.size(v);
      if (k == 0) continue;
      const std::uint32_t* use = cx_.vertex_uses.begin(v);
      link_vertices.clear();
      link_edges.clear();
      rim.clear();
      bool fin = false;
      for (std::uint32_t t = 0; t < k; ++t) {
        const std::size_t h = use[t] / 8;
        const int c = static_cast<int>(use[t] % 8);
        for (int nb : ref::neighbours(c))
          link_vertices.push_back(cx_.edge_id[12 * h + static_cast<std::size_t>(ref::edge_between(c, nb))]);
        for (int f = 0; f < 6; ++f) {
          const auto& fc = ref::faces[static_cast<std::size_t>(f)];
          const auto pos = std::find(fc.begin(), fc.end(), c) - fc.begin();
          if (pos == 4) continue;
          const std::uint32_t fid = cx_.face_id[6 * h + static_cast<std::size_t>(f)];
          fin |= cx_.uses_of_face(fid) > 2;
          link_edges.emplace_back(fid, t);
          if (cx_.uses_of_face(fid) == 1)
            for (auto side : {(pos + 1) % 4, (pos + 3) % 4})
              rim.push_back(cx_.edge_id[12 * h + static_cast<std::size_t>(ref::edge_between(c, fc[static_cast<std::size_t>(side)]))]);
        }
      }
      if (fin) continue;
      std::sort(link_vertices.begin(), link_vertices.end());
      const auto lv = static_cast<long>(std::unique(link_vertices.begin(), link_vertices.end()) - link_vertices.begin());
      std::sort(link_edges.begin(), link_edges.end());
      comp.reset(k);
      long le = 0;
      for (std::size_t j = 0; j < link_edges.size(); ++j) {
        if (j > 0 && link_edges[j].first == link_edges[j - 1].first) comp.join(link_edges[j].second, link_edges[j - 1].second);
        else ++le;
      }
      const long chi = lv - le + static_cast<long>(k);
      const bool on_boundary = !rim.empty();
      std::string problem;
      if (comp.count() != 1) problem = fmt::format("its link falls into {} pieces", comp.count());
      else if (!on_boundary && chi != 2) problem = fmt::format("interior vertex whose link has Euler characteristic {}, not a sphere", chi);
      else if (on_boundary && chi != 1) problem = fmt::format("boundary vertex whose link has Euler characteristic {}, not a disk", chi);
      else if (on_boundary) {
        std::sort(rim.begin(), rim.end());
        for (std::size_t j = 0; j < rim.size() && problem.empty();) {
          std::size_t r = j;
          while (r < rim.size() && rim[r] == rim[j]) ++r;
          if (r - j != 2) problem = "boundary vertex whose link boundary is not one cycle (a pinched boundary)";
          j = r;
        }
      }
      if (problem.empty()) continue;
      std::vector<std::size_t> hs;
      for (std::size_t t = 0; t < k; ++t) hs.push_back(use[t] / 8);
      std::sort(hs.begin(), hs.end());
      report(Hex_rule::vertex_link, hs, {v}, fmt::format("vertex {}: {}", v, problem));
    }
  }

  void euler() {
    if (cx_.proper_hexes == 0) {
      report(Hex_rule::euler, {}, {}, "no proper hexes");
      return;
    }
    long used = 0, boundary_vertices = 0, boundary_edges = 0, boundary_faces = 0;
    std::vector<bool> on_boundary_vertex(mesh_.vertex_count(), false), on_boundary_edge(cx_.edges.size(), false);
    for (std::uint32_t f = 0; f < cx_.faces.size(); ++f) {
      if (cx_.uses_of_face(f) != 1) continue;
      ++boundary_faces;
      const std::uint32_t use = *cx_.face_uses.begin(f);
      const std::size_t h = use / 6;
      const auto& fc = ref::faces[use % 6];
      for (int i = 0; i < 4; ++i) {
        on_boundary_vertex[hexes_[h][static_cast<std::size_t>(fc[static_cast<std::size_t>(i)])]] = true;
        on_boundary_edge[cx_.edge_id[12 * h + static_cast<std::size_t>(ref::edge_between(fc[static_cast<std::size_t>(i)], fc[static_cast<std::size_t>((i + 1) % 4)]))]] = true;
      }
    }
    for (Vertex_id v = 0; v < mesh_.vertex_count(); ++v) {
      used += cx_.vertex_uses.size(v) > 0;
      boundary_vertices += on_boundary_vertex[v];
    }
    for (bool b : on_boundary_edge) boundary_edges += b;
    const long chi = used - static_cast<long>(cx_.edges.size()) + static_cast<long>(cx_.faces.size()) -
                     static_cast<long>(cx_.proper_hexes);
    const long chi_b = boundary_vertices - boundary_edges + boundary_faces;
    if (chi != 1)
      report(Hex_rule::euler, {}, {},
             fmt::format("V - E + F - C = {} - {} + {} - {} = {}, not 1 (a ball)", used, cx_.edges.size(),
                         cx_.faces.size(), cx_.proper_hexes, chi));
    if (chi_b != 2)
      report(Hex_rule::euler, {}, {},
             fmt::format("the boundary has Euler characteristic {} - {} + {} = {}, not 2 (a sphere)",
                         boundary_vertices, boundary_edges, boundary_faces, chi_b));
    // A ball with a toroidal cavity has both numbers right: count pieces too.
    Components hex_pieces(hexes_.size());
    Components rim_pieces(cx_.edges.size());
    for (std::uint32_t f = 0; f < cx_.faces.size(); ++f) {
      const std::uint32_t* use = cx_.face_uses.begin(f);
      for (std::size_t i = 1; i < cx_.uses_of_face(f); ++i) hex_pieces.join(use[0] / 6, use[i] / 6);
      if (cx_.uses_of_face(f) == 1) {
        const std::size_t h = use[0] / 6;
        const auto& fc = ref::faces[use[0] % 6];
        const std::uint32_t e0 = cx_.edge_id[12 * h + static_cast<std::size_t>(ref::edge_between(fc[0], fc[1]))];
        for (int i = 1; i < 4; ++i)
          rim_pieces.join(e0, cx_.edge_id[12 * h + static_cast<std::size_t>(ref::edge_between(fc[static_cast<std::size_t>(i)], fc[static_cast<std::size_t>((i + 1) % 4)]))]);
      }
    }
    std::size_t pieces = 0, shells = 0;
    for (std::uint32_t h = 0; h < hexes_.size(); ++h) pieces += cx_.proper[h] && hex_pieces.find(h) == h;
    for (std::uint32_t e = 0; e < cx_.edges.size(); ++e) shells += on_boundary_edge[e] && rim_pieces.find(e) == e;
    if (pieces != 1)
      report(Hex_rule::euler, {}, {}, fmt::format("the hexes form {} face-connected pieces, not 1", pieces));
    if (shells != 1)
      report(Hex_rule::euler, {}, {}, fmt::format("the boundary has {} connected components, not 1", shells));
  }

  const Hex_mesh& mesh_;
  const std::vector<Hex>& hexes_;
  const Quad_soup* boundary_;
  std::size_t cap_;
  Hex_incidence cx_;
  Certificate cert_;
};

}  // namespace

Certificate certify(const Hex_mesh& mesh, const Quad_soup* boundary, std::size_t max_violations) {
  return Checker(mesh, boundary, max_violations).run();
}

}  // namespace hexcomb
