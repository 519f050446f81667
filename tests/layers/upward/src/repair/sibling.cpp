// Fixture: repair using its sibling geometry.
#include "hexcomb/repair/pillow.hpp"

#include "hexcomb/volume/hex_mesh.hpp"
#include <hexcomb/geometry/embedding.hpp>
