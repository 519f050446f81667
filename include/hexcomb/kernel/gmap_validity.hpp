// The report of Gmap::validity(): which axiom of a G-map failed and where.
#pragma once

#include "hexcomb/kernel/dart.hpp"

#include <string>

namespace hexcomb {

enum class Gmap_rule {
  none,           // every rule holds
  dart_range,     // alpha_i(d) is not a dart of the map
  involution,     // alpha_i(alpha_i(d)) != d
  commutation,    // alpha_i alpha_j is not an involution for some j >= i + 2
};

struct Gmap_validity {
  Gmap_rule rule = Gmap_rule::none;
  Dart dart{};             // the first dart found breaking the rule
  int i = -1;              // the involution(s) involved
  int j = -1;

  bool ok() const { return rule == Gmap_rule::none; }
  // One line naming the rule, the dart and the involutions.
  std::string message() const;
};

const char* to_string(Gmap_rule rule);

}  // namespace hexcomb
