// Wavefront OBJ surfaces: "v x y z" and "f a b c d" (1-based, v/vt/vn and
// negative indices allowed); every face must be a quad.
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

Quad_soup read_obj(const std::string& path, const Read_options& options = {});
void write_obj(std::ostream& out, const Quad_soup& soup);

}  // namespace hexcomb::io
