#include "report.hpp"

#include <iostream>

namespace hexcomb::cli {

std::string json_text(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

void print_json(const nlohmann::json& j) { std::cout << json_text(j) << '\n' << std::flush; }

nlohmann::json to_json(const Error_report& e) {
  auto or_null = [](const auto& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  return {{"error",
           {{"exit_code", e.exit_code},
            {"rule", e.rule},
            {"message", e.message},
            {"file", or_null(e.file)},
            {"line", or_null(e.line)},
            {"where", or_null(e.where)},
            {"detail", e.detail}}}};
}

int report(const Error_report& e, bool json) {
  std::cerr << "hexcomb: " << e.message << '\n';
  if (json) print_json(to_json(e));
  return e.exit_code;
}

}  // namespace hexcomb::cli
