// libFuzzer target: the scenario loader and the --set parser. An input is scenario YAML,
// optionally followed by a line "#--set" and one override per line. Bad input must end
// in ScenarioError; anything else (a crash, a sanitizer report, another exception, a
// hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string_view marker = "\n#--set\n";
  const std::size_t split = input.find(marker);
  const std::string_view yaml = input.substr(0, split);
  std::vector<std::string> overrides;
  if (split != std::string_view::npos) {
    std::string_view rest = input.substr(split + marker.size());
    while (!rest.empty()) {
      const std::size_t newline = rest.find('\n');
      overrides.emplace_back(rest.substr(0, newline));
      if (newline == std::string_view::npos) break;
      rest.remove_prefix(newline + 1);
    }
  }
  try {
    protean::sim::scenario::load_scenario_text(yaml, "fuzz.yaml", protean::sim::scenario::worlds_dir(), overrides);
  } catch (const protean::sim::ScenarioError&) {
    // The one way bad input may end.
  }
  return 0;
}
