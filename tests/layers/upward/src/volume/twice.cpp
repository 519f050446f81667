// Fixture: the same upward include twice, both reported.
#include "hexcomb/strategy/search.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/strategy/search.hpp"
