// --memory-limit: a cap on the heap the program allocates through operator
// new, which every container of the library uses.  Past it, operator new
// throws std::bad_alloc, which main reports as exit 5, rule "memory limit".
// A cap on the address space (setrlimit RLIMIT_AS) would also count the
// mapped libraries and the allocator's reservations, so small limits would
// mean nothing definite, and it cannot run under AddressSanitizer, which
// reserves terabytes of address space.
#pragma once

#include <cstddef>

namespace hexcomb::cli {

void limit_heap(std::size_t bytes);

}  // namespace hexcomb::cli
