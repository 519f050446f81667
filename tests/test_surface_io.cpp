// Surface readers: every format gives the same cube, with its coordinates;
// hostile input (NaN, endless streams, directories, NUL bytes) is refused
// with a rule and a line.
#include "corpus_path.hpp"
#include "scratch.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/corpus_text.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/surface/quad_surface.hpp"

#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace hexcomb;
using test::corpus;

namespace {
const std::vector<Quad> cube_quads = {make_quad({0, 3, 2, 1}), make_quad({4, 5, 6, 7}), make_quad({0, 1, 5, 4}),
                                      make_quad({1, 2, 6, 5}), make_quad({2, 3, 7, 6}), make_quad({3, 0, 4, 7})};
}

TEST_CASE("every surface format reads the unit cube with the same quads and vertex ids") {
  for (const char* file : {"io/cube.off", "io/cube_polydata.vtk", "io/cube_ugrid.vtk", "io/cube_ugrid51.vtk",
                           "io/cube_binary.vtk", "io/cube_v22.msh", "io/cube_v41.msh", "io/cube.txt.gz",
                           "io/cube_negative.obj"}) {
    INFO(std::string(file));
    const Quad_soup soup = io::read_surface(corpus(file));
    CHECK(soup.quads.values() == cube_quads);
    CHECK(soup.vertex_count == 8);
    if (soup.has_points()) {
      CHECK(soup.points.size() == 8);
      CHECK(soup.points[Vertex_id{6}] == Point{1, 1, 1});
    }
    CHECK(Quad_surface::from_soup(soup).euler_characteristic() == 2);
  }
}

TEST_CASE("the corpus cube reads the same from OBJ and text") {
  const Quad_soup obj = io::read_surface(corpus("named/cube.obj"));
  const Quad_soup txt = io::read_surface(corpus("named/cube.txt"));
  CHECK(obj.quads == txt.quads);
  CHECK(obj.points.size() == 8);
}

TEST_CASE("non-quad faces are refused with the rule and the line") {
  for (const char* file : {"io/cube_triangle.msh", "io/cube_triangle.obj"}) {
    INFO(std::string(file));
    try {
      io::read_surface(corpus(file));
      FAIL("accepted a triangle");
    } catch (const io::Input_error& e) {
      CHECK(e.rule() == "not a quad");
      CHECK(e.line() > 0);
    }
  }
}

TEST_CASE("a multi-mesh corpus file yields one soup per block, with names and lines") {
  const auto all = io::read_surfaces(corpus("quadrangulations/q3c_F10.txt"));
  REQUIRE(all.size() == 3);
  CHECK(all[0].name == "plantri-q-F10-000001");
  CHECK(all[1].quad_line[Quad_index(0)] == 14);  // header, 10 quads, blank line, header, then this quad
}

TEST_CASE("written surfaces read back identically (corpus text, OBJ, OFF)") {
  const Quad_soup pyramid = io::read_surface(corpus("named/schneiders_pyramid.obj"));
  const auto dir = std::filesystem::temp_directory_path() / "hexcomb_surface_io";
  std::filesystem::create_directories(dir);
  for (const char* ext : {".txt", ".obj", ".off"}) {
    const std::string path = (dir / (std::string("pyramid") + ext)).string();
    io::write_surface(path, pyramid);
    const Quad_soup back = io::read_surface(path);
    CHECK(back.quads == pyramid.quads);
    CHECK(back.vertex_count == pyramid.vertex_count);
    if (std::string(ext) != ".txt") CHECK(back.points == pyramid.points);
  }
  CHECK_THROWS_AS(io::write_surface((dir / "pyramid.stl").string(), pyramid), io::Output_error);
  // A compressed name would get uncompressed text: refused, nothing written.
  CHECK_THROWS_AS(io::write_surface((dir / "pyramid.obj.gz").string(), pyramid), io::Output_error);
  CHECK_FALSE(std::filesystem::exists(dir / "pyramid.obj.gz"));
  CHECK_FALSE(std::filesystem::exists(dir / "pyramid.stl"));
}

namespace {

// The rule and line of the Input_error reading path gives ("accepted" when none).
std::pair<std::string, std::size_t> refusal(const std::string& path, const io::Read_options& options = {}) {
  try {
    io::read_surfaces(path, options);
  } catch (const io::Input_error& e) {
    return {e.rule(), e.line()};
  }
  return {"accepted", 0};
}

std::filesystem::path scratch() { return test::scratch_dir("surface_io"); }
std::string write_bytes(const std::string& name, const std::string& bytes) {
  return test::write_file(scratch(), name, bytes);
}

}  // namespace

TEST_CASE("a UTF-8 byte order mark at the start is skipped in every text surface format") {
  for (const auto& files : {std::pair{"io/bom_cube.txt", "named/cube.txt"}, {"io/bom_cube.obj", "named/cube.obj"},
                             {"io/bom_cube.off", "io/cube.off"}, {"io/bom_cube.vtk", "io/cube_ugrid.vtk"},
                             {"io/bom_cube.msh", "io/cube_v41.msh"}}) {
    // Not a structured binding: clang 14 cannot capture those in INFO.
    const char* with_bom = files.first;
    const char* plain = files.second;
    INFO(std::string(with_bom));
    const Quad_soup a = io::read_surface(corpus(with_bom));
    const Quad_soup b = io::read_surface(corpus(plain));
    CHECK(a.quads == b.quads);
    CHECK(a.points == b.points);
    CHECK(a.vertex_count == 8);
  }
}

TEST_CASE("NaN, infinite and overflowing coordinates are refused with the rule and the line, in text and binary") {
  for (const auto& at : {std::pair{"invalid/nan_coordinate.obj", 4}, {"invalid/overflow_coordinate.obj", 4},
                         {"invalid/inf_coordinate.off", 10}, {"invalid/nan_coordinate.vtk", 6},
                         {"invalid/nan_coordinate_binary.vtk", 5}, {"invalid/inf_coordinate.msh", 7}}) {
    const char* file = at.first;
    const int line = at.second;
    INFO(std::string(file));
    CHECK(refusal(corpus(file)) == std::pair{std::string("non-finite coordinate"), std::size_t(line)});
  }
}

TEST_CASE("a literal out of a double's range is judged by its value, not by its exponent's sign") {
  // 1 followed by 700 zeros, times 1e-10, is 1e690: too large, although the
  // exponent is negative; 0.(700 zeros)1 times 1e10 is tiny and reads as 0.
  const std::string cube = "v 0 0 0\nv 0 0 1\nv 0 1 0\nv 0 1 1\nv 1 0 0\nv 1 0 1\nv 1 1 0\nv 1 1 1\n"
                           "f 2 4 3 1\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
  const std::string huge = "1" + std::string(700, '0') + "e-10";
  const std::string tiny = "0." + std::string(700, '0') + "1e+10";
  CHECK(refusal(write_bytes("huge_mantissa.obj", "v 0 0 " + huge + "\n" + cube)) ==
        std::pair{std::string("non-finite coordinate"), std::size_t{1}});
  const Quad_soup read = io::read_surface(write_bytes("tiny_mantissa.obj", "v 0 0 " + tiny + "\n" + cube));
  CHECK(read.points[Vertex_id{0}][2] == 0.0);
}

TEST_CASE("an endless stream of zeros (/dev/zero) is binary data on line 1, not a hang") {
  const auto zero = scratch() / "zero.obj";
  std::filesystem::remove(zero);
  std::filesystem::create_symlink("/dev/zero", zero);
  CHECK(refusal(zero.string()) == std::pair{std::string("binary data in a text file"), std::size_t{1}});
  try {
    io::read_surfaces(write_bytes("nul.obj", std::string("v 0 0 0\nv 0 0") + '\0' + " 1\n"));
    FAIL("accepted a NUL byte");
  } catch (const io::Input_error& e) {
    CHECK(e.line() == 2);
    CHECK(e.detail() == "a NUL byte at column 6");
  }
}

TEST_CASE("Read_options caps the line length and the input size, decompressed bytes counted") {
  io::Read_options options;
  options.max_line_bytes = 1000;
  const std::string at_cap = write_bytes("at_cap.obj", "# cube\n#" + std::string(999, 'x') + "\n");
  const std::string past_cap = write_bytes("past_cap.obj", "# cube\n#" + std::string(1000, 'x') + "\n");
  CHECK(refusal(at_cap, options) == std::pair{std::string("accepted"), std::size_t{0}});
  CHECK(refusal(past_cap, options) == std::pair{std::string("line too long"), std::size_t{2}});
  CHECK(io::Read_options{}.max_line_bytes == std::size_t{256} << 20);
  CHECK(io::Read_options{}.max_input_bytes == std::uint64_t{1} << 30);

  const auto cube_size = std::filesystem::file_size(corpus("named/cube.obj"));
  options = {};
  options.max_input_bytes = cube_size;
  CHECK(io::read_surface(corpus("named/cube.obj"), 0, options).quads.size() == 6);
  options.max_input_bytes = cube_size - 1;
  CHECK(refusal(corpus("named/cube.obj"), options).first == "input too large");
  // 8 KiB of gzip holding 8 MiB of blank lines: read whole by default, stopped
  // at a 1 MiB cap (a gzip bomb stops the same way at the default 1 GiB).
  CHECK(io::read_surfaces(corpus("io/blank_lines_8MiB.txt.gz")).empty());
  options.max_input_bytes = std::uint64_t{1} << 20;
  CHECK(refusal(corpus("io/blank_lines_8MiB.txt.gz"), options) == std::pair{std::string("input too large"), std::size_t{1048577}});
}

TEST_CASE("a directory is refused as a directory, not as a failed decompression") {
  const auto dir = scratch() / "folder.obj";
  std::filesystem::create_directories(dir);
  CHECK(refusal(dir.string()) == std::pair{std::string("is a directory"), std::size_t{0}});
}

TEST_CASE("non-UTF-8 bytes and long tokens are quoted in messages, long ones cut to 40 bytes") {
  try {
    io::read_surfaces(write_bytes("latin1.obj", "v 0 \xe9\xff 0\n"));
    FAIL("accepted a non-number");
  } catch (const io::Input_error& e) {
    CHECK(e.rule() == "expected a number");
    CHECK(e.detail() == "y is '\xe9\xff'");
  }
  try {
    io::read_surfaces(write_bytes("long_token.obj", "v " + std::string(100, 'z') + " 0 0\n"));
    FAIL("accepted a non-number");
  } catch (const io::Input_error& e) {
    CHECK(e.detail() == "x is '" + std::string(40, 'z') + "...' (100 bytes)");
  }
}

TEST_CASE("a FIFO fed without end stops at the input cap") {
  const auto fifo = scratch() / "endless.obj";
  std::filesystem::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // The writer learns that the reader is gone from EPIPE, not from a signal.
  std::signal(SIGPIPE, SIG_IGN);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string line = "v 0 0 0\n";
    while (::write(fd, line.data(), line.size()) > 0) {
    }
    ::close(fd);
  });
  io::Read_options options;
  options.max_input_bytes = std::uint64_t{1} << 20;
  CHECK(refusal(fifo.string(), options).first == "input too large");
  writer.join();
}
