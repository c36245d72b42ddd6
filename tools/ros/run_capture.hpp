#pragma once
// A run folder's run made again, with what the folder does not keep: every scan of the
// real world, every scan the avoider saw and every command. The run is deterministic,
// so running its own resolved scenario.yaml again gives the same run; the re-run's
// trajectory.csv is compared with the folder's, byte for byte, to show it did. Nothing
// here knows ROS: the bag writer (bag_export.hpp) turns this into messages.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "controllers/core/types.hpp"
#include "controllers/fto/fto_filter.hpp"
#include "sim/robot/robot_description.hpp"
#include "sim/run/run_result.hpp"
#include "sim/run/trajectory_table.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::ros_bridge {

/// One scan of the real world, and the pose it was taken from.
struct CapturedScan {
  double t_s = 0.0;
  controllers::Pose2 pose;
  controllers::RangeScan scan;
};

/// One control tick: what the avoider saw and what the wheels were asked for.
struct CapturedDecision {
  double t_s = 0.0;
  controllers::RangeScan sensed;
  controllers::DriveCommand command;
  std::vector<std::int64_t> active_ftos;  ///< indices (FtoRecord::index) active at this tick
};

/// How the re-run compares with the folder's trajectory.csv.
struct TrajectoryCheck {
  bool compared = false;  ///< false: the folder holds no trajectory.csv (a --no-trajectory run)
  bool identical = false;
  std::int64_t rows = 0;                             ///< rows in the re-run's trajectory.csv
  std::optional<std::int64_t> first_difference_row;  ///< 1-based data row where they part
};

struct CapturedRun {
  sim::Scenario scenario;
  sim::RobotDescription robot;
  std::string urdf_xml;         ///< the robot's URDF as read from scenario.robot.urdf
  double stand_height_m = 0.0;  ///< the chassis frame's height over a flat floor
  sim::TrajectoryTable rows;    ///< trajectory.csv's columns
  std::vector<CapturedScan> scans;
  std::vector<CapturedDecision> decisions;
  std::vector<controllers::FtoRecord> ftos;  ///< every FTO that appeared, in order
  sim::RunResult result;
  TrajectoryCheck check;
};

/// Why a folder cannot be exported (no scenario.yaml, a team's folder without its
/// scenario): the message names the folder and what to do.
class CaptureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `run_dir`'s scenario.yaml again (without its FTO-free baseline or images) into
/// `scratch_dir` (which must exist and be empty) and captures it.
CapturedRun capture_run(const std::filesystem::path& run_dir, const std::filesystem::path& scratch_dir);

/// The same for a team's folder (team.json): its team_scenario.yaml run again as a team
/// (sim/run/team_run.hpp), each robot captured and checked against its robotK/.
std::vector<CapturedRun> capture_team(const std::filesystem::path& team_dir, const std::filesystem::path& scratch_dir);

}  // namespace protean::ros_bridge
