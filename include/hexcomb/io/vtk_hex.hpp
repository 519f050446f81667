// Hex meshes as VTK legacy unstructured grids (cell type 12).  Reading goes
// through read_vtk_legacy (ASCII or BINARY); writing produces version 4.2,
// the last layout (count-prefixed CELLS) that every legacy reader accepts,
// in ASCII or in big-endian BINARY.
#pragma once

#include "hexcomb/io/hex_list.hpp"
#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/vtk_legacy.hpp"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace hexcomb::io {

// Hexes (type 12); 2D and 1D cells are skipped, any other 3D cell is an
// Input_error ("not a hex").  VTK_VOXEL (11) is read with its lexicographic
// order permuted to the hexahedron order.
Hex_list read_vtk_hexes(const std::string& path, const Read_options& options = {});
// The same selection from VTK cells already read from path (the VTU reader's too).
Hex_list vtk_hex_list(Vtk_data data, const std::string& path);
// Extra arrays for viewers (colour by sheet or quality in ParaView): one
// value per hex (CELL_DATA) or per vertex (POINT_DATA), each written as
// SCALARS, int when every value is an integer, else double.
struct Vtk_fields {
  std::vector<std::pair<std::string, std::vector<double>>> cell_data;
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
};
// A mesh without coordinates is written with every point at the origin
// (POINTS is mandatory in VTK).  Throws std::invalid_argument for a field of
// the wrong length.  binary: the BINARY encoding (32-bit cell lists, so at
// most 2^31 / 9 hexes; std::invalid_argument beyond).
void write_vtk_hexes(std::ostream& out, const Hex_mesh& mesh, const Vtk_fields& fields = {}, bool binary = false);

}  // namespace hexcomb::io
