// Fixture: volume reaching up into strategy.
#pragma once
#include "hexcomb/strategy/search.hpp"
#include "hexcomb/volume/hex_mesh.hpp"
