// Fixture: a folder that is no layer of the table.
#include "hexcomb/kernel/gmap.hpp"
