// MEDIT / GAMMA .mesh files (ASCII): Vertices and Hexahedra.  Edges,
// Triangles, Quadrilaterals and annotation sections are skipped; a non-empty
// Tetrahedra, Prisms, Pentahedra or Pyramids section is an Input_error
// ("not a hex"), as other volume cells are in every hex reader.
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/hex_list.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

Hex_list read_medit(const std::string& path, const Read_options& options = {});
// MeshVersionFormatted 2 (double precision), Dimension 3, references 0.  A
// mesh without coordinates is written with every vertex at the origin
// (Vertices is what gives the vertex count).
void write_medit(std::ostream& out, const Hex_mesh& mesh);

}  // namespace hexcomb::io
