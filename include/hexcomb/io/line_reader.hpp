// Line-by-line reading of text files, gzip-compressed or not, with line
// numbers and whitespace tokenizing for the format readers.  Every reader
// goes through it, so the rules on hostile input hold for all formats: a
// directory is refused, input is capped (Read_options), a text line holding
// a NUL byte is binary data, and a UTF-8 byte order mark is skipped.
#pragma once

#include "hexcomb/io/input_error.hpp"
#include "hexcomb/io/read_options.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hexcomb::io {

// A place in a file, for messages: a reader's current line, or one recorded
// earlier (NASTRAN parses its cards after reading their lines).
struct Location {
  const std::string& file;
  std::size_t line;  // 0 when the place is no line
  [[noreturn]] void fail(const std::string& rule, const std::string& detail) const;
};

class Line_reader {
 public:
  // Opens path (a .gz file is decompressed transparently); throws Input_error
  // ("cannot open", "is a directory").
  explicit Line_reader(const std::string& path, const Read_options& options = {});
  ~Line_reader();
  Line_reader(const Line_reader&) = delete;
  Line_reader& operator=(const Line_reader&) = delete;

  // Reads the next line without its end-of-line; false at end of file.
  // Throws Input_error: "line too long", "binary data in a text file",
  // "input too large", "corrupt file", "cannot read".
  bool next(std::string& line);
  std::size_t line_number() const { return line_number_; }
  const std::string& path() const { return path_; }
  Location location() const { return {path_, line_number_}; }
  // Reads raw bytes (for binary sections, which may hold any byte); false
  // when fewer were available.
  bool read_bytes(char* out, std::size_t n);
  // Skips bytes up to and including the first occurrence of marker (which
  // must not repeat its first byte later, as in "\n$EndNodes"); false when
  // the file ends first.  For sections of binary files a reader passes over.
  bool skip_past(std::string_view marker);
  // The rest of the file as bytes, within Read_options::max_input_bytes.
  std::string read_rest();
  // Bytes taken from the (decompressed) file so far, for messages about
  // binary data, where lines mean nothing.
  std::uint64_t offset() const { return bytes_read_ - (end_ - begin_); }

  [[noreturn]] void fail(const std::string& rule, const std::string& detail) const;

 private:
  // Refills the buffer from the file; false at end of file.
  bool fill();

  std::string path_;
  Read_options options_;
  void* file_ = nullptr;  // gzFile
  std::unique_ptr<char[]> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the unread part of buffer_
  std::uint64_t bytes_read_ = 0;     // decompressed bytes taken from the file
  std::size_t line_number_ = 0;
};

// Splits on blanks (and commas when comma_separated).
std::vector<std::string_view> tokens(std::string_view line, bool comma_separated = false);
// A token as messages quote it: in quotes, cut to 40 bytes (a hostile file's
// token can be megabytes of anything).
std::string quote_token(std::string_view token);
// Parses a whole token as a number; throws Input_error at where on failure
// ("expected an integer", "expected a number").
std::int64_t to_integer(const Location& where, std::string_view token, std::string_view what);
double to_real(const Location& where, std::string_view token, std::string_view what);
// A point coordinate: a finite number.  NaN, infinities and literals beyond
// a double's range (1e999) are refused with rule "non-finite coordinate".
double to_coordinate(const Location& where, std::string_view token, std::string_view what);
// A coordinate read in binary, refused the same way when not finite.
double finite_coordinate(const Location& where, double value, std::string_view what);

inline std::int64_t to_integer(const Line_reader& r, std::string_view token, std::string_view what) {
  return to_integer(r.location(), token, what);
}
inline double to_real(const Line_reader& r, std::string_view token, std::string_view what) {
  return to_real(r.location(), token, what);
}
inline double to_coordinate(const Line_reader& r, std::string_view token, std::string_view what) {
  return to_coordinate(r.location(), token, what);
}

}  // namespace hexcomb::io
