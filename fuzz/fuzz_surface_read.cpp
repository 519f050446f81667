// Every surface reader on raw bytes.  The first byte picks the format (corpus
// text, OBJ, OFF, VTK legacy, Gmsh MSH, VTU); the rest is the file, gzip or not.
// A malformed file must end in io::Input_error, a well-formed one that is no
// valid surface in Surface_error; anything else (another exception, a crash,
// a leak, a hang) is a bug.  Valid surfaces are also summarized and written
// back in the corpus format, which must read back to the same quads.
#include "fuzz_support.hpp"

#include "hexcomb/io/corpus_text.hpp"
#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/msh.hpp"
#include "hexcomb/io/obj.hpp"
#include "hexcomb/io/off.hpp"
#include "hexcomb/io/vtk_legacy.hpp"
#include "hexcomb/io/vtu.hpp"
#include "hexcomb/surface/quad_surface.hpp"
#include "hexcomb/surface/surface_summary.hpp"

#include <sstream>
#include <vector>

using namespace hexcomb;

namespace {

std::vector<Quad_soup> read(std::uint8_t format, const std::string& path) {
  switch (format % 6) {
    case 0: return io::read_corpus_text(path);
    case 1: return {io::read_obj(path)};
    case 2: return {io::read_off(path)};
    case 3: return {io::read_vtk_surface(path)};
    case 4: return {io::read_msh_surface(path)};
    default: return {io::read_vtu_surface(path)};
  }
}

void check_surface(const Quad_soup& soup, fuzz::Memory_file& file) {
  const Quad_surface surface = Quad_surface::from_soup(soup);
  const Surface_summary summary = summarize(surface);
  fuzz::require(summary.quads == soup.quads.size(), "summary quad count differs from the file");
  fuzz::require(summary.vertices == soup.vertex_count, "summary vertex count differs from the file");
  fuzz::require(surface.map().is_valid(), "the surface's 2-G-map breaks a G-map rule");
  std::ostringstream out;
  io::write_corpus_text(out, soup);
  const std::vector<Quad_soup> again = io::read_corpus_text(file.write(out.str()));
  fuzz::require(again.size() == 1 && again[0].quads == soup.quads && again[0].vertex_count == soup.vertex_count,
                "corpus-text round trip changed the surface");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static fuzz::Memory_file file;
  std::vector<Quad_soup> soups;
  try {
    soups = read(data[0], file.write(data + 1, size - 1));
  } catch (const io::Input_error&) {
    return 0;
  }
  for (const Quad_soup& soup : soups) {
    try {
      check_surface(soup, file);
    } catch (const Surface_error&) {
    }
  }
  return 0;
}
