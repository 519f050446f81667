// The corpus text format: blocks of "# name V=<v> F=<f>" followed by F lines
// of four 0-based vertex ids, blocks separated by blank lines (.gz allowed).
#pragma once

#include "hexcomb/io/read_options.hpp"
#include "hexcomb/surface/quad_soup.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace hexcomb::io {

std::vector<Quad_soup> read_corpus_text(const std::string& path, const Read_options& options = {});
void write_corpus_text(std::ostream& out, const Quad_soup& soup);

}  // namespace hexcomb::io
