// Fixture: a strategy reaching for coordinates (strategies are combinatorial).
#include "hexcomb/strategy/search.hpp"
#include "hexcomb/geometry/embedding.hpp"
