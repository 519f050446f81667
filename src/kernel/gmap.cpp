#include "hexcomb/kernel/gmap.hpp"

#include <fmt/format.h>

#include <unordered_map>

namespace hexcomb {

const char* to_string(Gmap_rule rule) {
  switch (rule) {
    case Gmap_rule::none: return "valid";
    case Gmap_rule::dart_range: return "dart out of range";
    case Gmap_rule::involution: return "involution";
    case Gmap_rule::commutation: return "commutation";
  }
  return "unknown";
}

std::string Gmap_validity::message() const {
  switch (rule) {
    case Gmap_rule::none: return "valid G-map";
    case Gmap_rule::dart_range:
      return fmt::format("alpha_{} of dart {} is not a dart of the map", i, dart);
    case Gmap_rule::involution:
      return fmt::format("alpha_{} is not an involution at dart {}", i, dart);
    case Gmap_rule::commutation:
      return fmt::format("alpha_{} alpha_{} is not an involution at dart {}", i, j, dart);
  }
  return "unknown rule";
}

template <int D>
bool Gmap<D>::match_orbits(Dart d1, Dart d2, Alpha_set s, int i,
                           std::vector<std::pair<Dart, Dart>>& pairs) const {
  pairs.clear();
  if (d1 >= number_of_darts() || d2 >= number_of_darts()) return false;
  // Walk both orbits in lockstep: the partner of alpha_j(a) must be alpha_j(b).
  std::unordered_map<Dart, Dart> partner;
  std::unordered_map<Dart, Dart> partner_of_image;
  auto bind = [&](Dart a, Dart b) {
    auto [it, fresh] = partner.emplace(a, b);
    if (!fresh) return it->second == b;
    auto [jt, fresh2] = partner_of_image.emplace(b, a);
    if (!fresh2) return false;  // two darts mapped onto one: not a bijection
    pairs.emplace_back(a, b);
    return true;
  };
  if (!bind(d1, d2)) return false;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [a, b] = pairs[k];
    if (!is_free(a, i) || !is_free(b, i)) return false;
    for (int j = 0; j <= D; ++j)
      if ((s & (1u << j)) && !bind(alpha(a, j), alpha(b, j))) return false;
  }
  // Sewing an orbit onto itself would make alpha_i fix or swap inside it in a
  // way that breaks the involution rules (e.g. a dart sewn to two partners).
  for (const auto& [a, b] : pairs)
    if (a == b || (partner.count(b) && partner.at(b) != a)) return false;
  return true;
}

template <int D>
std::pair<std::vector<std::uint32_t>, std::size_t> Gmap<D>::orbit_labels(Alpha_set s) const {
  constexpr std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> label(number_of_darts(), unset);
  std::vector<Dart> queue;
  std::uint32_t next = 0;
  for (Dart d = 0; d < number_of_darts(); ++d) {
    if (label[d] != unset) continue;
    label[d] = next;
    queue.assign(1, d);
    for (std::size_t k = 0; k < queue.size(); ++k)
      for (int i = 0; i <= D; ++i)
        if (s & (1u << i)) {
          const Dart n = alpha(queue[k], i);
          if (label[n] == unset) {
            label[n] = next;
            queue.push_back(n);
          }
        }
    ++next;
  }
  return {std::move(label), next};
}

template <int D>
std::optional<std::vector<std::int8_t>> Gmap<D>::orientation() const {
  // Two-colour darts so that every non-free alpha changes the colour.
  std::vector<std::int8_t> colour(number_of_darts(), -1);
  std::vector<Dart> queue;
  for (Dart d = 0; d < number_of_darts(); ++d) {
    if (colour[d] >= 0) continue;
    colour[d] = 0;
    queue.assign(1, d);
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const Dart e = queue[k];
      for (int i = 0; i <= D; ++i) {
        const Dart n = alpha(e, i);
        if (n == e) continue;
        if (colour[n] < 0) {
          colour[n] = static_cast<std::int8_t>(1 - colour[e]);
          queue.push_back(n);
        } else if (colour[n] == colour[e]) {
          return std::nullopt;
        }
      }
    }
  }
  return colour;
}

template <int D>
Gmap_validity Gmap<D>::validity() const {
  const std::size_t n = number_of_darts();
  for (Dart d = 0; d < n; ++d)
    for (int i = 0; i <= D; ++i) {
      const Dart e = alpha(d, i);
      if (e >= n) return {Gmap_rule::dart_range, d, i, -1};
      if (alpha(e, i) != d) return {Gmap_rule::involution, d, i, -1};
    }
  for (Dart d = 0; d < n; ++d)
    for (int i = 0; i <= D; ++i)
      for (int j = i + 2; j <= D; ++j)
        if (alpha(d, i, j, i, j) != d) return {Gmap_rule::commutation, d, i, j};
  return {};
}

template class Gmap<1>;
template class Gmap<2>;
template class Gmap<3>;

}  // namespace hexcomb
