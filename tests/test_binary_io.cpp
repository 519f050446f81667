// Binary hex-mesh formats: VTK legacy BINARY, VTU (appended raw, and the
// inline encodings other tools write) and Gmsh MSH 4.1 binary.  Meshes the
// library makes from corpus surfaces go out and come back with the same
// hexes by vertex id and the same points bit for bit; every malformed-input
// rule ends in an Input_error naming the rule, never in a crash or in an
// allocation the file's bytes do not bear out.
#include <doctest/doctest.h>

#include "needs_program.hpp"
#include "scratch.hpp"

#include "hexcomb/io/atomic_file.hpp"
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/surface_io.hpp"
#include "hexcomb/io/vtu.hpp"
#include "hexcomb/mesher/mesher.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/hex_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace hexcomb;

namespace {

std::filesystem::path scratch() { return test::scratch_dir("binary_io"); }
std::string corpus(const std::string& name) { return std::string(HEXCOMB_CORPUS_DIR) + "/" + name; }

// A mesh the library makes of a corpus surface, its interior placed or not.
// A mesh without points is given points of every bit pattern's kind
// (irrational, tiny, negative) so that exactness shows.
Hex_mesh meshed(const std::string& surface, Strategy strategy, bool place) {
  Mesh_options o;
  o.strategy = strategy;
  o.place_vertices = place;
  Hex_mesh m = mesh_surface(Quad_surface::from_soup(io::read_surface(corpus(surface))), o).mesh;
  if (!m.has_points()) {
    Vertex_map<Point> p(m.vertex_count());
    for (Vertex_id v : p.keys()) {
      const double x = static_cast<double>(v.index());
      p[v] = {std::sqrt(x + 2.0), -1.0 / (x + 3.0), std::sin(x) * 1e-300};
    }
    m.set_points(std::move(p));
  }
  return m;
}

// The cube 3x3x3 by the arrangement with placed interior points, and the
// 100-quad gmsh sphere by the construction: 6144 hexes, not placed (the
// construction's meshes do not place well, and trying takes the placement's
// time limit).
const std::vector<std::pair<std::string, Hex_mesh>>& real_meshes() {
  static const std::vector<std::pair<std::string, Hex_mesh>> meshes{
      {"cube_3x3x3", meshed("named/cube_3x3x3.txt", Strategy::arrangement, true)},
      {"sphere_q100", meshed("gmsh/sphere_q100.txt", Strategy::construct, false)}};
  return meshes;
}

bool same_bits(const Vertex_map<Point>& a, const Vertex_map<Point>& b) {
  return a.size() == b.size() && std::memcmp(a.values().data(), b.values().data(), a.size() * sizeof(Point)) == 0;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
std::string write_bytes(const std::string& name, const std::string& bytes) {
  return test::write_file(scratch(), name, bytes);
}

// The file hexcomb writes for mesh under name, as bytes.
std::string written(const std::string& name, const Hex_mesh& mesh, bool binary = true) {
  const std::string path = (scratch() / name).string();
  io::Hex_write_options o;
  o.binary = binary;
  io::write_hex_mesh(path, mesh, o);
  return bytes_of(path);
}

template <class T>
void put_at(std::string& bytes, std::size_t at, T value, std::endian order = std::endian::native) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof raw);
  if (order != std::endian::native) std::reverse(raw, raw + sizeof raw);
  REQUIRE(at + sizeof raw <= bytes.size());
  std::memcpy(bytes.data() + at, raw, sizeof raw);
}

std::pair<std::string, std::size_t> refusal(const std::string& path, const io::Read_options& options = {}) {
  try {
    io::read_hex_mesh(path, options);
  } catch (const io::Input_error& e) {
    return {e.rule(), e.line()};
  }
  return {"accepted", 0};
}
std::string rule_of(const std::string& name, const std::string& bytes) {
  return refusal(write_bytes(name, bytes)).first;
}

}  // namespace

TEST_CASE("binary VTK, VTU and binary MSH 4.1 give back the same hexes by vertex id and the same points bit for bit") {
  for (const auto& entry : real_meshes()) {
    const std::string& name = entry.first;  // a name, not a binding: CAPTURE takes it by reference
    const Hex_mesh& mesh = entry.second;
    REQUIRE(certify(mesh).valid());
    REQUIRE(mesh.has_points());
    for (const char* ext : {".vtk", ".vtu", ".msh"}) {
      CAPTURE(name);
      CAPTURE(ext);
      const std::string path = (scratch() / (name + "_binary" + ext)).string();
      io::Hex_write_options o;
      o.binary = true;
      io::write_hex_mesh(path, mesh, o);
      const io::Hex_mesh_file f = io::read_hex_mesh(path);
      CHECK(f.mesh.hexes() == mesh.hexes());
      CHECK(f.mesh.vertex_count() == mesh.vertex_count());
      CHECK(same_bits(f.mesh.points(), mesh.points()));
      CHECK(f.element_ids.size() == mesh.hex_count());
      CHECK(f.format == std::string(ext).substr(1));
      // MSH numbers nodes from 1, VTK formats by point index.
      CHECK(f.node_ids.back() == static_cast<std::int64_t>(mesh.vertex_count()) - (std::string(ext) == ".msh" ? 0 : 1));
    }
  }
}

TEST_CASE("the binary files say what they are: BINARY, 4.1 1 8 with the endianness int, appended raw UInt64") {
  const Hex_mesh& cube = real_meshes().front().second;
  const std::string vtk = written("head.vtk", cube);
  CHECK(vtk.starts_with("# vtk DataFile Version 4.2\nhexcomb hex mesh\nBINARY\nDATASET UNSTRUCTURED_GRID\n"));
  const std::string msh = written("head.msh", cube);
  CHECK(msh.starts_with("$MeshFormat\n4.1 1 8\n"));
  std::int32_t one = 0;
  std::memcpy(&one, msh.data() + 20, 4);
  CHECK(one == 1);
  const std::string vtu = written("head.vtu", cube, false);  // binary whatever the option
  CHECK(vtu.find(R"(byte_order="LittleEndian" header_type="UInt64")") != std::string::npos);
  CHECK(vtu.find(R"(<AppendedData encoding="raw">)") != std::string::npos);
  CHECK(vtu.find(R"(<DataArray type="Int64" Name="connectivity")") != std::string::npos);
  // Binary sizes: 24 bytes a point and 36 a hex in VTK (doubles, int32
  // counts and ids, int32 types), against text of several times that.
  const std::size_t points = cube.vertex_count(), hexes = cube.hex_count();
  CHECK(vtk.size() > 24 * points + 40 * hexes);
  CHECK(vtk.size() < 24 * points + 40 * hexes + 200);
}

TEST_CASE("fields go into binary VTK and VTU, and the files still read as the mesh") {
  const Hex_mesh& cube = real_meshes().front().second;
  io::Hex_write_options o;
  o.binary = true;
  std::vector<double> sheet(cube.hex_count()), quality(cube.vertex_count());
  for (std::size_t h = 0; h < sheet.size(); ++h) sheet[h] = static_cast<double>(h % 3);
  for (std::size_t v = 0; v < quality.size(); ++v) quality[v] = 1.0 / static_cast<double>(v + 3);
  o.vtk_fields.cell_data = {{"sheet", sheet}};
  o.vtk_fields.point_data = {{"quality", quality}};
  for (const char* name : {"fields.vtk", "fields.vtu"}) {
    CAPTURE(name);
    const std::string path = (scratch() / name).string();
    io::write_hex_mesh(path, cube, o);
    const io::Hex_mesh_file f = io::read_hex_mesh(path);
    CHECK(f.mesh.hexes() == cube.hexes());
    CHECK(same_bits(f.mesh.points(), cube.points()));
    CHECK(bytes_of(path).find("quality") != std::string::npos);
  }
  o.vtk_fields.cell_data = {{"short", {1.0}}};
  CHECK_THROWS_AS(io::write_hex_mesh((scratch() / "short.vtu").string(), cube, o), std::invalid_argument);
  CHECK_FALSE(std::filesystem::exists(scratch() / "short.vtu"));
}

TEST_CASE(
    "VTK 9.1's files read the same: VTU in ASCII, inline base64 and appended raw, legacy 5.1 binary; zlib is refused") {
  const io::Hex_mesh_file raw = io::read_hex_mesh(corpus("io/cube27_vtk9_raw.vtu"));
  CHECK(raw.mesh.hex_count() == 27);
  CHECK(raw.mesh.vertex_count() == 64);
  CHECK(certify(raw.mesh).valid());
  const io::Hex_mesh_file base64 = io::read_hex_mesh(corpus("io/cube27_vtk9_base64.vtu"));
  CHECK(base64.mesh.hexes() == raw.mesh.hexes());
  CHECK(same_bits(base64.mesh.points(), raw.mesh.points()));
  const io::Hex_mesh_file ascii = io::read_hex_mesh(corpus("io/cube27_vtk9_ascii.vtu"));
  CHECK(ascii.mesh.hexes() == raw.mesh.hexes());
  for (Vertex_id v : vertices(64))
    for (int k = 0; k < 3; ++k) CHECK(std::abs(ascii.mesh.points()[v][k] - raw.mesh.points()[v][k]) < 1e-9);
  CHECK(refusal(corpus("io/cube27_vtk9_zlib.vtu")) == std::pair{std::string("unsupported"), std::size_t{2}});
  // VTK 9.1's legacy writer: version 5.1, binary OFFSETS and CONNECTIVITY (vtktypeint64).
  const io::Hex_mesh_file legacy = io::read_hex_mesh(corpus("io/cube27_vtk9_binary51.vtk"));
  CHECK(legacy.mesh.hexes() == raw.mesh.hexes());
  CHECK(same_bits(legacy.mesh.points(), raw.mesh.points()));
}

TEST_CASE("a VTU quad surface reads as the same surface as its VTK legacy original") {
  const Quad_soup vtu = io::read_surface(corpus("io/cube_vtk9_ascii.vtu"));
  const Quad_soup vtk = io::read_surface(corpus("io/cube_ugrid.vtk"));
  CHECK(vtu.quads == vtk.quads);
  CHECK(vtu.points == vtk.points);
  CHECK(vtu.quads.size() == 6);
  CHECK(hexability_problems(Quad_surface::from_soup(vtu)).empty());
  // A hex mesh is no surface, and says so.
  const std::string path = (scratch() / "hexes.vtu").string();
  io::write_hex_mesh(path, real_meshes().front().second);
  CHECK_THROWS_WITH_AS(io::read_surface(path), doctest::Contains("not a quad"), io::Input_error);
}

TEST_CASE("malformed VTU: truncated, lying headers and counts, bad offsets and ids, NaN, encodings") {
  const Hex_mesh g = hex_grid(2, 1, 1);  // 12 points, 2 hexes
  const std::string good = written("g.vtu", g);
  const std::size_t data = good.find('_', good.find("<AppendedData")) + 1;
  const std::size_t points_at = data, connectivity_at = points_at + 8 + 24 * 12,
                    offsets_at = connectivity_at + 8 + 64 * 2;
  REQUIRE(refusal(write_bytes("good.vtu", good)).first == "accepted");

  CHECK(rule_of("cut.vtu", good.substr(0, points_at + 100)) == "truncated");
  std::string lying = good;
  put_at<std::uint64_t>(lying, connectivity_at, std::uint64_t{1} << 60, std::endian::little);
  CHECK(rule_of("lying_header.vtu", lying) == "truncated");
  std::string odd = good;
  put_at<std::uint64_t>(odd, connectivity_at, 63, std::endian::little);
  CHECK(rule_of("odd_size.vtu", odd) == "bad data size");
  std::string far = good;
  far.replace(far.find(R"(offset="0")"), 10, R"(offset="9")");
  CHECK(rule_of("short_points.vtu", far) == "bad data size");
  std::string past = good;
  past.replace(past.find(R"(offset="0")"), 10, R"(offset="999999999")");
  CHECK(rule_of("offset_past.vtu", past) == "bad offset");
  // A billion announced points: refused on the data's size, nothing allocated for them.
  std::string many = good;
  many.replace(many.find(R"(NumberOfPoints="12")"), 19, R"(NumberOfPoints="1000000000")");
  CHECK(rule_of("many_points.vtu", many) == "bad data size");
  std::string id = good;
  put_at<std::int64_t>(id, connectivity_at + 8 + 8 * 5, 12, std::endian::little);
  CHECK(refusal(write_bytes("bad_id.vtu", id)) == std::pair{std::string("index out of range"), std::size_t{9}});
  std::string order = good;
  put_at<std::int64_t>(order, offsets_at + 8, 20, std::endian::little);
  CHECK(rule_of("bad_offsets.vtu", order) == "bad offset");
  std::string nan = good;
  put_at<double>(nan, points_at + 8 + 8 * 4, std::nan(""), std::endian::little);
  CHECK(refusal(write_bytes("nan.vtu", nan)) == std::pair{std::string("non-finite coordinate"), std::size_t{6}});
  std::string base64 = good;
  base64.replace(base64.find(R"(encoding="raw")"), 14, R"(encoding="base64")");
  CHECK(rule_of("appended_base64.vtu", base64) == "unsupported");
  std::string poly = good;
  poly.replace(poly.find(R"(type="UnstructuredGrid")"), 23, R"(type="PolyData")");
  CHECK(rule_of("polydata.vtu", poly) == "unsupported");
  CHECK(rule_of("not_xml.vtu", "hello\n") == "bad header");
  CHECK(rule_of("open_tag.vtu", "<VTKFile type=\"UnstructuredGrid\"") == "bad XML");
  CHECK(rule_of("ascii_word.vtu",
                "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">"
                "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 zero</DataArray>"
                "</Points></Piece></UnstructuredGrid></VTKFile>") == "expected a number");
  CHECK(rule_of("bad_base64.vtu",
                "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">"
                "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">AAA*</DataArray>"
                "</Points></Piece></UnstructuredGrid></VTKFile>") == "bad data");
  // The whole file counts against the reader's input cap.
  io::Read_options small;
  small.max_input_bytes = 1000;
  CHECK(refusal((scratch() / "good.vtu").string(), small).first == "input too large");
}

TEST_CASE(
    "malformed binary MSH 4.1: truncated, lying counts, a count the data does not end on, bad ids, NaN, endianness") {
  const Hex_mesh g = hex_grid(2, 1, 1);
  const std::string good = written("g.msh", g);
  const std::size_t nodes = good.find("$Nodes\n") + 7;
  const std::size_t block = nodes + 32, tags = block + 20, coordinates = tags + 8 * 12;
  const std::size_t elements = good.find("$Elements\n") + 10, first_element = elements + 32 + 20;
  REQUIRE(refusal(write_bytes("good.msh", good)).first == "accepted");

  CHECK(rule_of("cut.msh", good.substr(0, coordinates + 30)) == "truncated");
  std::string lying = good;
  // A billion nodes in the block: tags grow as read, until the coordinates
  // read as tags are no tags (past 2^32).
  put_at<std::uint64_t>(lying, block + 12, 1000000000);
  CHECK(rule_of("lying_count.msh", lying) == "bad count");
  std::string fewer = good;
  put_at<std::uint64_t>(fewer, block + 12, 11);
  CHECK(rule_of("fewer_nodes.msh", fewer) == "bad section");
  std::string huge = good;
  put_at<std::uint64_t>(huge, nodes, std::uint64_t{1} << 40);
  CHECK(rule_of("huge_blocks.msh", huge) == "bad count");
  std::string id = good;
  put_at<std::uint64_t>(id, first_element + 8 * 3, 13);
  CHECK(rule_of("bad_id.msh", id) == "index out of range");
  std::string twice = good;
  put_at<std::uint64_t>(twice, tags + 8, 1);
  CHECK(rule_of("duplicated.msh", twice) == "duplicated node");
  std::string nan = good;
  put_at<double>(nan, coordinates + 8 * 7, INFINITY);
  CHECK(rule_of("inf.msh", nan) == "non-finite coordinate");
  std::string type = good;
  put_at<std::int32_t>(type, elements + 32 + 8, 99);
  CHECK(rule_of("type99.msh", type) == "unsupported");
  std::string endian = good;
  put_at<std::int32_t>(endian, 20, 7);
  CHECK(refusal(write_bytes("endian.msh", endian)) == std::pair{std::string("bad header"), std::size_t{0}});
  std::string v22 = good;
  v22.replace(v22.find("4.1 1 8"), 7, "2.2 1 8");
  CHECK(rule_of("v22.msh", v22) == "unsupported");
  std::string size4 = good;
  size4.replace(size4.find("4.1 1 8"), 7, "4.1 1 4");
  CHECK(rule_of("size4.msh", size4) == "unsupported");
}

TEST_CASE("binary MSH in the other byte order, with $Entities and $PhysicalNames, reads as in the native one") {
  const Hex_mesh g = hex_grid(2, 1, 1);
  const std::string native = written("native.msh", g);
  // The same file byte-swapped field by field, with two more sections.
  const std::endian other = std::endian::native == std::endian::little ? std::endian::big : std::endian::little;
  std::ostringstream s;
  auto put = [&](auto value) {
    std::string b(sizeof value, '\0');
    put_at(b, 0, value, other);
    s << b;
  };
  s << "$MeshFormat\n4.1 1 8\n";
  put(std::int32_t{1});
  s << "\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"block\"\n$EndPhysicalNames\n$Entities\n";
  for (std::uint64_t n : {0, 0, 0, 1}) put(n);
  put(std::int32_t{1});
  for (double x : {0.0, 0.0, 0.0, 2.0, 1.0, 1.0}) put(x);
  put(std::uint64_t{0});
  put(std::uint64_t{0});
  s << "\n$EndEntities\n$Nodes\n";
  for (std::uint64_t n : {1, 12, 1, 12}) put(n);
  for (std::int32_t n : {3, 1, 0}) put(n);
  put(std::uint64_t{12});
  for (std::uint64_t v = 1; v <= 12; ++v) put(v);
  for (const Point& p : g.points())
    for (double x : p) put(x);
  s << "\n$EndNodes\n$Elements\n";
  for (std::uint64_t n : {1, 2, 1, 2}) put(n);
  for (std::int32_t n : {3, 1, 5}) put(n);
  put(std::uint64_t{2});
  for (Hex_index h : hex_indices(2)) {
    put(std::uint64_t{h.index()} + 1);
    for (Vertex_id v : g.hexes()[h]) put(std::uint64_t{v.index()} + 1);
  }
  s << "\n$EndElements\n";
  const io::Hex_mesh_file swapped = io::read_hex_mesh(write_bytes("swapped.msh", s.str()));
  const io::Hex_mesh_file f = io::read_hex_mesh((scratch() / "native.msh").string());
  CHECK(swapped.mesh.hexes() == g.hexes());
  CHECK(same_bits(swapped.mesh.points(), g.points()));
  CHECK(f.mesh.hexes() == g.hexes());
  CHECK(native.size() + 1 < s.str().size());
}

TEST_CASE("malformed binary VTK: truncated data, a lying count, a bad point id") {
  const Hex_mesh g = hex_grid(2, 1, 1);
  const std::string good = written("g.vtk", g);
  const std::size_t cells = good.find("CELLS 2 18\n") + 11;
  REQUIRE(refusal(write_bytes("good.vtk", good)).first == "accepted");
  CHECK(rule_of("cut.vtk", good.substr(0, cells + 30)) == "truncated");
  std::string lying = good;
  lying.replace(lying.find("CELLS 2 18"), 10, "CELLS 999999999 18");
  // Cells grow as read: the third "cell" is CELL_TYPES's text read as a count.
  CHECK(rule_of("lying.vtk", lying) == "bad cell");
  std::string id = good;
  put_at<std::int32_t>(id, cells + 4 * 3, 12, std::endian::big);
  CHECK(rule_of("bad_id.vtk", id) == "index out of range");
  std::string size = good;
  put_at<std::int32_t>(size, cells, 5000, std::endian::big);
  CHECK(rule_of("bad_size.vtk", size) == "bad cell");
}

TEST_CASE("binary writing refuses what it cannot write, before writing anything") {
  const Hex_mesh g = hex_grid(1, 1, 1);
  io::Hex_write_options binary;
  binary.binary = true;
  for (const char* name : {"g.nas", "g.mesh", "g.bdf"}) {
    CAPTURE(name);
    CHECK(io::hex_write_refusal(name, binary).find("text only") != std::string::npos);
    CHECK_THROWS_AS(io::write_hex_mesh((scratch() / name).string(), g, binary), io::Output_error);
    CHECK_FALSE(std::filesystem::exists(scratch() / name));
  }
  binary.msh_version = 2.2;
  CHECK(io::hex_write_refusal("g.msh", binary) == "binary MSH is written as version 4.1");
  CHECK(io::hex_write_refusal("g.vtu", {}).empty());
  CHECK(io::hex_write_refusal("g.vtu.gz", {}).find("not a hex mesh format") == 0);
}

TEST_CASE("gmsh reads our binary .msh and binary .vtk, and we read gmsh's binary .msh with its $Entities") {
  if (!test::needs_program("gmsh")) return;
  const Hex_mesh& sphere = real_meshes().back().second;
  for (const char* name : {"gmsh_in.msh", "gmsh_in.vtk"}) {
    CAPTURE(name);
    const std::string path = (scratch() / name).string();
    io::Hex_write_options o;
    o.binary = true;
    io::write_hex_mesh(path, sphere, o);
    const std::string out = (scratch() / (std::string(name) + ".out.msh")).string();
    std::filesystem::remove(out);
    // Re-saved by gmsh as binary MSH 4.1 (with the $Entities gmsh writes).
    const std::string cmd = "gmsh -v 1 -0 '" + path + "' -bin -format msh41 -o '" + out + "' > /dev/null 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
    REQUIRE(std::filesystem::exists(out));
    CHECK(bytes_of(out).find("$Entities") != std::string::npos);
    const io::Hex_mesh_file back = io::read_hex_mesh(out);
    CHECK(back.mesh.hex_count() == sphere.hex_count());
    CHECK(back.mesh.vertex_count() == sphere.vertex_count());
    CHECK(certify(back.mesh).valid());
  }
}
