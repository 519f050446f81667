// The CLI's JSON report path: arbitrary bytes as the file name, rule,
// message, place and detail of an error, and as a mesh name in a result,
// printed by the same code the hexcomb program prints with
// (src/cli/report.cpp).  The property: the text parses as JSON (bytes that
// are not UTF-8 become U+FFFD instead of aborting the program), the error
// object has exactly the documented keys with their types (null where a
// part is absent), numbers come back as given, and strings that are UTF-8
// come back byte for byte.
//
// Input: an exit code byte, a presence byte (bit 0 file, 1 line, 2 where),
// four bytes of line number (least significant first), then rule, message,
// detail, file, where and mesh name, separated by NUL bytes.
#include "fuzz_support.hpp"

#include "report.hpp"

#include <string>
#include <vector>

using namespace hexcomb;

namespace {

bool is_utf8(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

nlohmann::json parsed(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fuzz::fail(std::string("printed JSON does not parse: ") + e.what());
  }
}

void require_string(const nlohmann::json& j, const std::string& given, const char* what) {
  fuzz::require(j.is_string(), what);
  if (is_utf8(given)) fuzz::require(j.get<std::string>() == given, "a UTF-8 string did not come back byte for byte");
}

void require_optional_string(const nlohmann::json& j, const std::optional<std::string>& given, const char* what) {
  if (given) require_string(j, *given, what);
  else fuzz::require(j.is_null(), "an absent part is not null");
}

void check_error(const std::string& text, const cli::Error_report& e) {
  const nlohmann::json j = parsed(text);
  fuzz::require(j.is_object() && j.size() == 1 && j.contains("error"), "not one object with the key error");
  const nlohmann::json& x = j["error"];
  fuzz::require(x.is_object() && x.size() == cli::error_keys.size(), "the error object has other keys");
  for (std::string_view key : cli::error_keys) fuzz::require(x.contains(key), "a documented key is missing");
  fuzz::require(x["exit_code"].is_number_integer() && x["exit_code"] == e.exit_code, "exit_code differs");
  require_string(x["rule"], e.rule, "rule is not a string");
  require_string(x["message"], e.message, "message is not a string");
  require_string(x["detail"], e.detail, "detail is not a string");
  require_optional_string(x["file"], e.file, "file is not a string");
  require_optional_string(x["where"], e.where, "where is not a string");
  if (e.line) fuzz::require(x["line"].is_number_unsigned() && x["line"] == *e.line, "line differs");
  else fuzz::require(x["line"].is_null(), "an absent line is not null");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Missing header bytes read as 0, so every input is one case.
  auto byte = [&](std::size_t i) { return i < size ? data[i] : std::uint8_t{0}; };
  const int exit_code = byte(0);
  const std::uint8_t present = byte(1);
  const std::uint32_t line = std::uint32_t{byte(2)} | std::uint32_t{byte(3)} << 8 | std::uint32_t{byte(4)} << 16 |
                             std::uint32_t{byte(5)} << 24;
  std::vector<std::string> fields(6);
  std::size_t k = 0;
  for (std::size_t i = 6; i < size; ++i) {
    if (data[i] == 0 && k + 1 < fields.size()) ++k;
    else fields[k].push_back(static_cast<char>(data[i]));
  }
  cli::Error_report e;
  e.exit_code = exit_code;
  e.rule = fields[0];
  e.message = fields[1];
  e.detail = fields[2];
  if (present & 1) e.file = fields[3];
  if (present & 2) e.line = line;
  if (present & 4) e.where = fields[4];
  const nlohmann::json error = cli::to_json(e);
  check_error(cli::json_text(error), e);
  check_error(cli::json_text(error, -1), e);

  // A result object, as the commands print one: a mesh name and a file name.
  const nlohmann::json result{{"name", fields[5]}, {"input", fields[3]}, {"hexes", line}};
  const nlohmann::json back = parsed(cli::json_text(result));
  require_string(back["name"], fields[5], "name is not a string");
  require_string(back["input"], fields[3], "input is not a string");
  fuzz::require(back["hexes"] == line, "a number did not come back");
  return 0;
}
