// A plugin library built against another protean version (its version symbol says so):
// protean refuses it before it registers anything.
#include "controllers/plugins/plugin_registry.hpp"

extern "C" [[gnu::visibility("default")]] const char* protean_plugin_version() { return "0.0.1-elsewhere"; }
extern "C" [[gnu::visibility("default")]] void protean_plugin_register(protean::controllers::PluginRegistry*) {}
