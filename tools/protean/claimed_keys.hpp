#pragma once
// Scenario keys a command sets itself in the runs it starts. A --set of one of them would
// be replaced without a word (or replace what the command's own option says), so the
// command refuses it and names what to use instead.

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace protean::tools {

struct ClaimedKey {
  std::string key;      ///< the key path, as errors name it ("mission.laps")
  std::string instead;  ///< what to do instead ("use --laps")
};

/// The message for the first override in `overrides` that sets a claimed key, the key
/// itself, a key inside it or a map that holds it; empty when none does. Malformed
/// overrides are left for the scenario loader to report.
std::optional<std::string> claimed_override_error(const std::string& command, std::span<const std::string> overrides,
                                                  std::span<const ClaimedKey> claimed);

/// Prints that message (if any) and says whether the overrides may be used.
bool overrides_free_of(const std::string& command, std::span<const std::string> overrides,
                       std::span<const ClaimedKey> claimed);

}  // namespace protean::tools
