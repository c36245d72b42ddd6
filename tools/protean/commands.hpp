#pragma once
// The subcommands of the protean program. Each adds itself to the CLI11 app and returns
// the action to run after parsing; actions return the process exit status.

#include <functional>

#include <CLI/CLI.hpp>

namespace protean::tools {

/// Exit statuses shared by every subcommand.
enum ExitStatus : int {
  kExitOk = 0,
  kExitInternalError = 1,
  kExitBadInput = 2,   ///< the scenario, a file it names or an argument is invalid
  kExitRunFailed = 3,  ///< the run ended early: physics_error, stuck, unreachable, interrupted, output_error
};

/// A subcommand and what to do when it was chosen on the command line.
struct Command {
  CLI::App* app;
  std::function<int()> action;
};

Command add_check_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_schema_command(CLI::App& app);
Command add_table1_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_sensitivity_command(CLI::App& app);
Command add_threat_command(CLI::App& app);
Command add_strategies_command(CLI::App& app);
Command add_team_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_ros_command(CLI::App& app);
Command add_worker_command(CLI::App& app);
Command add_agmon_command(CLI::App& app);
Command add_perimeter_command(CLI::App& app);

}  // namespace protean::tools
