#include "memory_limit.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>

namespace hexcomb::cli {
namespace {
std::atomic<std::size_t> heap_in_use{0};
std::atomic<std::size_t> heap_limit_bytes{std::numeric_limits<std::size_t>::max()};
}  // namespace

Heap_cap::Heap_cap(std::optional<std::size_t> mib) {
  if (mib) heap_limit_bytes.store(*mib << 20, std::memory_order_relaxed);
}

void Heap_cap::release() { heap_limit_bytes.store(std::numeric_limits<std::size_t>::max(), std::memory_order_relaxed); }

}  // namespace hexcomb::cli

// libstdc++'s array, nothrow and sized forms call these two.
void* operator new(std::size_t size) {
  using namespace hexcomb::cli;
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  const std::size_t n = malloc_usable_size(p);
  if (heap_in_use.fetch_add(n, std::memory_order_relaxed) + n > heap_limit_bytes.load(std::memory_order_relaxed)) {
    heap_in_use.fetch_sub(n, std::memory_order_relaxed);
    std::free(p);
    throw std::bad_alloc();
  }
  return p;
}

void operator delete(void* p) noexcept {
  if (p == nullptr) return;
  hexcomb::cli::heap_in_use.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
