// Fixture: io reaching a strategy internal by a relative path.
#include "text_out.hpp"
#include "../strategy/cavity.hpp"
