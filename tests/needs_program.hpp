// Tests that need an outside program (gmsh as an independent reader and
// quality checker).  Without it a test prints "hexcomb-test-skipped:" and returns;
// ctest reports every test whose output holds the marker as skipped
// (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt), so a missing program
// never passes for a check that ran.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

namespace hexcomb::test {

inline bool needs_program(const std::string& program) {
  if (std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0) return true;
  std::cout << "hexcomb-test-skipped: " << program << " is not installed\n";
  return false;
}

}  // namespace hexcomb::test
