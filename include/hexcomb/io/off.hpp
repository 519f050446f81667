// OFF surfaces ("OFF", counts, vertices, faces "4 a b c d"; '#' comments).
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <ostream>
#include <string>

namespace hexcomb::io {

Quad_soup read_off(const std::string& path, const Read_options& options = {});
void write_off(std::ostream& out, const Quad_soup& soup);

}  // namespace hexcomb::io
