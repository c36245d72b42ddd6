// protean schema: print the reference of every scenario key (Markdown).
#include <cstdio>

#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

Command add_schema_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("schema", "Print the scenario key reference (Markdown table)");
  return {sub, []() {
            std::fputs(sim::scenario::scenario_reference_markdown().c_str(), stdout);
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace protean::tools
