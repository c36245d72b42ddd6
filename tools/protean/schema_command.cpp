// protean schema: print the reference of every scenario key (Markdown), and the names the
// registry knows (the built-ins, and a plugin's with --plugin).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "controllers/plugins/plugin_registry.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/plugin_options.hpp"

namespace protean::tools {

namespace {

/// The registered avoiders, filters and strategies as a Markdown table.
std::string registered_names() {
  const auto& registry = controllers::plugin_registry();
  std::string text =
      "\n## Registered names\n\nWhat `controller.avoider`, `controller.filters` and `strategy.name` may name "
      "(with `--plugin`, a plugin's too):\n\n| kind | name | what it is |\n|---|---|---|\n";
  const auto rows = [&text](const char* kind, const std::vector<std::pair<std::string, std::string>>& entries) {
    for (const auto& [name, description] : entries)
      text += std::string("| ") + kind + " | `" + name + "` | " + description + " |\n";
  };
  rows("avoider", registry.avoiders());
  rows("filter", registry.filters());
  rows("strategy", registry.strategies());
  return text;
}

}  // namespace

Command add_schema_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("schema", "Print the scenario key reference and the registered names (Markdown)");
  auto plugins = std::make_shared<std::vector<std::string>>();
  sub->add_option("--plugin", *plugins, "load a plugin library first: its names join the list (repeatable)");
  return {sub, [plugins]() {
            if (!load_plugins(*plugins)) return static_cast<int>(kExitBadInput);
            std::fputs(sim::scenario::scenario_reference_markdown().c_str(), stdout);
            std::fputs(registered_names().c_str(), stdout);
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace protean::tools
