// NASTRAN bulk data: GRID and 8-node CHEXA cards, in free field (commas),
// small fixed field (8 columns) or large fixed field (GRID*, 16 columns),
// with continuation lines (a large-field card continues in large field after
// a '*' or blank marker, in small field after a '+' one).  Any other solid
// element (CTETRA, CPENTA, CPYRAM, ...) is an Input_error ("not a hex");
// other cards, shells included, are skipped; '$' starts a comment.
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/io/hex_list.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

// Vertex ids follow the GRID cards in file order.  A file without any GRID
// card (as the paper's Table 1) gives a mesh without coordinates whose
// vertex ids number the node ids used in increasing order; a file with GRID
// cards must have one for every node used.
Hex_list read_nastran(const std::string& path, const Read_options& options = {});
// Free field: GRID id = vertex + 1, CHEXA id = hex + 1 with property 1.  A
// mesh without coordinates gets no GRID cards.
void write_nastran(std::ostream& out, const Hex_mesh& mesh);

}  // namespace hexcomb::io
