// Progress of long library work as lines of text, for the caller to show or
// log: the library itself never prints (the CLI writes them to stderr when it
// is a terminal).  Empty: nothing is said.
#pragma once

#include <functional>
#include <string>

namespace hexcomb {

using Progress_log = std::function<void(const std::string& line)>;

}  // namespace hexcomb
