// Inserts a sheet (an interior surface) into a hex mesh around a set of hexes,
// then collapses it again: the inverse operations behind `hexcomb sheet
// insert --along-boundary` and `hexcomb sheet collapse`.
//
//   example_sheet_edit MESH HEX...      (0-based hex indices)
//
// Exit 0 when the inserted mesh certifies and the collapse gives back a mesh
// isomorphic to the input, 1 otherwise, 3 for a malformed file.
#include "hexcomb/io/hex_io.hpp"
#include "hexcomb/kernel/gmap_isomorphism.hpp"
#include "hexcomb/volume/certificate.hpp"
#include "hexcomb/volume/sheet_inflation.hpp"
#include "hexcomb/volume/sheets.hpp"

#include <fmt/format.h>

#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hexcomb;

int fail(const std::string& why) {
  fmt::print("{}\n", why);
  return 1;
}

int main(int argc, char** argv) try {
  if (argc < 3) {
    fmt::print(stderr, "usage: {} MESH HEX...\n", argv[0]);
    return 2;
  }
  const Hex_mesh mesh = io::read_hex_mesh(argv[1]).mesh;
  const Sheet_cut cut(mesh);
  // One side per hex, then one per boundary quad: the boundary quads take the
  // outside's side 0, so the surface also runs under the set's boundary
  // quads and closes around the set (a pillow when the set is one hex).
  std::vector<std::int8_t> side(mesh.hex_count() + cut.boundary_face_count(), 0);
  for (int i = 2; i < argc; ++i) {
    const std::size_t h = std::stoul(argv[i]);
    if (h >= mesh.hex_count()) throw std::out_of_range(fmt::format("hex {} is not in the mesh", h));
    side[h] = 1;
  }
  const Sheet_inflation r = inflate_sheet(cut, side);
  if (!r.sheet) return fail("no sheet: " + r.reason);
  const Hex_mesh inflated = Hex_mesh::from_hexes(r.sheet->hexes, r.sheet->vertex_count, r.sheet->points);
  fmt::print("{} hexes -> {} (+{} along the sheet, +{} in self-intersection columns, +{} at triple points)\n",
             mesh.hex_count(), inflated.hex_count(), r.sheet->sheet_hexes, r.sheet->column_hexes,
             r.sheet->triple_hexes);
  if (!certify(inflated).valid()) return fail("the inflated mesh does not certify");
  // The new hexes follow the old ones; the sheets through them are the new sheet.
  const Sheet_analysis a = sheets(inflated);
  const std::vector<std::uint32_t> added = inflated_sheets(a, mesh.hex_count(), r.sheet->sheet_hexes);
  if (added.size() != 1) return fail(fmt::format("{} new sheets, not one", added.size()));
  const std::optional<Collapsed_sheet> c = collapse_sheet(inflated, added[0]);
  if (!c) return fail(fmt::format("sheet {} does not collapse", added[0]));
  // Collapsing leaves the ids of contracted vertices unused; certify ignores them.
  const Hex_mesh back = Hex_mesh::from_hexes(c->hexes, c->vertex_count);
  const bool same = certify(back).valid() && isomorphism(back.map(), mesh.map()).has_value();
  fmt::print("sheet {} collapsed: {} hexes, {}\n", added[0], back.hex_count(),
             same ? "isomorphic to the input" : "NOT the input");
  return same ? 0 : 1;
} catch (const std::exception& e) {  // io::Input_error, std::out_of_range for a hex index
  fmt::print(stderr, "{}\n", e.what());
  return 3;
}
