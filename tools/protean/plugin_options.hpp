#pragma once
// `--plugin lib.so`, shared by the commands that build simulations.

#include <string>
#include <vector>

namespace protean::tools {

/// Loads each plugin library in turn; on the first that fails, prints why (naming the
/// option) and returns false.
bool load_plugins(const std::vector<std::string>& paths);

}  // namespace protean::tools
