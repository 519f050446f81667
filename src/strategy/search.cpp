#include "hexcomb/strategy/search.hpp"

#include "cavity.hpp"
#include "hexcomb/strategy/cavity_canonical.hpp"
#include "hexcomb/strategy/mesh_database.hpp"
#include "hexcomb/strategy/search_detail.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace hexcomb {

std::size_t hex_lower_bound(std::size_t quads) {
  // Each hex but the last removes at most 4 cavity quads, the last one 6.
  if (quads == 0) return 0;
  return quads <= 6 ? 1 : 1 + (quads - 6 + 3) / 4;
}

namespace {

using Clock = std::chrono::steady_clock;

struct Limit_reached {
  std::string reason;
};

class Searcher {
 public:
  Searcher(const Quad_surface& surface, const Search_options& options, const Mesh_database& db)
      : options_(options),
        db_(db),
        known_(options.known_meshes.get()),
        cavity_(surface.quads().values(), surface.vertex_count()),
        start_(Clock::now()) {
    const Canonical_form root = canonical_form(cavity_.alive_faces(), true);
    // The root surface's automorphisms, from labelling 0 to each other one.
    for (std::size_t l = 1; l < root.labellings.size(); ++l)
      automorphisms_.push_back(labelled_isomorphism(root, 0, root, l));
  }

  Search_result run() {
    Search_result r;
    const std::size_t lower = options_.fewest_hexes ? hex_lower_bound(cavity_.face_count()) : 0;
    try {
      for (std::size_t budget = lower; budget <= options_.max_hexes; budget = next_budget(budget, lower)) {
        budget_ = budget;
        const std::uint64_t states_before = new_states_, found_before = solutions_found_;
        if (dfs(budget, {}, true)) break;
        // The budget that found the first mesh is finished: its smallest mesh is kept.
        if (!solution_.empty() && !improving()) break;
        r.best_depth_reached = std::max(r.best_depth_reached, budget);
        report(budget, "exhausted");
        // A budget more reached no cavity state unseen with one less (the
        // table holds the states a budget expanded, except those above a
        // mesh that was not kept): the cavities within the bound are done,
        // and only a wider bound can reach more.
        if (options_.fewest_hexes || budget == lower || new_states_ != states_before ||
            solutions_found_ != found_before)
          continue;
        if (cavity_quads_ >= widest_cavity_quads()) {
          r.limit_reason = fmt::format("every hex insertion within {} cavity quads tried", cavity_quads_);
          break;
        }
        cavity_quads_ += 2;
        table_.clear();
        table_bytes_ = 0;
        budget = lower - 1;  // wraps; next_budget() starts over at lower
      }
      if (solution_.empty() && r.limit_reason.empty()) r.limit_reason = fmt::format("hex limit {}", options_.max_hexes);
    } catch (const Limit_reached& l) {
      // When improving, a limit ends the improvement, not the search.
      if (solution_.empty()) r.limit_reason = l.reason;
    }
    if (!solution_.empty()) {
      r.status = Search_result::Status::solved;
      r.limit_reason.clear();
      r.hexes = std::move(solution_);
      r.vertex_count = solution_vertices_;
      r.store = solution_store_;
      r.stored_hexes = solution_stored_hexes_;
    }
    r.nodes_explored = nodes_;
    r.seconds = elapsed();
    return r;
  }

 private:
  // The deepening's next hex budget.  Each budget re-expands every state of
  // the one before, so past the first few the budget grows by a quarter:
  // deep searches cost a few times their last budget, not its square.
  // Deepening on the total (fewest_hexes) steps by one, to keep its minimum.
  std::size_t next_budget(std::size_t budget, std::size_t lower) const {
    if (budget + 1 == lower) return lower;
    if (options_.fewest_hexes || budget < 8) return budget + 1;
    return std::min(budget + budget / 4, std::max(budget + 1, options_.max_hexes));
  }

  bool improving() const { return options_.improve_seconds > 0 || options_.improve_nodes > 0; }

  std::size_t widest_cavity_quads() const { return options_.max_cavity_quads + options_.widen_cavity_quads; }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  void report(std::size_t budget, const char* what) const {
    if (!options_.progress) return;
    options_.progress(fmt::format("search: {} hexes {} after {} nodes, {:.1f} s, {} cached states", budget, what,
                                  nodes_, elapsed(), table_.size()));
  }

  void check_limits() {
    if (options_.node_limit && nodes_ >= options_.node_limit)
      throw Limit_reached{fmt::format("node limit {}", options_.node_limit)};
    if (!solution_.empty() && nodes_ >= improve_node_limit_) throw Limit_reached{"improvement nodes"};
    if ((nodes_ & 255) != 0) return;
    const double t = elapsed();
    if (t > options_.time_limit_seconds) throw Limit_reached{fmt::format("time limit {} s", options_.time_limit_seconds)};
    if (!solution_.empty() && t > improve_until_) throw Limit_reached{"improvement time"};
    if (options_.on_progress) options_.on_progress(nodes_, budget_, t);
    if (options_.progress && t > last_report_ + 2) {
      last_report_ = t;
      options_.progress(fmt::format("search: trying {} hexes, {} nodes, {:.0f} s", budget_, nodes_, t));
    }
  }

  bool try_stored(std::size_t budget, const Canonical_form& form) {
    return try_stored(budget, form, db_, Mesh_store::grown_database) ||
           (known_ && try_stored(budget, form, *known_, Mesh_store::known_meshes));
  }

  bool try_stored(std::size_t budget, const Canonical_form& form, const Mesh_database& db, Mesh_store store) {
    const auto* meshes = db.find(form.code);
    if (!meshes) return false;
    for (const Database_mesh& m : *meshes) {
      if (options_.fewest_hexes && m.hexes.size() > budget) break;
      if (cavity_.hexes().size() + m.hexes.size() > options_.max_hexes) break;
      if (!solution_.empty() && cavity_.hexes().size() + m.hexes.size() >= solution_.size()) break;
      for (std::size_t l = 0; l < form.labellings.size(); ++l) {
        const std::vector<Hex> placed = place_database_mesh(m, form, l, cavity_.vertex_count());
        bool fits = true;
        for (const Hex& h : placed) {
          const std::uint8_t glued = cavity_.cavity_face_mask(h);
          if (!cavity_.fits_placed_hexes(h, glued)) {
            fits = false;
            break;
          }
        }
        if (!fits) continue;
        std::vector<Hex> hexes = cavity_.hexes();
        hexes.insert(hexes.end(), placed.begin(), placed.end());
        // A mesh not kept (not smaller, or not accepted): other placements
        // and meshes of the database may be.
        if (found(std::move(hexes), cavity_.vertex_count() + (m.vertex_count - m.boundary_vertices), store,
                  m.hexes.size()))
          return true;
      }
    }
    return false;
  }

  bool in(const std::vector<Move>& list, const Move& m) const {
    return std::any_of(list.begin(), list.end(), [&](const Move& o) { return o.same_faces(m); });
  }

  // The root move m mapped by an automorphism of the input.
  Move image(const Move& m, const Vertex_map<Vertex_id>& map) const {
    Move r = m;
    for (int i = 0; i < m.face_count; ++i) {
      const Quad& q = cavity_.face(m.faces[static_cast<std::size_t>(i)]);
      r.faces[static_cast<std::size_t>(i)] = cavity_.face_of_edge(map[q[0]], map[q[1]]);
    }
    std::sort(r.faces.begin(), r.faces.begin() + r.face_count);
    return r;
  }

  bool dfs(std::size_t budget, const std::vector<Move>& forbidden, bool root) {
    ++nodes_;
    check_limits();
    const std::size_t quads = cavity_.face_count();
    if (quads == 0) return found(cavity_.hexes(), cavity_.vertex_count(), Mesh_store::none, 0);
    if (options_.fewest_hexes && hex_lower_bound(quads) > budget) return false;
    // Improving: nothing below can beat the mesh in hand.
    if (!solution_.empty() && cavity_.hexes().size() + hex_lower_bound(quads) >= solution_.size()) return false;
    const Canonical_form form = canonical_form(cavity_.alive_faces(), true);
    if (try_stored(budget, form)) return true;
    if (budget == 0) return false;
    const std::u16string key = cavity_state_key(cavity_, form);
    if (const auto it = table_.find(key); it != table_.end() && it->second >= budget) return false;

    std::vector<Move> moves;
    if (options_.fewest_hexes) {
      // A child must leave a cavity the remaining budget - 1 can still fill.
      cavity_.moves(moves, static_cast<int>(4 * (budget - 1) + 2) - static_cast<int>(quads));
      std::erase_if(moves, [&](const Move& m) {
        return 1 + hex_lower_bound(static_cast<std::size_t>(static_cast<long>(quads) + m.face_delta())) > budget;
      });
    } else {
      cavity_.moves(moves, static_cast<int>(cavity_quads_) - static_cast<int>(quads));
    }
    // Shrinking moves first: they lead to the database and to the end soonest.
    std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) { return a.face_delta() < b.face_delta(); });

    const std::uint64_t found_before = solutions_found_;
    std::vector<Move> explored;
    std::vector<Move> child_forbidden;
    for (const Move& m : moves) {
      if (in(forbidden, m)) continue;
      if (root && std::any_of(automorphisms_.begin(), automorphisms_.end(),
                              [&](const auto& a) { return in(explored, image(m, a)); }))
        continue;
      // A solution through an explored sibling and then m, in either order,
      // was looked for in that sibling's subtree.
      child_forbidden.clear();
      for (const Move& f : forbidden)
        if (cavity_.are_independent(f, m)) child_forbidden.push_back(f);
      for (const Move& f : explored)
        if (cavity_.are_independent(f, m)) child_forbidden.push_back(f);
      cavity_.apply(m);
      const bool solved = dfs(budget - 1, child_forbidden, false);
      cavity_.undo();
      if (solved) return true;
      explored.push_back(m);
    }
    // A subtree that held a mesh (kept or not better) has not failed.
    if (solutions_found_ == found_before) remember(key, budget);
    return false;
  }

  // Records a mesh; true ends the search, false (when improving) goes on
  // looking for a smaller one until the improvement time or nodes are up.
  bool found(std::vector<Hex> hexes, std::size_t vertex_count, Mesh_store store, std::size_t stored_hexes) {
    // Counted even when not kept, so that the subtree is not remembered as
    // failed: acceptance depends on the hexes placed on the way there, not
    // only on the cavity.
    ++solutions_found_;
    if (!solution_.empty() && hexes.size() >= solution_.size()) return false;
    if (options_.accept && !options_.accept(hexes, vertex_count)) return false;
    const bool first = solution_.empty();
    solution_ = std::move(hexes);
    solution_vertices_ = vertex_count;
    solution_store_ = store;
    solution_stored_hexes_ = stored_hexes;
    if (options_.fewest_hexes || (!options_.finish_budget && !improving())) return true;
    if (first) {
      improve_until_ = options_.improve_seconds > 0 ? elapsed() + options_.improve_seconds
                                                    : std::numeric_limits<double>::infinity();
      improve_node_limit_ = options_.improve_nodes > 0 ? nodes_ + options_.improve_nodes
                                                       : std::numeric_limits<std::uint64_t>::max();
    }
    return false;
  }

  void remember(const std::u16string& key, std::size_t budget) {
    // The table is a cache: when it would outgrow the memory limit, start afresh.
    const std::size_t bytes = key.size() * sizeof(char16_t) + 64;
    // Half the limit, and at least a MiB, so that a tiny limit still caches.
    if ((table_bytes_ + bytes) / (1024 * 1024) >= std::max<std::size_t>(1, options_.memory_limit_mb / 2)) {
      table_.clear();
      table_bytes_ = 0;
    }
    auto [it, fresh] = table_.try_emplace(key, static_cast<std::uint16_t>(budget));
    if (fresh) {
      table_bytes_ += bytes;
      ++new_states_;
    } else {
      it->second = std::max(it->second, static_cast<std::uint16_t>(budget));
    }
  }

  const Search_options& options_;
  const Mesh_database& db_;
  const Mesh_database* known_;
  Cavity cavity_;
  Clock::time_point start_;
  std::vector<Vertex_map<Vertex_id>> automorphisms_;
  std::unordered_map<std::u16string, std::uint16_t> table_;
  std::size_t table_bytes_ = 0;
  std::uint64_t nodes_ = 0;
  std::size_t budget_ = 0;
  double last_report_ = 0;
  std::vector<Hex> solution_;
  std::size_t solution_vertices_ = 0;
  Mesh_store solution_store_ = Mesh_store::none;
  std::size_t solution_stored_hexes_ = 0;
  std::uint64_t solutions_found_ = 0;
  std::size_t cavity_quads_ = options_.max_cavity_quads;  // the bound on cavities, widened when exhausted
  std::uint64_t new_states_ = 0;                          // cavity states entered into the table
  double improve_until_ = 0;
  std::uint64_t improve_node_limit_ = 0;
};

}  // namespace

Search_result search_hexes(const Quad_surface& surface, const Search_options& options) {
  return search_hexes(surface, options, Mesh_database::builtin());
}

Search_result search_hexes(const Quad_surface& surface, const Search_options& options, const Mesh_database& database) {
  if (!hexability_problems(surface).empty()) {
    Search_result r;
    r.status = Search_result::Status::infeasible;
    r.vertex_count = surface.vertex_count();
    return r;
  }
  return Searcher(surface, options, database).run();
}

}  // namespace hexcomb
