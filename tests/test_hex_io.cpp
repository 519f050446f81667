// Hex-mesh formats: round trips through every writer and reader, the node
// order every format shares (research-ecosystem §3.1), NASTRAN field
// formats, and clear errors on malformed files.
#include <doctest/doctest.h>

#include "needs_program.hpp"
#include "scratch.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/msh_hex.hpp"
#include "hexcomb/io/nastran.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace hexcomb;

namespace {

std::filesystem::path scratch() { return test::scratch_dir("hex_io"); }
std::string write_text(const std::string& name, const std::string& text) { return test::write_file(scratch(), name, text); }
std::string corpus(const std::string& name) { return std::string(HEXCOMB_CORPUS_DIR) + "/volume/" + name; }

// A grid with irrational coordinates, to see that they survive exactly.
Hex_mesh bent_grid() {
  Hex_mesh g = hex_grid(2, 3, 4);
  Vertex_map<Point> p = g.points();
  for (Point& x : p) x = {x[0] / 3.0, x[1] * 1.1 + x[0] * 1e-7, x[2] - 1.0 / 7.0};
  g.set_points(p);
  return g;
}

}  // namespace

TEST_CASE("every format round-trips hexes, vertex ids and coordinates exactly") {
  const Hex_mesh g = bent_grid();
  for (const char* name : {"grid.vtk", "grid.msh", "grid.nas", "grid.bdf", "grid.mesh"}) {
    CAPTURE(name);
    const std::string path = (scratch() / name).string();
    io::write_hex_mesh(path, g);
    const io::Hex_mesh_file f = io::read_hex_mesh(path);
    CHECK(f.mesh.hexes() == g.hexes());
    CHECK(f.mesh.vertex_count() == g.vertex_count());
    CHECK(f.mesh.points() == g.points());
    CHECK(f.element_ids.size() == g.hex_count());
    CHECK(certify(f.mesh).valid());
  }
}

TEST_CASE("MSH 2.2 and 4.1 are both written and read; node tags are 1-based") {
  const Hex_mesh g = bent_grid();
  for (double version : {2.2, 4.1}) {
    CAPTURE(version);
    const std::string path = (scratch() / "v.msh").string();
    io::write_hex_mesh(path, g, {version});
    std::ifstream in(path);
    std::string l1, l2;
    std::getline(in, l1);
    std::getline(in, l2);
    CHECK(l2.substr(0, 3) == (version == 2.2 ? "2.2" : "4.1"));
    const io::Hex_mesh_file f = io::read_hex_mesh(path);
    CHECK(f.mesh.hexes() == g.hexes());
    CHECK(f.mesh.points() == g.points());
    CHECK(f.node_ids.front() == 1);
    CHECK(f.element_ids.back() == static_cast<std::int64_t>(g.hex_count()));
  }
}

TEST_CASE("a mesh without coordinates: NASTRAN leaves GRID out, the others write zeros") {
  const Hex_mesh g = Hex_mesh::from_hexes(hex_grid(2, 2, 2).hexes().values(), 27);
  REQUIRE_FALSE(g.has_points());
  const std::string nas = (scratch() / "bare.nas").string();
  io::write_hex_mesh(nas, g);
  const io::Hex_mesh_file f = io::read_hex_mesh(nas);
  CHECK_FALSE(f.mesh.has_points());
  CHECK(f.mesh.hexes() == g.hexes());
  for (const char* name : {"bare.vtk", "bare.msh", "bare.mesh"}) {
    const std::string path = (scratch() / name).string();
    io::write_hex_mesh(path, g);
    const io::Hex_mesh_file h = io::read_hex_mesh(path);
    CHECK(h.mesh.hexes() == g.hexes());
    REQUIRE(h.mesh.points().size() == 27);
    CHECK(h.mesh.points()[Vertex_id{26}] == Point{0, 0, 0});
  }
}

TEST_CASE("the paper's Table 1 is free-field CHEXA without GRID: node k is vertex k-1, element ids 17..36") {
  const io::Hex_mesh_file f = io::read_hex_mesh(corpus("suzuki2005_table1_20hex.nas"));
  CHECK(f.format == "nastran");
  CHECK(f.mesh.hex_count() == 20);
  CHECK(f.mesh.vertex_count() == 33);
  CHECK_FALSE(f.mesh.has_points());
  CHECK(f.element_ids.front() == 17);
  CHECK(f.element_ids.back() == 36);
  for (std::size_t v = 0; v < 33; ++v) CHECK(f.node_ids[v] == static_cast<std::int64_t>(v + 1));
  CHECK(f.mesh.hexes()[Hex_index(0)] == make_hex({0, 1, 2, 3, 4, 5, 6, 7}));
  CHECK(f.mesh.hexes()[Hex_index(19)] ==
        make_hex({16, 7, 22, 12, 32, 24, 25, 31}));  // CHEXA 36: 17 8 23 13 33 25 26 32
  CHECK(f.element_lines.front() == 2);
}

TEST_CASE("NASTRAN small and large fixed field with continuations, comments, BEGIN BULK, implicit exponents") {
  const std::string fixed =
      "SOL 101\nCEND\nBEGIN BULK\n"
      "$ small field, continuation marker in field 10\n"
      "GRID    11              0.      0.      0.\n"
      "GRID    12              1.      0.      0.\n"
      "GRID    13              1.      1.      0.\n"
      "GRID    14              0.      1.      0.\n"
      "GRID*   15                              0.              0.\n"
      "*       1.0\n"
      "GRID    16              1.      0.      1.+0\n"
      "GRID    17              1.      1.      10.-1\n"
      "GRID    18              0.      1.      1.\n"
      "CHEXA   7       1       11      12      13      14      15      16      +E1\n"
      "+E1     17      18\n"
      "ENDDATA\n"
      "GRID    99              5.      5.      5.\n";
  const io::Hex_list l = io::read_nastran(write_text("fixed.bdf", fixed));
  REQUIRE(l.hexes.size() == 1);
  CHECK(l.hexes[0] == make_hex({0, 1, 2, 3, 4, 5, 6, 7}));
  CHECK(l.vertex_count == 8);  // the GRID after ENDDATA is not read
  CHECK(l.element_ids[0] == 7);
  CHECK(l.node_ids[4] == 15);
  CHECK(l.points[Vertex_id{4}] == Point{0, 0, 1});
  CHECK(l.points[Vertex_id{5}] == Point{1, 0, 1});
  CHECK(l.points[Vertex_id{6}] == Point{1, 1, 1});

  const std::string free_field = "BEGIN BULK\nGRID,1,,0,0,0\nGRID,2,,1,0,0\nGRID,3,,1,1,0\nGRID,4,,0,1,0\n"
                                 "GRID,5,,0,0,1\nGRID,6,,1,0,1\nGRID,7,,1,1,1\nGRID,8,,0,1,1\n"
                                 "CHEXA,1,1,1,2,3,4,5,6,+\n+,7,8\nENDDATA\n";
  const io::Hex_list m = io::read_nastran(write_text("free.nas", free_field));
  REQUIRE(m.hexes.size() == 1);
  CHECK(m.hexes[0] == make_hex({0, 1, 2, 3, 4, 5, 6, 7}));
  CHECK(m.points[Vertex_id{6}] == Point{1, 1, 1});
}

TEST_CASE("malformed hex files name the file, the line and the rule") {
  auto rule_of = [](const std::string& path) {
    try {
      io::read_hex_mesh(path);
    } catch (const io::Input_error& e) {
      return std::pair{e.rule(), e.line()};
    }
    return std::pair{std::string("accepted"), std::size_t{0}};
  };
  CHECK(rule_of(write_text("short.nas", "CHEXA,1,1,1,2,3,4,5,6\n+,7\n")) == std::pair{std::string("bad card"), std::size_t{1}});
  CHECK(rule_of(write_text("hex20.nas", "CHEXA,1,1,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20\n")).first ==
        "not a linear hex");
  CHECK(rule_of(write_text("nogrid.nas", "GRID,1,,0,0,0\nCHEXA,1,1,1,2,3,4,5,6,7,8\n")) ==
        std::pair{std::string("index out of range"), std::size_t{2}});
  CHECK(rule_of(write_text("tet.nas", "CTETRA,1,1,1,2,3,4\n")).first == "not a hex");
  CHECK(rule_of(write_text("bad.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n"))
            .first == "index out of range");
  CHECK(rule_of(write_text("tet.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                                      "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"))
            .first == "not a hex");
  CHECK(rule_of(write_text("empty.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n")).first == "empty");
  CHECK(rule_of(write_text("x.stl", "solid\n")).first == "unknown format");
  CHECK_THROWS_AS(io::write_hex_mesh((scratch() / "x.obj").string(), hex_grid(1, 1, 1)), io::Output_error);
}

TEST_CASE("VTK voxels are read in hexahedron order") {
  const std::string path = write_text("voxel.vtk",
                                      "# vtk DataFile Version 3.0\nv\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
                                      "0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
                                      "CELL_TYPES 1\n11\n");
  const io::Hex_mesh_file f = io::read_hex_mesh(path);
  CHECK(f.mesh.hexes()[Hex_index(0)] == make_hex({0, 1, 3, 2, 4, 5, 7, 6}));
}

TEST_CASE("gmsh reads our .msh (2.2 and 4.1) and .vtk output without error") {
  if (!test::needs_program("gmsh")) return;
  const Hex_mesh g = bent_grid();
  for (const char* name : {"g22.msh", "g41.msh", "g.vtk", "g.mesh"}) {
    CAPTURE(name);
    const std::string path = (scratch() / name).string();
    io::write_hex_mesh(path, g, {std::string(name) == "g22.msh" ? 2.2 : 4.1});
    const std::string out = (scratch() / (std::string(name) + ".out.msh")).string();
    std::filesystem::remove(out);
    // gmsh re-saves what it read; an unreadable file makes it fail or save nothing.
    const std::string cmd = "gmsh -v 1 -0 '" + path + "' -format msh41 -o '" + out + "' > /dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
    REQUIRE(std::filesystem::exists(out));
    const io::Hex_mesh_file back = io::read_hex_mesh(out);
    CHECK(back.mesh.hex_count() == g.hex_count());
    CHECK(certify(back.mesh).valid());
  }
}

TEST_CASE("NASTRAN large field continues in 16 columns after named (*G1), bare '*' and blank markers") {
  const io::Hex_mesh_file f = io::read_hex_mesh(std::string(HEXCOMB_CORPUS_DIR) + "/io/box_large_field.nas");
  CHECK(f.mesh.hexes().values() == std::vector<Hex>{make_hex({0, 1, 2, 3, 4, 5, 6, 7})});
  REQUIRE(f.mesh.points().size() == 8);
  // X3 on the continuation line, all 15 characters of -1.23456789E+02.
  for (std::uint32_t v = 0; v < 4; ++v)
    CHECK(f.mesh.points()[Vertex_id(v)] == Point{v == 1 || v == 2 ? 1.0 : 0.0, v >= 2 ? 1.0 : 0.0, -123.456789});
  CHECK(f.mesh.points()[Vertex_id{5}] == Point{1, 0, 0});  // '*' continuation
  CHECK(f.mesh.points()[Vertex_id{6}] == Point{1, 1, 0});  // blank continuation
  CHECK(f.element_lines[0] == 20);
  CHECK(certify(f.mesh).valid());
}

namespace {
std::pair<std::string, std::size_t> refusal(const std::string& path) {
  try {
    io::read_hex_mesh(path);
  } catch (const io::Input_error& e) {
    return {e.rule(), e.line()};
  }
  return {"accepted", 0};
}
std::string corpus_file(const std::string& name) { return std::string(HEXCOMB_CORPUS_DIR) + "/" + name; }
}  // namespace

TEST_CASE("MEDIT and NASTRAN refuse other volume cells as VTK and MSH do, and skip faces, edges and shells as they do") {
  CHECK(refusal(corpus_file("invalid/tetrahedra_in_hex_mesh.mesh")) == std::pair{std::string("not a hex"), std::size_t{21}});
  CHECK(refusal(corpus_file("invalid/chexcz_in_hex_mesh.nas")) == std::pair{std::string("not a hex"), std::size_t{19}});
  CHECK(refusal(write_text("empty_tets.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n"
                                              "0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nTetrahedra\n0\nHexahedra\n1\n"
                                              "1 2 3 4 5 6 7 8 0\nEnd\n")) == std::pair{std::string("accepted"), std::size_t{0}});
  // Skipped, not silently: the file says how many cells it left out (2
  // quadrilaterals, a triangle and an edge; 2 CQUAD4, a CTRIA3 and a CBAR).
  for (const char* file : {"io/grid211_boundary_faces.mesh", "io/grid211_shells.nas"}) {
    CAPTURE(file);
    const io::Hex_mesh_file f = io::read_hex_mesh(corpus_file(file));
    CHECK(f.mesh.hex_count() == 2);
    CHECK(f.mesh.vertex_count() == 12);
    CHECK(f.skipped_cells == 4);
    CHECK(certify(f.mesh).valid());
  }
}

TEST_CASE("hex readers refuse NaN and infinite coordinates with the rule and the line") {
  CHECK(refusal(corpus_file("invalid/nan_coordinate.mesh")) == std::pair{std::string("non-finite coordinate"), std::size_t{16}});
  CHECK(refusal(corpus_file("invalid/inf_coordinate.nas")) == std::pair{std::string("non-finite coordinate"), std::size_t{7}});
  CHECK(refusal(corpus_file("invalid/nan_coordinate_binary.vtk")) == std::pair{std::string("non-finite coordinate"), std::size_t{5}});
  CHECK(refusal(corpus_file("invalid/inf_coordinate.msh")) == std::pair{std::string("non-finite coordinate"), std::size_t{7}});
}

TEST_CASE("MEDIT and NASTRAN files starting with a UTF-8 byte order mark read as without it") {
  for (const char* name : {"bom_grid211.mesh", "bom_grid211.nas"}) {
    CAPTURE(name);
    const io::Hex_mesh_file f = io::read_hex_mesh(corpus_file(std::string("io/") + name));
    CHECK(f.mesh.hexes().values() ==
          std::vector<Hex>{make_hex({0, 1, 4, 3, 6, 7, 10, 9}), make_hex({1, 2, 5, 4, 7, 8, 11, 10})});
    CHECK(f.mesh.points()[Vertex_id{11}] == Point{2, 1, 1});
  }
}

TEST_CASE("hex readers stop at once on /dev/zero and say a directory is one") {
  const auto zero = scratch() / "zero.nas";
  std::filesystem::remove(zero);
  std::filesystem::create_symlink("/dev/zero", zero);
  CHECK(refusal(zero.string()) == std::pair{std::string("binary data in a text file"), std::size_t{1}});
  const auto dir = scratch() / "folder.vtk";
  std::filesystem::create_directories(dir);
  CHECK(refusal(dir.string()) == std::pair{std::string("is a directory"), std::size_t{0}});
}

TEST_CASE("write_hex_mesh refuses, as an output error, a name it writes no format for") {
  const Hex_mesh g = bent_grid();
  for (const char* name : {"g.vtk.gz", "g.stl", "g.obj"}) {
    CAPTURE(name);
    CHECK(io::writable_hex_format(name).empty());
    CHECK_THROWS_AS(io::write_hex_mesh((scratch() / name).string(), g), io::Output_error);
    CHECK_FALSE(std::filesystem::exists(scratch() / name));
  }
  CHECK(io::writable_hex_format("g.dat") == "nastran");
}
