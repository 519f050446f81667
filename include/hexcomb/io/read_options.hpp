// Limits every reader puts on its input, so that an endless or hostile
// stream (/dev/zero, a FIFO, a gzip bomb) ends in an Input_error instead of
// running forever or exhausting memory.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hexcomb::io {

struct Read_options {
  // Bytes a reader takes from a file, counted after gzip decompression; past
  // them the file is refused with rule "input too large".  The cap bounds
  // memory too: a gigabyte of the shortest vertex lines ("v 0 0 0") is about
  // 134M points, some 3 GB once read.
  std::uint64_t max_input_bytes = std::uint64_t{1} << 30;  // 1 GiB
  // Bytes on one text line, without its end of line; past them the file is
  // refused with rule "line too long".  Generous because some writers put
  // every coordinate of a VTK file on one line; binary sections are not lines.
  std::size_t max_line_bytes = std::size_t{256} << 20;  // 256 MiB
};

}  // namespace hexcomb::io
