#include "memory_limit.hpp"

#include <malloc.h>

#include <algorithm>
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

// Every replaceable form is defined here, not only the two that libstdc++'s
// own array and nothrow forms call: a sanitizer runtime defines every form
// itself, and with only some of them replaced a block from one of its forms
// would be freed by one of these (a mismatch).  With all of them here the
// sanitizer's forms are not used at all: it still checks the malloc and free
// underneath, not new/delete pairing, and its malloc_usable_size is the size
// asked for, which counts the same.  Alignment beyond the default goes
// through aligned_alloc.
namespace {

// One allocation, retried through the new-handler as the standard asks of a
// replacement; null when there is none left to try.
template <class Allocate>
void* with_new_handler(Allocate allocate) {
  for (;;) {
    if (void* p = allocate()) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) return nullptr;
    handler();
  }
}

void* counted(void* p) {
  using namespace hexcomb::cli;
  if (p == nullptr) throw std::bad_alloc();
  const std::size_t n = malloc_usable_size(p);
  if (heap_in_use.fetch_add(n, std::memory_order_relaxed) + n > heap_limit_bytes.load(std::memory_order_relaxed)) {
    heap_in_use.fetch_sub(n, std::memory_order_relaxed);
    std::free(p);
    throw std::bad_alloc();
  }
  return p;
}

void uncounted(void* p) noexcept {
  if (p == nullptr) return;
  hexcomb::cli::heap_in_use.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
  std::free(p);
}

void* allocate(std::size_t size) {
  return counted(with_new_handler([&] { return std::malloc(size == 0 ? 1 : size); }));
}

void* allocate(std::size_t size, std::align_val_t align) {
  const auto a = static_cast<std::size_t>(align);
  if (size > std::numeric_limits<std::size_t>::max() - a) throw std::bad_alloc();
  // aligned_alloc wants a size that is a non-zero multiple of the alignment.
  const std::size_t rounded = std::max(a, (size + a - 1) / a * a);
  return counted(with_new_handler([&] { return std::aligned_alloc(a, rounded); }));
}

template <class... Align>
void* allocate_nothrow(std::size_t size, Align... align) noexcept {
  try {
    return allocate(size, align...);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate_nothrow(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate_nothrow(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate(size, a); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate_nothrow(size, a); }
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept { return allocate_nothrow(size, a); }

void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { uncounted(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { uncounted(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { uncounted(p); }
