// protean ros's work, in the ROS module (tools/protean/ros_commands_api.hpp): protean
// run's run with its avoider replaced by whatever node publishes /cmd_vel
// (tools/ros/ros_drive_link.hpp): the same physics, wheel slip, mission, metrics and
// adversaries, and the same run folder.
#include <ros/ros.h>

#include <cstdio>
#include <memory>
#include <string>

#include "controllers/plugins/plugin_registry.hpp"
#include "sim/run/team_run.hpp"
#include "sim/scenario/data_paths.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/ros_commands_api.hpp"
#include "tools/ros/ros_drive_link.hpp"

namespace protean::ros_bridge {

int drive_run(const tools::DriveRequest& options) {
  for (const std::string& set : options.run.overrides) {
    if (sim::scenario::key_path_within(sim::scenario::override_key_path(set), "controller.avoider")) {
      std::fprintf(stderr, "protean: ros: --set %s: the avoider of protean ros is the node that publishes /cmd_vel\n",
                   set.c_str());
      return tools::kExitBadInput;
    }
  }
  const sim::Scenario scenario =
      sim::scenario::load_scenario_file(sim::scenario::resolve_scenario_path(options.run.file), options.run.overrides);
  if (sim::TeamRun::needed(scenario)) {
    std::fprintf(stderr,
                 "protean: ros: %s is a team's run (team.size %lld, team.strategy %s%s): protean ros drives one "
                 "robot (not built for teams yet)\n",
                 options.run.file.c_str(), static_cast<long long>(scenario.team.size), scenario.team.strategy.c_str(),
                 scenario.team.robots.empty() ? "" : ", team.robots");
    return tools::kExitBadInput;
  }
  int argc = 1;
  char name[] = "protean";
  char* argv[] = {name, nullptr};
  ros::init(argc, argv, "protean", ros::init_options::NoSigintHandler);
  if (!ros::master::check()) {
    std::fprintf(stderr, "protean: ros: no ROS master at %s (start one: roscore)\n", ros::master::getURI().c_str());
    return tools::kExitBadInput;
  }
  // The run's clock is the nodes' clock.
  ros::param::set("/use_sim_time", true);
  DriveLink link({!options.realtime, options.command_timeout_s});
  controllers::plugin_registry().add_avoider(
      "ros_cmd_vel", "the command a ROS node publishes on /cmd_vel (protean ros)",
      [&link](const controllers::PluginContext&) { return std::make_unique<CmdVelAvoider>(link); });
  tools::RunCommandOptions run = options.run;
  run.overrides.push_back("controller.avoider=ros_cmd_vel");
  // The FTO-free baseline would drive the nodes through a second run, its clock back at 0.
  run.overrides.push_back("metrics.compare_with_fto_free=false");
  if (!options.run.quiet)
    std::printf("protean ros: waiting up to %.0f s for a node that subscribes to /scan_fto and publishes /cmd_vel\n",
                options.wait_s);
  std::fflush(stdout);
  if (!link.wait_for_controller(options.wait_s)) {
    std::fprintf(stderr,
                 "protean: ros: no node subscribed to /scan_fto and published /cmd_vel within %.0f s "
                 "(start one, e.g. tools/ros/examples/lap_controller.py)\n",
                 options.wait_s);
    return tools::kExitBadInput;
  }
  const int status = tools::run_scenario_command(run, [&link](sim::RunOptions& run_options) {
    run_options.on_scan = [&link](const sim::Simulation& simulation, double t_s) { link.scanned(simulation, t_s); };
  });
  ros::shutdown();
  return status;
}
}  // namespace protean::ros_bridge
