#include "hexcomb/io/line_reader.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace hexcomb::io {

namespace {

constexpr std::size_t buffer_size = std::size_t{1} << 17;
constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

// A limit as people say it: "4 GiB", "256 MiB", else in bytes.
std::string size_text(std::uint64_t bytes) {
  if (bytes != 0 && bytes % (std::uint64_t{1} << 30) == 0) return fmt::format("{} GiB", bytes >> 30);
  if (bytes != 0 && bytes % (std::uint64_t{1} << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

// Whether a literal std::from_chars finds out of range is too large for a
// double (rather than too small, which reads as 0).  Its digits and exponent
// together decide (1 followed by 700 zeros and e-10 is 1e690), so strtod,
// which rounds an overflow to infinity, judges it (the program keeps the
// "C" locale, so the decimal point is '.').
bool overflows(std::string_view token) {
  const std::string copy(token);
  return std::isinf(std::strtod(copy.c_str(), nullptr));
}

}  // namespace

Input_error::Input_error(std::string file, std::size_t line, std::string rule, std::string detail)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}: {}: {}", file, line, rule, detail)
                                  : fmt::format("{}: {}: {}", file, rule, detail)),
      file_(std::move(file)),
      line_(line),
      rule_(std::move(rule)),
      detail_(std::move(detail)) {}

void Location::fail(const std::string& rule, const std::string& detail) const {
  throw Input_error(file, line, rule, detail);
}

Line_reader::Line_reader(const std::string& path, const Read_options& options)
    : path_(path), options_(options), buffer_(new char[buffer_size]) {
  // gzopen opens a directory and only the first read fails, as a
  // decompression error; say what it is instead.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Input_error(path, 0, "is a directory", "expected a mesh file");
  file_ = gzopen(path.c_str(), "rb");
  if (!file_) throw Input_error(path, 0, "cannot open", std::strerror(errno));
  gzbuffer(static_cast<gzFile>(file_), 1 << 17);
}

Line_reader::~Line_reader() {
  if (file_) gzclose(static_cast<gzFile>(file_));
}

bool Line_reader::fill() {
  const int got = gzread(static_cast<gzFile>(file_), buffer_.get(), static_cast<unsigned>(buffer_size));
  if (got <= 0) {
    int err = Z_OK;
    const char* message = gzerror(static_cast<gzFile>(file_), &err);
    if (err == Z_ERRNO) fail("cannot read", std::strerror(errno));
    if (err != Z_OK && err != Z_STREAM_END) fail("corrupt file", fmt::format("decompression failed ({})", message));
    return false;
  }
  begin_ = 0;
  end_ = static_cast<std::size_t>(got);
  bytes_read_ += end_;
  if (bytes_read_ > options_.max_input_bytes)
    fail("input too large", fmt::format("more than {} of data (the reader's limit)", size_text(options_.max_input_bytes)));
  return true;
}

bool Line_reader::next(std::string& line) {
  line.clear();
  ++line_number_;  // the line being read, for the messages of fill() and below
  bool any = false;
  while (begin_ < end_ || fill()) {
    any = true;
    const char* start = buffer_.get() + begin_;
    const std::size_t available = end_ - begin_;
    const char* newline = static_cast<const char*>(std::memchr(start, '\n', available));
    const std::size_t take = newline ? static_cast<std::size_t>(newline - start) : available;
    // Checked piece by piece, so that an endless stream without newlines
    // (/dev/zero) stops at once rather than at the line cap.
    if (const void* nul = std::memchr(start, '\0', take))
      fail("binary data in a text file",
           fmt::format("a NUL byte at column {}", line.size() + static_cast<std::size_t>(static_cast<const char*>(nul) - start) + 1));
    if (line.size() + take > options_.max_line_bytes)
      fail("line too long", fmt::format("more than {} on one line (the reader's limit)", size_text(options_.max_line_bytes)));
    line.append(start, take);
    begin_ += take + (newline ? 1 : 0);
    if (newline) break;
  }
  if (!any) {
    --line_number_;
    return false;
  }
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  // Editors on Windows start UTF-8 files with a byte order mark.
  if (line_number_ == 1 && std::string_view(line).starts_with(utf8_bom)) line.erase(0, utf8_bom.size());
  return true;
}

bool Line_reader::read_bytes(char* out, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    if (begin_ == end_ && !fill()) return false;
    const std::size_t chunk = std::min(n - done, end_ - begin_);
    std::memcpy(out + done, buffer_.get() + begin_, chunk);
    begin_ += chunk;
    done += chunk;
  }
  return true;
}

bool Line_reader::skip_past(std::string_view marker) {
  std::size_t matched = 0;
  while (begin_ < end_ || fill()) {
    const char c = buffer_[begin_++];
    matched = c == marker[matched] ? matched + 1 : (c == marker[0] ? 1 : 0);
    if (matched == marker.size()) return true;
  }
  return false;
}

std::string Line_reader::read_rest() {
  std::string out(buffer_.get() + begin_, end_ - begin_);
  begin_ = end_;
  while (fill()) {
    out.append(buffer_.get(), end_);
    begin_ = end_;
  }
  return out;
}

void Line_reader::fail(const std::string& rule, const std::string& detail) const { location().fail(rule, detail); }

std::vector<std::string_view> tokens(std::string_view line, bool comma_separated) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  auto is_sep = [&](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || (comma_separated && c == ',');
  };
  while (i < line.size()) {
    while (i < line.size() && is_sep(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_sep(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t shown = 40;
  if (token.size() <= shown) return fmt::format("'{}'", token);
  return fmt::format("'{}...' ({} bytes)", token.substr(0, shown), token.size());
}

namespace {

// The whole token as a T, or the rule "expected <kind>"; out_of_range is
// left to the caller where a value out of range means something of its own.
template <class T>
std::errc parse_whole(const Location& where, std::string_view token, std::string_view what, const char* kind, T& value,
                      bool out_of_range_ok = false) {
  const char* end = token.data() + token.size();
  const auto [p, ec] = std::from_chars(token.data(), end, value);
  if (p != end || (ec != std::errc() && !(out_of_range_ok && ec == std::errc::result_out_of_range)))
    where.fail(fmt::format("expected {}", kind), fmt::format("{} is {}", what, quote_token(token)));
  return ec;
}

}  // namespace

std::int64_t to_integer(const Location& where, std::string_view token, std::string_view what) {
  std::int64_t value = 0;
  parse_whole(where, token, what, "an integer", value);
  return value;
}

double to_real(const Location& where, std::string_view token, std::string_view what) {
  double value = 0;
  parse_whole(where, token, what, "a number", value);
  return value;
}

double to_coordinate(const Location& where, std::string_view token, std::string_view what) {
  double value = 0;
  if (parse_whole(where, token, what, "a number", value, true) == std::errc::result_out_of_range) {
    if (overflows(token))
      where.fail("non-finite coordinate", fmt::format("{} is {}, beyond the range of a double", what, quote_token(token)));
    return 0.0;
  }
  if (!std::isfinite(value)) where.fail("non-finite coordinate", fmt::format("{} is {}", what, quote_token(token)));
  return value;
}

double finite_coordinate(const Location& where, double value, std::string_view what) {
  if (!std::isfinite(value)) where.fail("non-finite coordinate", fmt::format("{} is {}", what, value));
  return value;
}

}  // namespace hexcomb::io
