// --memory-limit: a cap on the heap the program allocates through operator
// new, which every container of the library uses.  Past it, operator new
// throws std::bad_alloc, which main reports as exit 5, rule "memory limit".
// A cap on the address space (setrlimit RLIMIT_AS) would also count the
// mapped libraries and the allocator's reservations, so small limits would
// mean nothing definite, and it cannot run under AddressSanitizer, which
// reserves terabytes of address space.
#pragma once

#include <cstddef>
#include <optional>

namespace hexcomb::cli {

// Caps the heap at that many MiB (none: no cap) from construction until
// release() or destruction, which frees the cap also while an exception
// unwinds, so that reporting the failure is never starved.
class Heap_cap {
 public:
  explicit Heap_cap(std::optional<std::size_t> mib);
  ~Heap_cap() { release(); }
  Heap_cap(const Heap_cap&) = delete;
  Heap_cap& operator=(const Heap_cap&) = delete;
  void release();
};

}  // namespace hexcomb::cli
