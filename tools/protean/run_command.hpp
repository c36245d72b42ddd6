#pragma once
// protean run's options and the run it makes, for the commands that run a scenario the
// way it does (protean ros drives the same run from ROS).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/run/run_folder.hpp"

namespace protean::tools {

struct RunCommandOptions {
  std::string file;
  std::string out_dir;
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  std::vector<std::int64_t> laps_shown;
  bool frames = false;
  bool video = false;
  std::int64_t fps = 0;
  std::vector<int> frame_size_px;
  std::string camera;
  double duration_s = -1.0;
  std::int64_t laps = -1;
  bool quiet = false;
  bool no_render = false;
  bool no_trajectory = false;
  bool as_team = false;  ///< a team's folders even for one robot (--team)
  bool overwrite = false;
  std::string progress_file;
};

/// What `protean run` does with `options`; `adjust`, when given, sets more of the run's
/// options (hooks such as on_scan) just before a single robot's run starts. Returns the
/// exit status.
int run_scenario_command(const RunCommandOptions& options, const std::function<void(sim::RunOptions&)>& adjust = {});

}  // namespace protean::tools
