#include "strategy_option.hpp"

#include "command.hpp"

#include <stdexcept>

namespace hexcomb::cli {

void add_strategy_option(CLI::App* sub, std::string& name) {
  sub->add_option("--strategy", name, "auto, search, construct or arrangement")->capture_default_str();
}

Strategy strategy_option(const std::string& name) {
  try {
    return strategy_from_string(name);
  } catch (const std::invalid_argument& e) {
    throw Failure{exit_usage, e.what()};
  }
}

}  // namespace hexcomb::cli
