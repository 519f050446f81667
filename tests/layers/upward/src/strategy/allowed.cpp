// Fixture: what strategy may use.
#include "cavity.hpp"
#include "hexcomb/kernel/gmap.hpp"
#include "hexcomb/repair/pillow.hpp"
#include "hexcomb/volume/hex_mesh.hpp"
