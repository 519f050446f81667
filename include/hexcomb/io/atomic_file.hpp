// Writing output files all-or-nothing: the content goes to a temporary file
// beside the target, which is renamed into place only once it is complete.
// The target is the file a path names after following its symbolic links, so
// a link stays a link and its target is what changes.  A SIGINT, SIGTERM or
// SIGHUP while the temporary file exists removes it before the signal takes
// its usual course.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace hexcomb::io {

// An output that could not be written or may not be replaced (as opposed to
// Input_error, a malformed input).  what() is "PATH: cannot write: DETAIL".
class Output_error : public std::runtime_error {
 public:
  Output_error(std::string path, std::string detail);
  const std::string& path() const { return path_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string path_;
  std::string detail_;
};

// The file that writing to path changes: path with its symbolic links
// followed, also when the last one dangles (then the file it names is created).
std::filesystem::path output_target(const std::string& path);

// Throws Output_error unless write_atomically(path, ...) can succeed as far as
// the place goes: the target's directory exists and takes a new file, and an
// existing target is a regular file this user may write by its owner and mode
// bits (decided from the bits, so that root, whom access(2) lets write
// anything, does not replace a read-only or another user's file either).
// Leaves nothing behind.
void check_writable(const std::string& path);

// Writes the content through write() to a temporary file, then renames it
// onto output_target(path), after check_writable's checks; an existing file
// keeps its mode bits.  Throws Output_error when the file cannot be written;
// the target is then left untouched and no temporary file remains.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace hexcomb::io
