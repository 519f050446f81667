// Fixture: a strategy reaching for coordinates (strategies are combinatorial).
#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/strategy/search.hpp"
