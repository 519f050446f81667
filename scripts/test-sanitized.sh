#!/usr/bin/env bash
# The default test suite once more, built with clang 14 and AddressSanitizer
# + UndefinedBehaviorSanitizer (CI runs it after the fuzzers, in their build
# tree, so the instrumented library is compiled once for both).  Without
# clang it builds with g++'s sanitizers instead.  It is not the closing
# ctest of CI: scripts/test.sh runs last.
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=${SANITIZE_BUILD_DIR:-build-sanitize}
CLANG=${CLANG:-clang++-14}
if command -v "$CLANG" > /dev/null; then
  CXX=$CLANG cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXCOMB_LIBFUZZER=ON -DHEXCOMB_SANITIZE=ON > /dev/null
else
  echo "sanitized suite: $CLANG not found, building with g++'s sanitizers"
  cmake -S . -B "$BUILD-gcc" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXCOMB_SANITIZE=ON > /dev/null
  BUILD=$BUILD-gcc
fi
cmake --build "$BUILD" -j"$(nproc)"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1
ctest --test-dir "$BUILD" -j"$(nproc)" -LE long --output-on-failure --timeout 1800
