#include "tools/protean/claimed_keys.hpp"

#include <cstdio>

#include "sim/scenario/scenario_loader.hpp"

namespace protean::tools {

std::optional<std::string> claimed_override_error(const std::string& command, std::span<const std::string> overrides,
                                                  std::span<const ClaimedKey> claimed) {
  for (const auto& option : overrides) {
    std::string key;
    try {
      key = sim::scenario::override_key_path(option);
    } catch (const sim::ScenarioError&) {
      continue;
    }
    for (const auto& c : claimed) {
      if (sim::scenario::key_path_within(key, c.key) || sim::scenario::key_path_within(c.key, key)) {
        return "--set " + option + ": " + command + " sets " + c.key + " itself, so the --set would be dropped; " +
               c.instead;
      }
    }
  }
  return std::nullopt;
}

bool overrides_free_of(const std::string& command, std::span<const std::string> overrides,
                       std::span<const ClaimedKey> claimed) {
  const auto error = claimed_override_error(command, overrides, claimed);
  if (error) std::fprintf(stderr, "protean: %s\n", error->c_str());
  return !error;
}

}  // namespace protean::tools
