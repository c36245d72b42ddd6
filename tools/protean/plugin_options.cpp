#include "tools/protean/plugin_options.hpp"

#include <cstdio>
#include <exception>

#include "controllers/plugins/plugin_registry.hpp"

namespace protean::tools {

bool load_plugins(const std::vector<std::string>& paths) {
  for (const auto& path : paths) {
    try {
      controllers::load_plugin_library(path);
    } catch (const std::exception& e) {
      // PluginError's text names the file and the reason.
      std::fprintf(stderr, "protean: --plugin %s\n", e.what());
      return false;
    }
  }
  return true;
}

}  // namespace protean::tools
