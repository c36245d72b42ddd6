// Every file in tests/data/bad/ is a malformed scenario whose first line lists, after
// "# expect:", fragments separated by " | " that the error message must contain.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/scenario/scenario_loader.hpp"

using namespace protean::sim::scenario;
using protean::sim::ScenarioError;

namespace {

std::vector<std::string> expected_fragments(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string tag = "# expect: ";
  REQUIRE(line.rfind(tag, 0) == 0);
  std::vector<std::string> fragments;
  std::string rest = line.substr(tag.size());
  for (std::size_t bar; (bar = rest.find(" | ")) != std::string::npos; rest = rest.substr(bar + 3)) {
    fragments.push_back(rest.substr(0, bar));
  }
  fragments.push_back(rest);
  return fragments;
}

}  // namespace

TEST_CASE("every malformed scenario is refused with file, line, key path and expectation", "[scenario][corpus]") {
  const std::filesystem::path dir = std::filesystem::path(PROTEAN_TEST_DATA_DIR) / "bad";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 30);
  for (const auto& file : files) {
    INFO(file.filename().string());
    std::string message;
    try {
      load_scenario_file(file);
    } catch (const ScenarioError& e) {
      message = e.what();
    }
    REQUIRE_FALSE(message.empty());
    INFO(message);
    CHECK_THAT(message, Catch::Contains("expected"));
    for (const auto& fragment : expected_fragments(file)) CHECK_THAT(message, Catch::Contains(fragment));
  }
}
