// HEXCOMB_ASSERT: the kernel's checks of its callers on hot paths (a dart or
// an involution index out of range, a mark not reserved), compiled in debug
// builds (no NDEBUG) and in the sanitized build (HEXCOMB_SANITIZE defines
// HEXCOMB_ASSERTIONS for every target), out of release builds.
//
// A failed check throws std::logic_error, as sew does for darts that are not
// sewable, rather than aborting: a misuse is a programming error either way,
// but a throw names the check and its place, unwinds through the CLI's
// error report, and can be tested (tests/test_gmap.cpp) in the build that
// has the checks.
#pragma once

#include <stdexcept>
#include <string>

#if !defined(NDEBUG) && !defined(HEXCOMB_ASSERTIONS)
#define HEXCOMB_ASSERTIONS 1
#endif

namespace hexcomb {

#if defined(HEXCOMB_ASSERTIONS)
inline constexpr bool assertions_enabled = true;
#else
inline constexpr bool assertions_enabled = false;
#endif

namespace detail {
[[noreturn]] inline void assertion_failed(const char* condition, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": hexcomb assertion failed: " + condition);
}
}  // namespace detail

}  // namespace hexcomb

#if defined(HEXCOMB_ASSERTIONS)
#define HEXCOMB_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : ::hexcomb::detail::assertion_failed(#condition, __FILE__, __LINE__))
#else
#define HEXCOMB_ASSERT(condition) static_cast<void>(0)
#endif
