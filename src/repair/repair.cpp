#include "hexcomb/repair/repair.hpp"

#include "hexcomb/kernel/handle_format.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/surface/quad_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace hexcomb {

const char* to_string(Repair_status status) {
  switch (status) {
    case Repair_status::valid: return "valid";
    case Repair_status::unrepairable: return "unrepairable";
    case Repair_status::no_boundary_mesh: return "no_boundary_mesh";
    case Repair_status::stalled: return "stalled";
    case Repair_status::limit: return "limit";
  }
  return "unknown";
}

namespace {

// Rules no pillow can change: pillowing keeps every hex's shape, every face
// multiplicity outside the shrink set, the boundary quads and the topology
// of the domain.
bool pillow_can_remove(Hex_rule rule) {
  switch (rule) {
    case Hex_rule::intersection:
    case Hex_rule::edge_link:
    case Hex_rule::vertex_link:
    case Hex_rule::euler:  // a link defect can also break the Euler count
      return true;
    default:
      return false;
  }
}

std::string describe(const Hex_violation& v) {
  std::string hexes;
  for (Hex_index h : v.hexes) hexes += fmt::format("{}{}", hexes.empty() ? "" : ",", h);
  return fmt::format("{}{}: {}", to_string(v.rule), hexes.empty() ? "" : " (hexes " + hexes + ")", v.detail);
}

struct Boundary_problem {
  Repair_status status;
  std::string reason;
};

// Why the boundary quads bound no valid hex mesh, if they do not.  Vertex ids
// are compacted first (a mesh boundary leaves its interior vertices unused);
// the labels keep the mesh's ids in the messages.
std::optional<Boundary_problem> boundary_problem(const Quad_soup& soup) {
  const Quad_soup compact = compacted(soup);
  try {
    const Quad_surface surface = Quad_surface::from_soup(compact);
    const auto problems = hexability_problems(surface);
    if (!problems.empty())
      return Boundary_problem{Repair_status::no_boundary_mesh,
                              fmt::format("no valid hex mesh has this boundary: {}: {}", to_string(problems.front().rule),
                                          problems.front().detail)};
  } catch (const Surface_error& e) {
    return Boundary_problem{Repair_status::unrepairable,
                            fmt::format("the boundary quads are not a closed surface, and pillowing keeps them: {}",
                                        to_string(e.problem().rule))};
  }
  return std::nullopt;
}

using Shrink_set = std::vector<Hex_index>;

// Shrink sets that separate hexes in conflict: each hex of a violation alone,
// and for each such hex the face-connected set grown from it by adding
// neighbours that conflict with a hex outside the set and with none inside
// (one pillow then separates several pairs, as the paper's cylinder around
// hexes 26, 28, 30 and 32 does); last, the whole mesh (a layer under the
// boundary).
std::vector<Shrink_set> candidates(const Hex_mesh& mesh, const Certificate& cert) {
  const std::size_t n = mesh.hex_count();
  Hex_map<std::vector<Hex_index>> conflicts(n);
  std::vector<Hex_index> bad;
  for (const Hex_violation& v : cert.violations) {
    if (!pillow_can_remove(v.rule)) continue;
    for (Hex_index h : v.hexes)
      if (conflicts.contains(h)) bad.push_back(h);
    for (Hex_index a : v.hexes)
      for (Hex_index b : v.hexes)
        if (a != b && conflicts.contains(a) && conflicts.contains(b)) conflicts[a].push_back(b);
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());

  std::set<Shrink_set> out;
  for (Hex_index h : bad) out.insert({h});
  for (Hex_index seed : bad) {
    Hex_map<bool> in(n, false);
    Shrink_set s{seed};
    in[seed] = true;
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t k = 0; k < s.size() && !grew; ++k)
        for (int f = 0; f < 6 && !grew; ++f) {
          const Dart d = Hex_mesh::dart(s[k], 8 * f);
          const Dart e = mesh.map().alpha(d, 3);
          if (e == d) continue;
          const Hex_index g = Hex_mesh::hex_of(e);
          if (in[g] || conflicts[g].empty()) continue;
          const bool clash = std::any_of(conflicts[g].begin(), conflicts[g].end(), [&](Hex_index x) { return in[x]; });
          const bool separates =
              std::any_of(conflicts[g].begin(), conflicts[g].end(), [&](Hex_index x) { return !in[x]; });
          if (clash || !separates) continue;
          in[g] = true;
          s.push_back(g);
          grew = true;
        }
    }
    if (s.size() > 1) {
      std::sort(s.begin(), s.end());
      out.insert(s);
    }
  }
  out.insert(mesh.hex_indices().to_vector());
  return {out.begin(), out.end()};
}

}  // namespace

Repair_result repair(const Hex_mesh& mesh, const Quad_soup* boundary, const Repair_options& options) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto out_of_time = [&] {
    return std::chrono::duration<double>(clock::now() - start).count() > options.time_limit_seconds;
  };

  Repair_result result;
  result.hexes_before = mesh.hex_count();
  Hex_mesh current = mesh;
  result.certificate = certify(current, boundary);
  if (result.certificate.valid()) {
    result.status = Repair_status::valid;
    result.mesh = std::move(current);
    return result;
  }
  for (const Hex_violation& v : result.certificate.violations)
    if (v.rule == Hex_rule::hex_structure) {
      result.status = Repair_status::unrepairable;
      result.reason = "a malformed hex cannot be repaired: " + describe(v);
      return result;
    }
  if (auto problem = boundary_problem(boundary ? *boundary : mesh.boundary())) {
    result.status = problem->status;
    result.reason = std::move(problem->reason);
    return result;
  }

  while (true) {
    const Certificate& cert = result.certificate;
    if (cert.valid()) {
      result.status = Repair_status::valid;
      result.mesh = std::move(current);
      return result;
    }
    for (const Hex_violation& v : cert.violations)
      if (!pillow_can_remove(v.rule)) {
        result.status = Repair_status::unrepairable;
        result.reason = "pillowing cannot remove this violation: " + describe(v);
        return result;
      }
    if (result.steps.size() >= options.max_pillows) {
      result.status = Repair_status::limit;
      result.reason = fmt::format("{} pillows inserted (the limit), {} violations remain; first: {}",
                                  result.steps.size(), cert.violation_count, describe(cert.violations.front()));
      return result;
    }

    // The candidate removing the most violations per inserted hex wins.
    std::optional<Hex_mesh> best;
    Pillow_step best_step;
    Certificate best_cert;
    double best_score = 0.0;
    std::size_t tried = 0;
    bool too_big = false;
    for (const Shrink_set& s : candidates(current, cert)) {
      if (tried >= options.max_candidates) break;
      if (out_of_time()) {
        result.status = Repair_status::limit;
        result.reason = fmt::format("time limit of {} s reached, {} violations remain", options.time_limit_seconds,
                                    cert.violation_count);
        return result;
      }
      if (!is_pillowable(current, s)) continue;
      ++tried;
      Hex_mesh next = pillow(current, s);
      if (next.hex_count() > options.max_hexes) {
        too_big = true;
        continue;
      }
      Certificate c = certify(next, boundary);
      if (c.violation_count >= cert.violation_count) continue;
      const std::size_t added = next.hex_count() - current.hex_count();
      const double score = static_cast<double>(cert.violation_count - c.violation_count) / static_cast<double>(added);
      if (!best || score > best_score) {
        best_score = score;
        best_step = {s, added, cert.violation_count, c.violation_count};
        best_cert = std::move(c);
        best = std::move(next);
      }
    }
    if (!best && too_big) {
      result.status = Repair_status::limit;
      result.reason = fmt::format("every pillow that helps would exceed {} hexes; {} violations remain",
                                  options.max_hexes, cert.violation_count);
      return result;
    }
    if (!best) {
      result.status = Repair_status::stalled;
      result.reason = fmt::format("no pillow reduces the {} remaining violations; first: {}", cert.violation_count,
                                  describe(cert.violations.front()));
      return result;
    }
    result.steps.push_back(std::move(best_step));
    if (options.on_step) options.on_step(result.steps.back());
    current = std::move(*best);
    result.certificate = std::move(best_cert);
  }
}

}  // namespace hexcomb
