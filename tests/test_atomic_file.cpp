// io::write_atomically: all or nothing, through symbolic links, never over a
// file this user may not write, and no temporary file left by a failure or
// by a signal during the write.
#include "scratch.hpp"

#include "hexcomb/io/atomic_file.hpp"

#include <doctest/doctest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

using namespace hexcomb;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test case.
fs::path scratch(const std::string& name) {
  const fs::path dir = test::scratch_dir("atomic_file/" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string content(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

auto writes(const std::string& text) {
  return [text](std::ostream& out) { out << text; };
}

}  // namespace

TEST_CASE("a new file gets the content and the mode a new file gets") {
  const fs::path dir = scratch("new");
  io::write_atomically((dir / "out.txt").string(), writes("mesh"));
  CHECK(content(dir / "out.txt") == "mesh");
  const mode_t mask = umask(0);
  umask(mask);
  CHECK(mode_of(dir / "out.txt") == (0666u & ~mask));
  CHECK(files_in(dir) == 1);
}

TEST_CASE("a failing writer leaves an existing file as it was and no temporary file") {
  const fs::path dir = scratch("failing");
  io::write_atomically((dir / "absent.txt").string(), writes("x"));  // the directory takes files
  fs::remove(dir / "absent.txt");
  auto failing = [](std::ostream& out) {
    out << "partial";
    throw std::runtime_error("the mesh could not be written");
  };
  CHECK_THROWS_AS(io::write_atomically((dir / "absent.txt").string(), failing), std::runtime_error);
  CHECK(files_in(dir) == 0);
  put(dir / "kept.txt", "old");
  CHECK_THROWS_AS(io::write_atomically((dir / "kept.txt").string(), failing), std::runtime_error);
  CHECK(content(dir / "kept.txt") == "old");
  CHECK(files_in(dir) == 1);
}

TEST_CASE("a replaced file keeps its mode bits") {
  const fs::path dir = scratch("mode");
  put(dir / "out.txt", "old");
  fs::permissions(dir / "out.txt", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  io::write_atomically((dir / "out.txt").string(), writes("new"));
  CHECK(content(dir / "out.txt") == "new");
  CHECK(mode_of(dir / "out.txt") == 0640u);
}

TEST_CASE("a read-only file is not replaced, whoever runs the test (root included)") {
  const fs::path dir = scratch("read_only");
  put(dir / "out.txt", "old");
  fs::permissions(dir / "out.txt", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  CHECK_THROWS_WITH_AS(io::write_atomically((dir / "out.txt").string(), writes("new")),
                       ((dir / "out.txt").string() + ": cannot write: the existing file is read-only; not replaced").c_str(),
                       io::Output_error);
  CHECK_THROWS_AS(io::check_writable((dir / "out.txt").string()), io::Output_error);
  CHECK(content(dir / "out.txt") == "old");
  CHECK(files_in(dir) == 1);
}

TEST_CASE("what is not a regular file is not replaced; a missing directory is found before writing") {
  const fs::path dir = scratch("not_regular");
  fs::create_directory(dir / "sub.vtk");
  CHECK_THROWS_AS(io::write_atomically((dir / "sub.vtk").string(), writes("x")), io::Output_error);
  CHECK(fs::is_directory(dir / "sub.vtk"));
  fs::create_symlink("/dev/null", dir / "null.vtk");
  CHECK_THROWS_AS(io::check_writable((dir / "null.vtk").string()), io::Output_error);
  CHECK_THROWS_AS(io::check_writable((dir / "missing" / "out.vtk").string()), io::Output_error);
  io::check_writable((dir / "out.vtk").string());
  CHECK(files_in(dir) == 2);  // the probe left nothing
}

TEST_CASE("a symbolic link stays a link; its target, existing or not, gets the content") {
  const fs::path dir = scratch("links");
  fs::create_directory(dir / "real");
  put(dir / "real" / "target.txt", "old");
  fs::create_symlink("real/target.txt", dir / "link.txt");
  fs::create_symlink("link.txt", dir / "link_to_link.txt");
  io::write_atomically((dir / "link_to_link.txt").string(), writes("new"));
  CHECK(fs::is_symlink(dir / "link.txt"));
  CHECK(fs::is_symlink(dir / "link_to_link.txt"));
  CHECK(content(dir / "real" / "target.txt") == "new");
  CHECK(files_in(dir / "real") == 1);  // the temporary file was beside the target
  fs::create_symlink("real/created.txt", dir / "dangling.txt");
  CHECK(io::output_target((dir / "dangling.txt").string()) == dir / "real/created.txt");
  io::write_atomically((dir / "dangling.txt").string(), writes("made"));
  CHECK(fs::is_symlink(dir / "dangling.txt"));
  CHECK(content(dir / "real" / "created.txt") == "made");
}

TEST_CASE("a signal during the write removes the temporary file, then ends the process by that signal") {
  const fs::path dir = scratch("signal");
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // A shell may start the test with SIGINT or SIGHUP ignored, and an
      // ignored signal stays ignored: the default action is what is tested.
      std::signal(sig, SIG_DFL);
      io::write_atomically((dir / "out.txt").string(), [sig](std::ostream& out) {
        out << "partial" << std::flush;
        std::raise(sig);
      });
      _exit(0);  // not reached: the signal ends the child
    }
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(files_in(dir) == 0);
  }
}

namespace {
extern "C" void exit_seven(int) { _exit(7); }
}  // namespace

TEST_CASE("a signal during the write reaches the program's own handler after the temporary file is removed") {
  const fs::path dir = scratch("own_handler");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGINT, exit_seven);
    io::write_atomically((dir / "out.txt").string(), [](std::ostream& out) {
      out << "partial" << std::flush;
      std::raise(SIGINT);
    });
    _exit(0);  // not reached: the program's handler exits with 7
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 7);
  CHECK(files_in(dir) == 0);
}
