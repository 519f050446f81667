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
    case Gmap_rule::dart_range: return fmt::format("alpha_{} of dart {} is not a dart of the map", i, dart.index());
    case Gmap_rule::involution: return fmt::format("alpha_{} is not an involution at dart {}", i, dart.index());
    case Gmap_rule::commutation:
      return fmt::format("alpha_{} alpha_{} is not an involution at dart {}", i, j, dart.index());
  }
  return "unknown rule";
}

template <int D>
bool Gmap<D>::match_orbits(Dart d1, Dart d2, Alpha_set s, int i,
                           std::vector<std::pair<Dart, Dart>>& pairs) const {
  pairs.clear();
  if (!is_dart(d1) || !is_dart(d2)) return false;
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
std::pair<Dart_map<std::uint32_t>, std::size_t> Gmap<D>::orbit_labels(Alpha_set s) const {
  return hexcomb::orbit_labels(number_of_darts(), Alpha_step{this, s});
}

template <int D>
std::optional<Dart_map<std::int8_t>> Gmap<D>::orientation() const {
  // Two-colour darts so that every non-free alpha changes the colour.
  bool orientable = true;
  Dart_map<std::int8_t> colour = two_colouring(
      number_of_darts(),
      [&](Dart d, auto&& emit) {
        for (int i = 0; i <= D; ++i)
          if (!is_free(d, i)) emit(alpha(d, i), true);
      },
      [&](Dart) { orientable = false; });
  if (!orientable) return std::nullopt;
  return colour;
}

template <int D>
Gmap_validity Gmap<D>::validity() const {
  for (Dart d : darts())
    for (int i = 0; i <= D; ++i) {
      const Dart e = alpha(d, i);
      if (!is_dart(e)) return {Gmap_rule::dart_range, d, i, -1};
      if (alpha(e, i) != d) return {Gmap_rule::involution, d, i, -1};
    }
  for (Dart d : darts())
    for (int i = 0; i <= D; ++i)
      for (int j = i + 2; j <= D; ++j)
        if (alpha(d, i, j, i, j) != d) return {Gmap_rule::commutation, d, i, j};
  return {};
}

template class Gmap<1>;
template class Gmap<2>;
template class Gmap<3>;

}  // namespace hexcomb
