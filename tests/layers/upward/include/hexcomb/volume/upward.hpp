// Fixture: volume reaching up into strategy.
#pragma once
#include "hexcomb/volume/hex_mesh.hpp"
#include "hexcomb/strategy/search.hpp"
