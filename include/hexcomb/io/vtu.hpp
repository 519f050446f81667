// VTK XML unstructured grids (.vtu), the format ParaView writes by default.
//
// Read: one Piece; its Points and Cells (connectivity, offsets, types) as
// DataArrays inline in ASCII, inline in base64 ("binary"), or appended raw;
// either byte order; header_type UInt32 or UInt64.  Compressed files and
// appended base64 data are refused (rule "unsupported"), as is any size,
// offset or id the data does not bear out: sizes are checked against the
// bytes the file holds before anything is allocated for them.
// Written: appended raw data, little-endian, header_type UInt64; points
// Float64, connectivity and offsets Int64, types UInt8 (12, hexahedron).
#pragma once

#include "hexcomb/io/hex_list.hpp"
#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/vtk_hex.hpp"
#include "hexcomb/io/vtk_legacy.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

// Points and cells, as read_vtk_legacy gives them; cells_line is the line of
// the <Cells> element.
Vtk_data read_vtu(const std::string& path, const Read_options& options = {});
// Hexes (type 12, or 11) as read_vtk_hexes selects them.
Hex_list read_vtu_hexes(const std::string& path, const Read_options& options = {});
// Quads (type 9) as read_vtk_surface selects them.
Quad_soup read_vtu_surface(const std::string& path, const Read_options& options = {});
// The fields become PointData and CellData arrays (Int32 when integral, else
// Float64).  A mesh without coordinates has every point at the origin.
// Throws std::invalid_argument for a field of the wrong length.
void write_vtu_hexes(std::ostream& out, const Hex_mesh& mesh, const Vtk_fields& fields = {});

}  // namespace hexcomb::io
