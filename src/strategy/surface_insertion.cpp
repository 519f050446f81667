#include "hexcomb/strategy/surface_insertion.hpp"

#include "hexcomb/strategy/cavity_canonical.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>

namespace hexcomb {

namespace {

class Cut_search {
 public:
  Cut_search(const Hex_mesh& inner, const Quad_surface& target, const Surface_insertion_options& options)
      : cut_(inner), target_(target), options_(options), start_(std::chrono::steady_clock::now()),
        target_form_(canonical_form(target.quads(), false)), hexable_(hexability_problems(target).empty()) {}

  // Gives every boundary quad its side of the loop; false when a boundary
  // quad of the mesh is not one of collapsed's.  Hexes stay free: where a
  // hex's side differs from its boundary quad's, the surface runs along that
  // quad.
  bool set_boundary(const Quad_surface& collapsed, std::span<const std::int8_t> quad_side) {
    std::map<std::array<Vertex_id, 4>, std::int8_t> side_of_quad;
    for (Quad_index q : collapsed.quad_indices()) {
      Quad k = collapsed.quads()[q];
      std::sort(k.begin(), k.end());
      side_of_quad[k] = quad_side[q.index()];
    }
    const std::size_t n = cut_.mesh().hex_count();
    side_.assign(n + cut_.boundary_face_count(), -1);
    Hex_map<bool> queued(n, false);
    for (std::size_t b = 0; b < cut_.boundary_face_count(); ++b) {
      const auto [h, f] = cut_.boundary_face(b);
      Quad k = cut_.mesh().face(h, f);
      std::sort(k.begin(), k.end());
      const auto it = side_of_quad.find(k);
      if (it == side_of_quad.end()) return false;
      side_[n + b] = it->second;
      if (!queued[h]) {
        queued[h] = true;
        order_.push_back(h);
      }
    }
    // Breadth first from the boundary, so that the rules bite early.
    for (std::size_t i = 0; order_.size() < n; ++i) {
      if (i == order_.size()) {
        const Hex_index h =
            hex_at(static_cast<std::size_t>(std::find(queued.begin(), queued.end(), false) - queued.begin()));
        order_.push_back(h);
        queued[h] = true;
      }
      for (int f = 0; f < 6; ++f) {
        const Hex_index nb = cut_.neighbour(order_[i], f);
        if (nb != no_hex && !queued[nb]) {
          queued[nb] = true;
          order_.push_back(nb);
        }
      }
    }
    return true;
  }

  std::optional<Inserted_surface> run() {
    const Hex_mesh& m = cut_.mesh();
    edge_left_.resize(cut_.edge_count());
    vertex_left_.resize(m.vertex_count());
    for (std::size_t bound = 0; bound != unbounded && !exhausted();) {
      for (std::size_t e = 0; e < cut_.edge_count(); ++e) edge_left_[e] = static_cast<std::uint32_t>(cut_.ring(e).size());
      for (Vertex_id v : m.vertices()) vertex_left_[v] = static_cast<std::uint32_t>(cut_.star(v).size());
      bound_ = bound;
      next_bound_ = unbounded;
      if (descend(0, 0)) return std::move(found_);
      bound = next_bound_;
    }
    return std::nullopt;
  }

 private:
  static constexpr std::size_t unbounded = std::numeric_limits<std::size_t>::max();

  bool exhausted() const {
    return nodes_ >= options_.max_nodes || candidates_ >= options_.max_candidates ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > options_.time_limit_seconds;
  }

  // Sets the side of order_[i] and of the hexes after it; true once a cut
  // inflated to an accepted mesh (in found_).
  bool descend(std::size_t i, std::size_t cost) {
    if (i == order_.size()) return accept();
    if ((++nodes_ & 255) == 0 && exhausted()) return false;
    if (nodes_ >= options_.max_nodes) return false;
    const Hex_index h = order_[i];
    // Prefer the side most face neighbours (and boundary quads) already
    // have: fewer quads cut.
    const std::size_t n = cut_.mesh().hex_count();
    const auto side_across = [&](int f) -> int {
      const Hex_index nb = cut_.neighbour(h, f);
      return nb != no_hex ? side(nb) : side_[n + cut_.boundary_face_at(h, f)];
    };
    int votes = 0;
    for (int f = 0; f < 6; ++f)
      if (const int x = side_across(f); x != -1) votes += x == 1 ? 1 : -1;
    const std::array<std::int8_t, 2> values{votes > 0 ? std::int8_t{1} : std::int8_t{0}, votes > 0 ? std::int8_t{0} : std::int8_t{1}};
    for (int c = 0; c < 2; ++c) {
      side(h) = values[static_cast<std::size_t>(c)];
      std::size_t added = 0;
      for (int f = 0; f < 6; ++f)
        if (const int x = side_across(f); x != -1 && x != side(h)) ++added;
      bool ok = true;
      for (std::uint32_t e : cut_.edges_of(h))
        if (--edge_left_[e] == 0 && ok) {
          if (cut_.edge_problem(e, side_)) ok = false;
          else added += cut_.is_boundary_edge(e) ? 0 : cut_.changes(e, side_) == 4;
        }
      for (Vertex_id v : cut_.mesh().hexes()[h])
        if (--vertex_left_[v] == 0 && ok && cut_.vertex_problem(v, side_)) ok = false;
      if (ok && cost + added > bound_) {
        next_bound_ = std::min(next_bound_, cost + added);
        ok = false;
      }
      const bool done = ok && descend(i + 1, cost + added);
      for (std::uint32_t e : cut_.edges_of(h)) ++edge_left_[e];
      for (Vertex_id v : cut_.mesh().hexes()[h]) ++vertex_left_[v];
      side(h) = -1;
      if (done) return true;
    }
    return false;
  }

  // Inflates the complete cut, maps its boundary onto the target and
  // certifies it there.
  bool accept() {
    ++candidates_;
    Sheet_inflation inflation = inflate_sheet(cut_, side_);
    if (!inflation.sheet) return false;
    Inflated_sheet& s = *inflation.sheet;
    const Hex_mesh grown = Hex_mesh::from_hexes(s.hexes, s.vertex_count);
    const Quad_soup boundary = grown.boundary();
    if (boundary.quads.size() != target_.quad_count()) return false;
    const Canonical_form form = canonical_form(boundary.quads, false);
    if (form.code != target_form_.code) return false;
    // Boundary vertices onto the target's, interior ones after them.
    Vertex_map<Vertex_id> id = labelled_isomorphism(form, 0, target_form_, 0);
    id.resize(s.vertex_count, no_vertex);
    auto next = static_cast<std::uint32_t>(target_.vertex_count());
    for (Vertex_id& v : id)
      if (v == no_vertex) v = vertex_at(next++);
    const bool mirrored = form.labellings[0].mirrored != target_form_.labellings[0].mirrored;
    Inserted_surface out;
    out.vertex_count = next;
    for (const Hex& h : s.hexes) {
      Hex t;
      for (std::size_t k = 0; k < 8; ++k) t[k] = id[h[k]];
      out.hexes.push_back(mirrored ? inverted(t) : t);
    }
    out.sheet_hexes = s.sheet_hexes;
    out.column_hexes = s.column_hexes;
    out.triple_hexes = s.triple_hexes;
    if (hexable_) {
      Quad_soup expected;
      expected.vertex_count = out.vertex_count;
      expected.quads = target_.quads();
      out.certified = certify(Hex_mesh::from_hexes(out.hexes, out.vertex_count), &expected, 1).valid();
      if (!out.certified && !options_.accept_invalid) return false;
    }
    found_ = std::move(out);
    return true;
  }

  Sheet_cut cut_;
  const Quad_surface& target_;
  const Surface_insertion_options& options_;
  std::chrono::steady_clock::time_point start_;
  Canonical_form target_form_;
  bool hexable_;
  std::vector<std::int8_t> side_;  // hexes, then boundary quads
  std::int8_t& side(Hex_index h) { return side_[h.index()]; }
  std::vector<Hex_index> order_;
  std::vector<std::uint32_t> edge_left_;
  Vertex_map<std::uint32_t> vertex_left_;
  std::size_t bound_ = 0, next_bound_ = 0, nodes_ = 0, candidates_ = 0;
  std::optional<Inserted_surface> found_;
};

}  // namespace

std::optional<Inserted_surface> insert_surface(const Hex_mesh& inner, const Quad_surface& collapsed,
                                               std::span<const std::int8_t> side, const Quad_surface& target,
                                               const Surface_insertion_options& options) {
  if (inner.hex_count() > options.max_inner_hexes) return std::nullopt;
  Cut_search search(inner, target, options);
  if (!search.set_boundary(collapsed, side)) return std::nullopt;
  return search.run();
}

}  // namespace hexcomb
