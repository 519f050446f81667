// Hex meshes as Gmsh MSH 2.2 or 4.1 ASCII, or 4.1 binary (element type 5).
// Reading goes through read_msh; node tags become vertex ids in order of
// appearance.
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/hex_list.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

// Hexes (type 5); elements of dimension 0..2 are skipped, any other volume
// element is an Input_error ("not a hex").
Hex_list read_msh_hexes(const std::string& path, const Read_options& options = {});
// version is 2.2 or 4.1; binary (4.1 only) writes `4.1 1 8` in this
// machine's byte order.  Node tag = vertex + 1, element tag = hex + 1.  A
// mesh without coordinates is written with every node at the origin.
// std::invalid_argument for another version, or binary 2.2.
void write_msh_hexes(std::ostream& out, const Hex_mesh& mesh, double version = 4.1, bool binary = false);

}  // namespace hexcomb::io
