// The --strategy option of `mesh` and `bench mesh`: kept as the name given
// (bench mesh reports it so), turned into a Strategy when the command runs.
#pragma once

#include "hexcomb/mesher/mesher.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace hexcomb::cli {

void add_strategy_option(CLI::App* sub, std::string& name);
// strategy_from_string; an unknown name is a usage error (exit 2) with its message.
Strategy strategy_option(const std::string& name);

}  // namespace hexcomb::cli
