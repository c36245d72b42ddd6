#include "tools/protean/command_line.hpp"

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "sim/run/versions.hpp"
#include "sim/scenario/data_paths.hpp"
#include "sim/text/scenario_error.hpp"
#include "tools/protean/build_commit.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

namespace {

/// What `protean --version` prints: the version, the commit, what it was built with and
/// where it finds its shipped worlds.
std::string version_text() {
  std::string text;
  std::string built_with;
  for (const auto& [name, version] : sim::dependency_versions()) {
    if (name == "protean") {
      text = "protean " + version + " (commit " + build_commit() + ")\n";
    } else {
      built_with += (built_with.empty() ? "" : ", ") + name + " " + version;
    }
  }
  return text + "built with " + built_with + "\nworlds: " + sim::scenario::worlds_dir().string();
}

}  // namespace

int run_command_line(const std::vector<std::string>& arguments) {
  CLI::App app{"protean: a patrol robot made unpredictable by fictive-temporary obstacles"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", version_text(),
                       "print the version, the commit, the libraries and where the worlds are");
  const std::vector<Command> commands{
      add_run_command(app),     add_check_command(app),       add_table1_command(app),    add_render_command(app),
      add_schema_command(app),  add_bench_command(app),       add_sweep_command(app),     add_merge_command(app),
      add_compare_command(app), add_sensitivity_command(app), add_threat_command(app),    add_strategies_command(app),
      add_worker_command(app),  add_agmon_command(app),       add_perimeter_command(app), add_team_command(app),
      add_export_command(app),  add_ros_command(app)};
  try {
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
    app.parse(reversed);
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

}  // namespace protean::tools
