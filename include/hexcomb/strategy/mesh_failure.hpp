// Why mesh_surface() produced no mesh, as a kind the caller maps to its own
// terms (the CLI to its exit codes, the Python module to its exceptions).
#pragma once

#include <stdexcept>
#include <string>

namespace hexcomb {

class Mesh_failure : public std::runtime_error {
 public:
  enum class Kind {
    no_mesh,           // no mesh exists: odd, not a sphere, not 3-connected
    limit,             // a chosen strategy ran out of its time, nodes or hexes
    failed_check,      // a strategy produced a mesh that fails the certificate
    unknown_strategy,  // not a strategy of this build
  };
  // rule names the reason in the words of the surface rules where there is
  // one ("odd", "not 3-connected", "not a sphere"), else it is empty.
  Mesh_failure(Kind kind, const std::string& message, std::string rule = {})
      : std::runtime_error(message), kind_(kind), rule_(std::move(rule)) {}
  Kind kind() const { return kind_; }
  const std::string& rule() const { return rule_; }

 private:
  Kind kind_;
  std::string rule_;
};

}  // namespace hexcomb
