// Scratch files of the tests: one folder per name under the build tree
// (HEXCOMB_TEST_SCRATCH_DIR, set by tests/CMakeLists.txt), so that nothing
// lands in the sources or in a shared /tmp, from whatever directory a test
// program is run.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace hexcomb::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(HEXCOMB_TEST_SCRATCH_DIR) / name;
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes bytes as they are to dir/name; returns the path.
inline std::string write_file(const std::filesystem::path& dir, const std::string& name, const std::string& bytes) {
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

}  // namespace hexcomb::test
