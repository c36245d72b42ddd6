#pragma once
// One run: the fixed-step loop that ties the physical world to the controllers, in the
// one documented tick order:
//
//   every step k (t = k / step_hz) of the engine (sim/engine/engine.hpp: Bullet at
//   physics_hz, the kinematic robot at the rate of the run's ticks):
//     1. sense    (k % sensor_every == 0)   ray-cast scan of the real world
//        watch    (sensing or control)      the adversaries' sample (position, goal,
//                                           lap), handed to the recording pipeline
//     2. decide   (k % control_every == 0)  mission (the footprint inside the workspace)
//                                           -> the border as a fence, FTO injector and
//                                           other filters (sensed = min(real, fence,
//                                           fictive)) -> avoider
//                                           -> limited (v, omega) -> wheel speed targets
//                                           (an avoider that reports a failure ends the
//                                           run here: avoider_error)
//     3. actuate                            wheel PI loops -> saturated torques
//     4. step                               the engine advances 1 / step_hz
//     5. observe                            wheel slip, contacts, blow-up check
//     6. record   (k % record_every == 0)   a trajectory.csv row, handed to the pipeline
//
// The adversaries and the rows are processed beside the loop, in batches
// (sim/run/recording_pipeline.hpp): the step never waits on them. Nothing moves the
// robot but the wheel torques and contact forces.

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "controllers/core/avoider.hpp"
#include "controllers/core/diff_drive_kinematics.hpp"
#include "controllers/core/sensor_filter.hpp"
#include "controllers/fto/fto_filter.hpp"
#include "controllers/mission/patrol_mission.hpp"
#include "controllers/mission/workspace.hpp"
#include "controllers/strategy/strategy.hpp"
#include "sim/engine/engine.hpp"
#include "sim/metrics/cross_section.hpp"
#include "sim/metrics/run_metrics.hpp"
#include "sim/run/run_folder.hpp"
#include "sim/run/run_result.hpp"

namespace protean::sim {

class Simulation {
 public:
  /// Builds the world and the controllers; throws ScenarioError for bad robot or mesh
  /// files and for an avoider or filter name nobody registered.
  explicit Simulation(const Scenario& scenario);
  ~Simulation();

  /// Runs to the end and writes trajectory.csv, laps.csv and ftos.csv into options.out_dir:
  /// start(options), advance() to the end, finish().
  RunResult run(const RunOptions& options);

  /// Stepping by hand (a notebook, a learning loop): start once, advance as often as
  /// wanted, finish once. The run is the one `run` would make.
  void start(const RunOptions& options);
  /// Steps until simulated time reaches `until_s` or the run ends; true while it goes on.
  bool advance(double until_s);
  /// The run has ended (its mission done, its duration reached, or a failure).
  bool finished() const;
  /// Simulated time of the next step (s).
  double time_s() const;
  /// Writes the files and returns the result; a run not yet ended ends here
  /// (status interrupted).
  RunResult finish();

  /// Scales the command the avoider (and strategy) give, forward speed and turn rate
  /// alike, from the next control tick on: a team's headway control. 1: as they ask.
  void set_speed_factor(double factor) { speed_factor_ = factor; }
  /// A team's coordinated turn-back (the agmon strategy): at the next control tick the
  /// patrol turns round its loop where the robot stands (PatrolMission::turn_back).
  void turn_back() { turn_back_pending_ = true; }
  /// While held (a turn's hold), the robot turns to face its goal as its avoider steers it
  /// and then waits; released, the avoider starts afresh toward the goal.
  void set_held(bool held) { held_ = held; }

  /// Asks a running simulation to stop at the next step (thread- and signal-safe).
  void request_stop() { stop_requested_.store(true); }

  /// The engine the scenario asked for (physics.engine).
  Engine& engine() { return *engine_; }
  const Engine& engine() const { return *engine_; }
  const controllers::RangeScan& real_scan() const { return scan_; }
  const controllers::RangeScan& sensed_scan() const { return sensed_; }
  const Scenario& scenario() const { return scenario_; }
  /// The filter that injects FTOs (a stand-in with none if the chain has no FTO filter).
  const controllers::FtoFilter& injector() const { return *injector_; }
  /// Laps of the mission completed so far.
  std::int64_t laps_completed() const { return mission_.laps_completed(); }
  /// What the run recorded for its metrics (complete after run()).
  const metrics::RunRecord& record() const { return record_; }

 private:
  Scenario scenario_;
  controllers::Workspace workspace_;  ///< the border the mission keeps inside
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<controllers::Avoider> avoider_;
  std::vector<std::unique_ptr<controllers::SensorFilter>> filters_;  ///< the chain, in order
  std::unique_ptr<controllers::Strategy> strategy_;                  ///< how the patrol is made unpredictable
  controllers::FtoFilter* injector_ = nullptr;  ///< the chain's FTO filter, the strategy's, or no_ftos_
  controllers::NoFtos no_ftos_;
  controllers::PatrolMission mission_;
  controllers::CommandLimiter limiter_;
  CrossSectionTracker cross_section_;
  metrics::RunRecord record_;
  controllers::RangeScan scan_;    ///< the last real scan
  controllers::RangeScan sensed_;  ///< the last scan the avoider saw
  double speed_factor_ = 1.0;
  bool turn_back_pending_ = false;
  bool held_ = false;
  std::atomic<bool> stop_requested_{false};
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

}  // namespace protean::sim
