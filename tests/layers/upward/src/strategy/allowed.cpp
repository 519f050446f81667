// Fixture: what strategy may use.
#include "cavity.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/geometry/embedding.hpp"
#include "hexcomb/kernel/gmap.hpp"
