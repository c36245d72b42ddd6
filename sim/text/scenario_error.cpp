#include "sim/text/scenario_error.hpp"

namespace protean::sim {

std::string SourceLocation::to_string() const {
  std::string text = origin;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  return text;
}

namespace {
std::string compose(const SourceLocation& where, const std::string& key_path, const std::string& expected,
                    const std::string& found) {
  std::string text = where.to_string() + ": ";
  if (!key_path.empty()) text += key_path + ": ";
  text += "expected " + expected;
  if (!found.empty()) text += ", found " + found;
  return text;
}
}  // namespace

ScenarioError::ScenarioError(SourceLocation where, std::string key_path, std::string expected, std::string found)
    : std::runtime_error(compose(where, key_path, expected, found)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

}  // namespace protean::sim
