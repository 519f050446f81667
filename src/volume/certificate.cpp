#include "hexcomb/volume/certificate.hpp"

#include "hex_incidence.hpp"
#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/kernel/union_find.hpp"
#include "hexcomb/volume/reference_hex.hpp"
#include "reference_tables.hpp"
#include "tuple_index.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bit>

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
namespace tab = reference_tables;
using Face_use = Hex_mesh::Face_use;

// The mesh's cells as the certificate counts them: only hexes with 8
// distinct vertices take part, and a face is the set of such hexes' faces
// with one vertex set.  Read off the mesh's face adjacency (a face in at
// most two hexes is a glued pair or a free face; the others are its face
// clashes) and a vertex -> hex corner index; edges are found around their
// smaller vertex.  A few bytes a hex beyond the mesh.
class Cells {
 public:
  explicit Cells(const Hex_mesh& mesh) : mesh_(mesh), proper_(mesh.hex_count(), false) {
    const Hex_map<Hex>& hexes = mesh.hexes();
    for (Hex_index h : mesh.hex_indices()) {
      const Hex s = detail::sorted(hexes[h]);
      proper_[h] = std::adjacent_find(s.begin(), s.end()) == s.end();
      proper_hexes += proper_[h];
    }
    // vertex -> 8h + c, increasing, by a counting sort.
    vertex_start_.assign(mesh.vertex_count() + 1, 0);
    for (Hex_index h : mesh.hex_indices())
      if (proper_[h])
        for (Vertex_id v : hexes[h]) ++vertex_start_[v.index() + 1];
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) vertex_start_[v + 1] += vertex_start_[v];
    corners_.resize(vertex_start_.back());
    std::vector<std::uint32_t> next(vertex_start_.begin(), vertex_start_.end() - 1);
    for (Hex_index h : mesh.hex_indices())
      if (proper_[h])
        for (std::size_t c = 0; c < 8; ++c) corners_[next[hexes[h][c].index()]++] = corner_use(h, c);
    for (std::uint32_t i = 0; i < mesh.face_clash_count(); ++i)
      for (Face_use u : mesh.face_clash(i)) clash_of_.emplace_back(u, i);
    std::sort(clash_of_.begin(), clash_of_.end());
  }

  bool proper(Hex_index h) const { return proper_[h]; }
  std::size_t proper_hexes = 0;

  // A hex corner 8h + c; corner_use, hex_of_corner and corner_of are the
  // only places that number them.
  static std::uint32_t corner_use(Hex_index h, std::size_t c) { return static_cast<std::uint32_t>(8 * h.index() + c); }
  static Hex_index hex_of_corner(std::uint32_t use) { return Hex_index(use / 8); }
  static int corner_of(std::uint32_t use) { return static_cast<int>(use % 8); }

  // The corners 8h + c at vertex v, h increasing.
  std::size_t corner_count(Vertex_id v) const { return vertex_start_[v.index() + 1] - vertex_start_[v.index()]; }
  const std::uint32_t* corners_begin(Vertex_id v) const { return corners_.data() + vertex_start_[v.index()]; }
  const std::uint32_t* corners_end(Vertex_id v) const { return corners_.data() + vertex_start_[v.index() + 1]; }
  // The index in v's corners of hex h's corner, or absent.
  std::uint32_t corner_index(Vertex_id v, Hex_index h) const {
    const std::uint32_t* b = corners_begin(v);
    const std::uint32_t* e = corners_end(v);
    const std::uint32_t* it = std::lower_bound(b, e, corner_use(h, 0));
    return it != e && hex_of_corner(*it) == h ? static_cast<std::uint32_t>(it - b) : absent;
  }

  // The face of a proper hex's face use u: how many proper hexes hold it
  // (1, 2, or more), the smallest of its uses, and for two the other one.
  struct Face {
    std::uint32_t uses = 1;
    Face_use smallest = 0;
    Face_use other = Hex_mesh::no_face;
  };
  Face face(Face_use u) const {
    if (!clash_of_.empty()) {
      const auto it = std::lower_bound(clash_of_.begin(), clash_of_.end(), std::pair<Face_use, std::uint32_t>{u, 0});
      if (it != clash_of_.end() && it->first == u) return clash_face(u, it->second);
    }
    const Face_use w = mesh_.glued_face(Hex_mesh::hex_of_use(u), Hex_mesh::face_of_use(u));
    if (w != Hex_mesh::no_face && proper_[Hex_mesh::hex_of_use(w)]) return {2, std::min(u, w), w};
    return {1, u, Hex_mesh::no_face};
  }
  // Every proper use of the face of u, increasing.
  std::vector<Face_use> face_uses(Face_use u) const {
    const Face f = face(u);
    if (f.uses == 1) return {u};
    if (f.uses == 2) return {f.smallest, f.smallest == u ? f.other : u};
    std::vector<Face_use> out;
    const auto it = std::lower_bound(clash_of_.begin(), clash_of_.end(), std::pair<Face_use, std::uint32_t>{u, 0});
    for (Face_use w : mesh_.face_clash(it->second))
      if (proper_[Hex_mesh::hex_of_use(w)]) out.push_back(w);
    return out;
  }
  // The face uses of proper hexes that are a face alone (the boundary),
  // increasing.
  std::vector<Face_use> boundary_faces() const {
    std::vector<Face_use> out;
    for (Hex_index h : proper_.keys())
      if (proper_[h])
        for (int f = 0; f < 6; ++f)
          if (const Face_use u = Hex_mesh::face_use(h, f); face(u).uses == 1) out.push_back(u);
    return out;
  }

  static constexpr std::uint32_t absent = 0xFFFFFFFFu;

 private:
  Face clash_face(Face_use u, std::uint32_t clash) const {
    Face f{0, Hex_mesh::no_face, Hex_mesh::no_face};
    for (Face_use w : mesh_.face_clash(clash)) {
      if (!proper_[Hex_mesh::hex_of_use(w)]) continue;
      ++f.uses;
      f.smallest = std::min(f.smallest, w);
      if (w != u) f.other = w;
    }
    if (f.uses != 2) f.other = Hex_mesh::no_face;
    return f;
  }

  const Hex_mesh& mesh_;
  Hex_map<bool> proper_;
  std::vector<std::uint32_t> vertex_start_;
  std::vector<std::uint32_t> corners_;
  std::vector<std::pair<Face_use, std::uint32_t>> clash_of_;  // face use -> its clash, sorted
};

class Checker {
 public:
  Checker(const Hex_mesh& mesh, const Quad_soup* boundary, std::size_t cap)
      : mesh_(mesh), hexes_(mesh.hexes()), boundary_(boundary), cap_(cap), cx_(mesh) {}

  Certificate run() {
    boundary_faces_ = cx_.boundary_faces();
    hex_structure();
    faces();
    if (boundary_) boundary_match();
    intersections();
    links();
    euler();
    return std::move(cert_);
  }

 private:
  void report(Hex_rule rule, std::vector<Hex_index> hexes, std::vector<Vertex_id> vertices, std::string detail) {
    ++cert_.violation_count;
    if (cert_.violations.size() < cap_)
      cert_.violations.push_back({rule, std::move(hexes), std::move(vertices), std::move(detail)});
  }

  template <typename F>
  void for_each_proper_face(F&& f) const {
    for (Hex_index h : mesh_.hex_indices())
      if (cx_.proper(h))
        for (int i = 0; i < 6; ++i) f(Hex_mesh::face_use(h, i));
  }
  Quad face_quad(Face_use u) const { return mesh_.face(Hex_mesh::hex_of_use(u), Hex_mesh::face_of_use(u)); }
  std::uint32_t boundary_index(Face_use u) const {
    return static_cast<std::uint32_t>(std::lower_bound(boundary_faces_.begin(), boundary_faces_.end(), u) -
                                      boundary_faces_.begin());
  }

  void hex_structure() {
    for (Hex_index h : mesh_.hex_indices()) {
      if (cx_.proper(h)) continue;
      Hex s = detail::sorted(hexes_[h]);
      std::vector<Vertex_id> repeated;
      for (std::size_t i = 1; i < 8; ++i)
        if (s[i] == s[i - 1] && (repeated.empty() || repeated.back() != s[i])) repeated.push_back(s[i]);
      report(Hex_rule::hex_structure, {h}, repeated,
             fmt::format("hex {} ({}) repeats vertex {}", h, fmt::join(hexes_[h], " "), fmt::join(repeated, ", ")));
    }
  }

  // Faces in order of their smallest use.
  void faces() {
    for_each_proper_face([&](Face_use u) {
      const Cells::Face f = cx_.face(u);
      if (f.smallest != u) return;
      if (f.uses >= 3) {
        std::vector<Hex_index> hs;
        for (Face_use w : cx_.face_uses(u)) hs.push_back(Hex_mesh::hex_of_use(w));
        const Quad key = detail::sorted(face_quad(u));
        report(Hex_rule::face_multiplicity, hs, {key.begin(), key.end()},
               fmt::format("face {} is in {} hexes ({})", fmt::join(key, " "), f.uses, fmt::join(hs, ", ")));
      } else if (f.uses == 2) {
        const Quad a = face_quad(u);
        const Quad b = face_quad(f.other);
        // A twisted pair (same vertices, different edges) is an intersection
        // problem, reported with the pair of hexes below.
        if (detail::same_cycle(a, b) == 1)
          report(Hex_rule::orientation, {Hex_mesh::hex_of_use(u), Hex_mesh::hex_of_use(f.other)}, {a.begin(), a.end()},
                 fmt::format("hexes {} and {} list their shared face {} in the same cyclic order",
                             Hex_mesh::hex_of_use(u), Hex_mesh::hex_of_use(f.other), fmt::join(a, " ")));
      }
    });
  }

  // The proper faces with quad's vertex set, increasing, found among the
  // hexes at its least used vertex.
  std::vector<Face_use> faces_with_vertices(const Quad& quad) const {
    std::vector<Face_use> out;
    for (Vertex_id v : quad)
      if (v.index() >= mesh_.vertex_count()) return out;
    Vertex_id least = quad[0];
    for (Vertex_id v : quad)
      if (cx_.corner_count(v) < cx_.corner_count(least)) least = v;
    for (const std::uint32_t* c = cx_.corners_begin(least); c != cx_.corners_end(least); ++c) {
      const Hex& hex = hexes_[Cells::hex_of_corner(*c)];
      unsigned mask = 0;
      for (Vertex_id v : quad)
        for (int i = 0; i < 8; ++i)
          if (hex[static_cast<std::size_t>(i)] == v) mask |= 1u << i;
      if (std::popcount(mask) != 4) continue;
      if (const int f = tab::face_with_corners[mask]; f >= 0)
        out.push_back(Hex_mesh::face_use(Cells::hex_of_corner(*c), f));
    }
    return out;
  }

  void boundary_match() {
    const Quad_soup& s = *boundary_;
    std::vector<bool> matched(boundary_faces_.size(), false);
    std::vector<Quad_index> reversed;
    std::size_t on_boundary = 0;
    for (Quad_index q : s.quads.keys()) {
      const Quad& quad = s.quads[q];
      const std::vector<Face_use> uses = faces_with_vertices(quad);
      const std::vector<Vertex_id> vs(quad.begin(), quad.end());
      if (uses.empty()) {
        report(Hex_rule::boundary_mismatch, {}, vs,
               fmt::format("{}: quad {} ({}) is no face of the mesh", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      const Face_use use = uses.front();
      if (uses.size() != 1) {
        report(Hex_rule::boundary_mismatch, {Hex_mesh::hex_of_use(use)}, vs,
               fmt::format("{}: quad {} ({}) is an interior face of the mesh", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      const std::uint32_t b = boundary_index(use);
      if (matched[b]) {
        report(Hex_rule::boundary_mismatch, {Hex_mesh::hex_of_use(use)}, vs,
               fmt::format("{}: quad {} ({}) is given twice", s.where(q), q, fmt::join(quad, " ")));
        continue;
      }
      matched[b] = true;
      ++on_boundary;
      const Quad face = face_quad(use);
      const int way = detail::same_cycle(face, quad);
      if (way == 0)
        report(Hex_rule::boundary_mismatch, {Hex_mesh::hex_of_use(use)}, vs,
               fmt::format("{}: quad {} ({}) has the vertices of boundary face {} of hex {} but other edges",
                           s.where(q), q, fmt::join(quad, " "), fmt::join(face, " "), Hex_mesh::hex_of_use(use)));
      else if (way == -1)
        reversed.push_back(q);
    }
    for (std::size_t b = 0; b < boundary_faces_.size(); ++b)
      if (!matched[b]) {
        const Face_use use = boundary_faces_[b];
        const Quad face = face_quad(use);
        report(Hex_rule::boundary_mismatch, {Hex_mesh::hex_of_use(use)}, {face.begin(), face.end()},
               fmt::format("boundary face {} of hex {} is not a quad of the surface", fmt::join(face, " "),
                           Hex_mesh::hex_of_use(use)));
      }
    if (!reversed.empty() && reversed.size() == on_boundary && on_boundary == s.quads.size())
      report(Hex_rule::orientation, {}, {},
             "every boundary face runs opposite to its surface quad: the hexes are oriented inward");
    else
      for (Quad_index q : reversed)
        report(Hex_rule::orientation, {}, {s.quads[q].begin(), s.quads[q].end()},
               fmt::format("{}: quad {} ({}) runs opposite to its boundary face", s.where(q), q,
                           fmt::join(s.quads[q], " ")));
  }

  // Any two hexes meet in nothing, a vertex, an edge or a face of both.  The
  // pairs sharing a vertex are found through the vertex incidences, and the
  // corners at which a hex is met are the vertices it shares.  Only
  // pairs sharing two or more vertices need a check, and such a pair shares
  // a vertex other than the busiest vertex of either hex; so each hex skips
  // its busiest vertex.  That keeps the pass linear when one vertex is in
  // very many hexes (the apex of the construction's cone is in 2n).
  void intersections() {
    // Per hex met: the corners of a and of it at the shared vertices.
    Hex_map<std::uint8_t> mask_a(hexes_.size(), 0), mask_b(hexes_.size(), 0);
    std::vector<Hex_index> met;
    for (Hex_index a : mesh_.hex_indices()) {
      if (!cx_.proper(a)) continue;
      const Hex& ha = hexes_[a];
      int busiest = 0;
      for (int i = 1; i < 8; ++i)
        if (cx_.corner_count(ha[static_cast<std::size_t>(i)]) > cx_.corner_count(ha[static_cast<std::size_t>(busiest)]))
          busiest = i;
      met.clear();
      for (int i = 0; i < 8; ++i) {
        if (i == busiest) continue;
        const Vertex_id v = ha[static_cast<std::size_t>(i)];
        for (const std::uint32_t* u = cx_.corners_begin(v); u != cx_.corners_end(v); ++u) {
          const Hex_index b = Cells::hex_of_corner(*u);
          if (b <= a) continue;
          if (mask_a[b] == 0) met.push_back(b);
          mask_a[b] = static_cast<std::uint8_t>(mask_a[b] | 1u << i);
          mask_b[b] = static_cast<std::uint8_t>(mask_b[b] | 1u << Cells::corner_of(*u));
        }
      }
      for (Hex_index b : met) {
        const Hex& hb = hexes_[b];
        unsigned ma = mask_a[b], mb = mask_b[b];
        for (int j = 0; j < 8; ++j)
          if (hb[static_cast<std::size_t>(j)] == ha[static_cast<std::size_t>(busiest)]) {
            ma |= 1u << busiest;
            mb |= 1u << j;
          }
        if (std::popcount(ma) >= 2) check_pair(a, b, ma, mb);
        mask_a[b] = mask_b[b] = 0;
      }
    }
  }

  void check_pair(Hex_index a, Hex_index b, unsigned mask_a, unsigned mask_b) {
    const int m = std::popcount(mask_a);
    if (m == 2) {
      const int ia = std::countr_zero(mask_a), ja = 31 - std::countl_zero(mask_a);
      const int ib = std::countr_zero(mask_b), jb = 31 - std::countl_zero(mask_b);
      if (tab::edge_between[static_cast<std::size_t>(ia)][static_cast<std::size_t>(ja)] >= 0 &&
          tab::edge_between[static_cast<std::size_t>(ib)][static_cast<std::size_t>(jb)] >= 0)
        return;
    } else if (m == 4) {
      const int fa = tab::face_with_corners[mask_a], fb = tab::face_with_corners[mask_b];
      if (fa >= 0 && fb >= 0 && detail::same_cycle(mesh_.face(a, fa), mesh_.face(b, fb)) != 0) return;
    }
    const Hex& ha = hexes_[a];
    std::vector<Vertex_id> common;
    for (int i = 0; i < 8; ++i)
      if (mask_a & (1u << i)) common.push_back(ha[static_cast<std::size_t>(i)]);
    std::sort(common.begin(), common.end());
    report(Hex_rule::intersection, {a, b}, common,
           fmt::format("hexes {} and {} share {} vertices ({}), which are not a vertex, an edge or a face of both", a,
                       b, m, fmt::join(common, " ")));
  }

  // One pass over the vertices checks the edges and the vertex links, reading
  // each hex corner's three faces once.
  //
  // Around an edge each hex has two faces; faces in at most two hexes make
  // the hexes a union of paths and cycles, so one fan means connected.  An
  // edge is the hexes' local edges u-v, checked at u < v.  The same pass
  // counts the edges and the boundary edges, and joins the boundary faces
  // around each edge (the boundary's connected pieces, for euler()).
  //
  // The link of a vertex: one triangle per hex corner there, its sides the
  // faces at the vertex, its corners the edges at the vertex (named by their
  // other end).
  void links() {
    struct Edge_use {
      Vertex_id to;
      Hex_index hex;
      std::uint32_t corner;  // index among the vertex's corners
      int edge;
      std::array<int, 2> slots;  // the edge's faces among the corner's faces_at_corner
      bool operator<(const Edge_use& o) const { return to != o.to ? to < o.to : hex < o.hex; }
    };
    struct Broken_edge {
      std::uint32_t first_use;  // 12h + e: edges are reported in this order
      Vertex_id u, v;
      std::size_t fans;
      std::vector<Hex_index> hexes;
    };
    std::vector<Broken_edge> broken_edges;
    std::vector<Hex_violation> broken_links;
    std::vector<Edge_use> at;
    std::vector<std::array<Cells::Face, 3>> corner_faces;  // per corner, its faces_at_corner
    std::vector<Vertex_id> link_vertices;
    std::vector<Vertex_id> rim;  // edges at the vertex, once per boundary face through them
    Union_find comp(0);
    boundary_pieces_.reset(boundary_faces_.size());
    for (Vertex_id v : mesh_.vertices()) {
      const std::size_t k = cx_.corner_count(v);
      if (k == 0) continue;
      const std::uint32_t* use = cx_.corners_begin(v);
      corner_faces.resize(k);
      at.clear();
      link_vertices.clear();
      rim.clear();
      comp.reset(k);
      bool fin = false;
      long le = 0;
      for (std::uint32_t t = 0; t < k; ++t) {
        const Hex_index h = Cells::hex_of_corner(use[t]);
        const int c = Cells::corner_of(use[t]);
        const Hex& hex = hexes_[h];
        for (int nb : tab::neighbours[static_cast<std::size_t>(c)]) {
          const Vertex_id to = hex[static_cast<std::size_t>(nb)];
          link_vertices.push_back(to);
          if (to <= v) continue;
          const int e = tab::edge_between[static_cast<std::size_t>(c)][static_cast<std::size_t>(nb)];
          const auto& fe = tab::faces_of_edge[static_cast<std::size_t>(e)];
          const auto& slot = tab::corner_face_slot[static_cast<std::size_t>(c)];
          at.push_back({to, h, t, e, {slot[static_cast<std::size_t>(fe[0])], slot[static_cast<std::size_t>(fe[1])]}});
        }
        for (int i = 0; i < 3; ++i) {
          const int f = tab::faces_at_corner[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)];
          const auto& fc = ref::faces[static_cast<std::size_t>(f)];
          const auto pos = std::find(fc.begin(), fc.end(), c) - fc.begin();
          const Face_use x = Hex_mesh::face_use(h, f);
          const Cells::Face face = corner_faces[t][static_cast<std::size_t>(i)] = cx_.face(x);
          fin |= face.uses > 2;
          le += face.smallest == x;
          if (face.uses == 2) comp.unite(t, cx_.corner_index(v, Hex_mesh::hex_of_use(face.other)));
          if (face.uses == 1)
            for (auto side : {(pos + 1) % 4, (pos + 3) % 4})
              rim.push_back(hex[static_cast<std::size_t>(fc[static_cast<std::size_t>(side)])]);
        }
      }
      edges_at(v, at, corner_faces, broken_edges);
      if (fin) continue;
      std::sort(link_vertices.begin(), link_vertices.end());
      const auto lv =
          static_cast<long>(std::unique(link_vertices.begin(), link_vertices.end()) - link_vertices.begin());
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
      std::vector<Hex_index> hs;
      for (std::size_t t = 0; t < k; ++t) hs.push_back(Cells::hex_of_corner(use[t]));
      broken_links.push_back({Hex_rule::vertex_link, hs, {v}, fmt::format("vertex {}: {}", v, problem)});
    }
    std::sort(broken_edges.begin(), broken_edges.end(),
              [](const Broken_edge& a, const Broken_edge& b) { return a.first_use < b.first_use; });
    for (Broken_edge& e : broken_edges)
      report(Hex_rule::edge_link, std::move(e.hexes), {e.u, e.v},
             fmt::format("the {} hexes around edge {}-{} form {} separate fans", e.hexes.size(), e.u, e.v, e.fans));
    for (Hex_violation& x : broken_links)
      report(x.rule, std::move(x.hexes), std::move(x.vertices), std::move(x.detail));
  }

  // The edges from u to larger vertices, from their uses at u.
  template <typename Edge_use, typename Broken_edge>
  void edges_at(Vertex_id u, std::vector<Edge_use>& at, const std::vector<std::array<Cells::Face, 3>>& corner_faces,
                std::vector<Broken_edge>& broken) {
    Union_find& comp = edge_fans_;
    std::sort(at.begin(), at.end());
    for (std::size_t i = 0; i < at.size();) {
      std::size_t j = i + 1;
      while (j < at.size() && at[j].to == at[i].to) ++j;
      const std::size_t k = j - i;
      const Edge_use* use = at.data() + i;
      ++edge_count_;
      bool fin = false, on_boundary = false;
      std::uint32_t rim = Cells::absent;  // a boundary face at the edge
      comp.reset(k);
      for (std::uint32_t t = 0; t < k; ++t) {
        const auto& fe = tab::faces_of_edge[static_cast<std::size_t>(use[t].edge)];
        for (std::size_t side = 0; side < 2; ++side) {
          const int f = fe[side];
          const Cells::Face& face = corner_faces[use[t].corner][static_cast<std::size_t>(use[t].slots[side])];
          if (face.uses > 2) {
            fin = true;
          } else if (face.uses == 1) {
            on_boundary = true;
            const std::uint32_t b = boundary_index(Hex_mesh::face_use(use[t].hex, f));
            if (rim == Cells::absent)
              rim = b;
            else
              boundary_pieces_.unite(b, rim);
          } else {
            const Hex_index other_hex = Hex_mesh::hex_of_use(face.other);
            const Edge_use* s = std::lower_bound(use, use + k, Edge_use{use[t].to, other_hex, 0, 0, {}});
            if (s == use + k || s->hex != other_hex) continue;
            const auto& fo = tab::faces_of_edge[static_cast<std::size_t>(s->edge)];
            if (fo[0] == Hex_mesh::face_of_use(face.other) || fo[1] == Hex_mesh::face_of_use(face.other))
              comp.unite(t, static_cast<std::uint32_t>(s - use));
          }
        }
      }
      boundary_edge_count_ += on_boundary;
      if (!fin && comp.count() != 1) {
        Broken_edge e{Cells::absent, u, use[0].to, comp.count(), {}};
        for (std::size_t t = 0; t < k; ++t) {
          e.first_use = std::min(e.first_use, 12 * use[t].hex.index() + static_cast<std::uint32_t>(use[t].edge));
          e.hexes.push_back(use[t].hex);
        }
        broken.push_back(std::move(e));
      }
      i = j;
    }
  }
  void euler() {
    if (cx_.proper_hexes == 0) {
      report(Hex_rule::euler, {}, {}, "no proper hexes");
      return;
    }
    long used = 0, boundary_vertices = 0, face_count = 0;
    const long boundary_faces = static_cast<long>(boundary_faces_.size());
    Vertex_map<bool> on_boundary_vertex(mesh_.vertex_count(), false);
    for (Face_use u : boundary_faces_)
      for (Vertex_id v : face_quad(u)) on_boundary_vertex[v] = true;
    for (Vertex_id v : mesh_.vertices()) {
      used += cx_.corner_count(v) > 0;
      boundary_vertices += on_boundary_vertex[v];
    }
    // A ball with a toroidal cavity has both numbers right: count pieces too.
    Union_find_of<Hex_index> hex_pieces(hexes_.size());
    for_each_proper_face([&](Face_use u) {
      const Cells::Face f = cx_.face(u);
      if (f.smallest != u) return;
      ++face_count;
      if (f.uses == 2) hex_pieces.unite(Hex_mesh::hex_of_use(u), Hex_mesh::hex_of_use(f.other));
      if (f.uses > 2)
        for (Face_use w : cx_.face_uses(u)) hex_pieces.unite(Hex_mesh::hex_of_use(u), Hex_mesh::hex_of_use(w));
    });
    const long edges = static_cast<long>(edge_count_), boundary_edges = static_cast<long>(boundary_edge_count_);
    const long chi = used - edges + face_count - static_cast<long>(cx_.proper_hexes);
    const long chi_b = boundary_vertices - boundary_edges + boundary_faces;
    if (chi != 1)
      report(Hex_rule::euler, {}, {},
             fmt::format("V - E + F - C = {} - {} + {} - {} = {}, not 1 (a ball)", used, edges, face_count,
                         cx_.proper_hexes, chi));
    if (chi_b != 2)
      report(Hex_rule::euler, {}, {},
             fmt::format("the boundary has Euler characteristic {} - {} + {} = {}, not 2 (a sphere)",
                         boundary_vertices, boundary_edges, boundary_faces, chi_b));
    std::size_t pieces = 0;
    for (Hex_index h : mesh_.hex_indices()) pieces += cx_.proper(h) && hex_pieces.find(h) == h;
    const std::size_t shells = boundary_pieces_.count();
    if (pieces != 1)
      report(Hex_rule::euler, {}, {}, fmt::format("the hexes form {} face-connected pieces, not 1", pieces));
    if (shells != 1)
      report(Hex_rule::euler, {}, {}, fmt::format("the boundary has {} connected components, not 1", shells));
  }

  const Hex_mesh& mesh_;
  const Hex_map<Hex>& hexes_;
  const Quad_soup* boundary_;
  std::size_t cap_;
  Cells cx_;
  std::vector<Face_use> boundary_faces_;  // increasing
  Union_find boundary_pieces_{0};         // over boundary_faces_, joined around edges
  Union_find edge_fans_{0};               // the hexes around one edge, joined through faces
  std::size_t edge_count_ = 0, boundary_edge_count_ = 0;
  Certificate cert_;
};

}  // namespace

Certificate certify(const Hex_mesh& mesh, const Quad_soup* boundary, std::size_t max_violations) {
  return Checker(mesh, boundary, max_violations).run();
}

}  // namespace hexcomb
