// Fixture: the mesher uses geometry and the strategy's internal headers.
#include "../strategy/cavity.hpp"
#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/strategy/search.hpp"
