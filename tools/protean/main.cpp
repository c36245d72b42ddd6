// protean: headless patrol-robot simulations with fictive-temporary obstacles.
#include <csignal>
#include <cstdio>
#include <exception>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/text/scenario_error.hpp"
#include "tools/protean/commands.hpp"

int main(int argc, char** argv) {
  using namespace protean::tools;
  // Past a file size limit a write fails (and the run says so) instead of killing us.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"protean: a patrol robot made unpredictable by fictive-temporary obstacles"};
  app.require_subcommand(1, 1);
  const std::vector<Command> commands{
      add_run_command(app),     add_check_command(app),       add_table1_command(app), add_render_command(app),
      add_schema_command(app),  add_bench_command(app),       add_sweep_command(app),  add_merge_command(app),
      add_compare_command(app), add_sensitivity_command(app), add_threat_command(app), add_strategies_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "protean: %s\nRun 'protean --help' for usage.\n", e.what());
    return kExitBadInput;
  }
  try {
    for (const Command& command : commands) {
      if (command.app->parsed()) return command.action();
    }
  } catch (const protean::sim::ScenarioError& e) {
    // Bad input found by any command (a scenario, a sweep file, a URDF or mesh it names)
    // before it wrote anything: said once here for every command.
    std::fprintf(stderr, "protean: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: internal error: %s\n", e.what());
    return kExitInternalError;
  }
  return kExitInternalError;
}
