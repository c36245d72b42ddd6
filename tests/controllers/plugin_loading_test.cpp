// Loading plugin libraries in process: what is taken, what is refused and why, and that a
// refused library leaves the registry as it was. (This binary exports its symbols, as the
// protean program does, so that the plugins' calls into the registry resolve.)
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "controllers/plugins/plugin_registry.hpp"

namespace {

using protean::controllers::load_plugin_library;
using protean::controllers::plugin_registry;
using protean::controllers::PluginError;

bool has_avoider(const std::string& name) {
  for (const auto& [entry, description] : plugin_registry().avoiders()) {
    if (entry == name) return true;
  }
  return false;
}

/// The reason load_plugin_library gives for `path`, or "loaded".
std::string refusal(const std::string& path) {
  try {
    load_plugin_library(path);
  } catch (const PluginError& e) {
    CHECK(e.file() == path);
    CHECK(std::string(e.what()) == path + ": " + e.reason());
    return e.reason();
  }
  return "loaded";
}

}  // namespace

TEST_CASE("a plugin library registers its avoider once, however often it is loaded", "[controllers][plugin]") {
  REQUIRE_FALSE(has_avoider("test_circle"));
  CHECK(refusal(PROTEAN_TEST_PLUGIN) == "loaded");
  CHECK(has_avoider("test_circle"));
  const auto count = plugin_registry().avoiders().size();
  CHECK(refusal(PROTEAN_TEST_PLUGIN) == "loaded");
  CHECK(plugin_registry().avoiders().size() == count);
}

TEST_CASE("libraries that do not fit are refused with the reason, and register nothing", "[controllers][plugin]") {
  const auto before = plugin_registry().avoiders();
  CHECK_THAT(refusal(PROTEAN_TEST_WRONG_VERSION_PLUGIN),
             Catch::StartsWith("built against protean 0.0.1-elsewhere, and this is protean " PROTEAN_VERSION_STRING));
  CHECK_THAT(refusal(PROTEAN_TEST_NO_SYMBOL_PLUGIN), Catch::Contains("not a protean plugin") &&
                                                         Catch::Contains("protean_plugin_version") &&
                                                         Catch::Contains("PROTEAN_PLUGIN_LIBRARY()"));
  // The registration threw after adding an avoider: that avoider is not taken either.
  CHECK(refusal(PROTEAN_TEST_THROWING_PLUGIN) == "its registration threw: the licence file is missing");
  CHECK_FALSE(has_avoider("test_half_registered"));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "protean-plugin-loading-test";
  std::filesystem::create_directories(dir);
  const std::string text = (dir / "notes.so").string();
  std::ofstream(text) << "These are notes, not a library: a file long enough that the loader reads its header.\n";
  CHECK_THAT(refusal(text),
             Catch::StartsWith("not a loadable shared library (") && Catch::Contains("invalid ELF header"));
  CHECK(refusal((dir / "missing.so").string()) == "no such file");
  CHECK(refusal(dir.string()) == "not a file");
  std::filesystem::remove_all(dir);
  CHECK(plugin_registry().avoiders() == before);
}
