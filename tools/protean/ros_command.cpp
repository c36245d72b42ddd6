// protean ros SCENARIO: protean's robot driven over ROS 1 (docs/ros.md): the command line;
// the work is in the ROS module (tools/ros/drive_run.cpp).
#include <memory>
#include <string>

#include "tools/protean/commands.hpp"
#include "tools/protean/ros_commands_api.hpp"

namespace protean::tools {

namespace {
int ros_command(const DriveRequest& request) {
  const RosCommands* ros = ros_commands_or_say("ros");
  if (ros == nullptr) return kExitBadInput;
  return ros->drive(request);
}
}  // namespace

Command add_ros_command(CLI::App& app) {
  auto options = std::make_shared<DriveRequest>();
  CLI::App* sub = app.add_subcommand(
      "ros", "Run a scenario driven over ROS 1: /cmd_vel in; /scan, /scan_fto, /odom, /tf, /clock out");
  sub->add_option("scenario", options->run.file, "scenario YAML file or shipped world name")->required();
  sub->add_option("--out", options->run.out_dir, "run folder (default: runs/NAME-DATE-TIME)");
  sub->add_flag("--overwrite", options->run.overwrite, "replace a run already in --out");
  sub->add_option("--set", options->run.overrides, "override a key: key.path=value (repeatable)");
  sub->add_option("--laps", options->run.laps, "laps to complete; sets mission.laps")->check(CLI::NonNegativeNumber);
  sub->add_option("--duration", options->run.duration_s, "simulated-time cap (s); sets duration_s")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-render", options->run.no_render, "do not render images (sets output.render=false)");
  sub->add_flag("--quiet,-q", options->run.quiet, "no progress bar, no summary line");
  sub->add_flag("--realtime", options->realtime,
                "keep the simulated clock to the wall clock and take the latest /cmd_vel (default: lock-step, one "
                "/cmd_vel for each /scan_fto)");
  sub->add_option("--command-timeout", options->command_timeout_s,
                  "lock-step: wall seconds to wait for each /cmd_vel before the run ends as avoider_error")
      ->check(CLI::PositiveNumber);
  sub->add_option("--wait", options->wait_s, "wall seconds to wait for the controller node to connect")
      ->check(CLI::NonNegativeNumber);
  return {sub, [options] { return ros_command(*options); }};
}

}  // namespace protean::tools
