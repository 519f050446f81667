// Rules the VTK writers (legacy and XML) share for the extra arrays.
#pragma once

#include "hexcomb/io/vtk_hex.hpp"

namespace hexcomb::io::detail {

// std::invalid_argument unless every field has one value per hex
// (cell_data) or per vertex (point_data).
void check_fields(const Hex_mesh& mesh, const Vtk_fields& fields);
// Whether a field is written as integers (int / Int32) rather than doubles.
bool is_integral_field(const std::vector<double>& values);

}  // namespace hexcomb::io::detail
