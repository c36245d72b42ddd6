#pragma once
// A team's run: N robots in one world, each the single-robot run of its own scenario
// (sim/run/team_layout.hpp), stepped in one tick order:
//
//   every tick k (the engine's rate; every robot steps at the same rate):
//     1. each robot is told where the others stand (their footprints after tick k - 1),
//        and its speed factor: the following guard (controllers/team/following_guard.hpp)
//        times, under the spacing strategy, the headway rule (headway.hpp)
//        (under the agmon strategy, instead of the headway rule: the team's decision for
//        tick k, a turn-back and the turn's hold, controllers/team/agmon_clock.hpp)
//     2. each robot, in index order, takes its tick k (simulation.hpp)
//
// so that no robot sees another's tick k before its own. A robot whose run has ended
// (its laps done, or a failure) goes off duty: it leaves the world, so that a robot parked
// on the waypoint where its laps ended does not block the others' last lap.
// Each robot writes a run folder of its own, robot0/ .. robotN-1/, and the team a
// team.json (and under agmon decisions.csv, every decision drawn). Teams run on engines that hold other robots (the
// kinematic engine for now).

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "sim/run/agmon_plan.hpp"
#include "sim/run/run_folder.hpp"
#include "sim/run/run_result.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

struct TeamResult {
  RunStatus status = RunStatus::completed;  ///< completed when every robot's run is; else the first robot's that is not
  std::string message;
  std::vector<RunResult> robots;
  std::int64_t collisions = 0;  ///< every robot's contacts, with obstacles and with each other
  double sim_time_s = 0.0;      ///< the longest robot's
  double wall_time_s = 0.0;
};

class TeamRun {
 public:
  /// Builds every robot's run; throws ScenarioError for a team that cannot be placed or an
  /// engine that cannot hold it.
  explicit TeamRun(const Scenario& scenario);
  ~TeamRun();

  /// Whether `scenario` runs as a team: more than one robot, or one whose patrol its team
  /// makes (agmon turns it back, partition gives it a stretch, the long form changes it).
  static bool needed(const Scenario& scenario) {
    return scenario.team.size > 1 || scenario.team.strategy == "agmon" || scenario.team.strategy == "partition" ||
           !scenario.team.robots.empty();
  }

  std::size_t size() const { return robots_.size(); }
  const Scenario& robot_scenario(std::size_t k) const { return scenarios_[k]; }
  /// The agmon strategy's sizes (none for another strategy).
  const std::optional<AgmonPlan>& agmon() const { return agmon_; }
  /// The folder robot k writes under the team's.
  static std::string robot_folder(std::size_t k) { return "robot" + std::to_string(k); }

  /// Runs every robot to its end into options.out_dir/robotK (made here) and writes
  /// team.json and the team's resolved scenario (kScenarioFile) there; options.on_progress
  /// follows robot 0. `each_robot`, when given, sets more of robot k's options (hooks such
  /// as on_scan) before it starts.
  /// `on_frame`, when given, is called after every robot has taken a team tick, at the
  /// scenario's output.frame_rate_hz (which must divide the robots' control rate; else
  /// std::invalid_argument): robot k is robots[k], a robot off duty included.
  using FrameHook = std::function<void(std::span<const Simulation* const> robots, double t_s)>;
  TeamResult run(const RunOptions& options,
                 const std::function<void(std::size_t k, RunOptions& robot_options)>& each_robot = {},
                 const FrameHook& on_frame = {});
  /// Whether a team can draw frames at `scenario`'s output.frame_rate_hz: the rate divides
  /// the robots' control rate, the team's tick.
  static bool frame_rate_fits(const Scenario& scenario);
  /// The team's own resolved scenario in its folder: what the team is made again from
  /// (each robot's scenario.yaml is that robot's alone).
  static constexpr const char* kScenarioFile = "team_scenario.yaml";

  /// Asks every robot to stop at its next tick (thread- and signal-safe).
  void request_stop();

 private:
  Scenario scenario_;
  std::optional<AgmonPlan> agmon_;  ///< the agmon strategy's sizes
  std::vector<Scenario> scenarios_;
  std::vector<std::unique_ptr<Simulation>> robots_;
};

}  // namespace protean::sim
