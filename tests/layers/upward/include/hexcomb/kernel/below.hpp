// Fixture: the kernel uses no other layer.
#pragma once
#include <vector>
#include "hexcomb/kernel/gmap.hpp"
