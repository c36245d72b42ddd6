#include "sim/run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "controllers/core/angles.hpp"
#include "controllers/mission/workspace_fence.hpp"
#include "controllers/plugins/plugin_registry.hpp"
#include "controllers/strategy/fto_strategy.hpp"
#include "sim/engine/make_engine.hpp"
#include "sim/metrics/command_tracker.hpp"
#include "sim/metrics/fto_response.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/placement_check.hpp"
#include "sim/run/recording_pipeline.hpp"
#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

namespace {

/// Progress is reported every this much simulated time (2400 steps at 240 Hz).
constexpr std::int64_t kProgressEveryS = 10;

/// Whether step k is one of every `every` steps from `first` on (first, first + every,
/// ...): asked of each k in turn, it needs no division.
class Cadence {
 public:
  Cadence(std::int64_t every, std::int64_t first) : every_(every), next_(first) {}
  bool at(std::int64_t k) {
    if (k != next_) return false;
    next_ += every_;
    return true;
  }

 private:
  std::int64_t every_;
  std::int64_t next_;
};

controllers::CommandLimits limits_of(const controllers::ControllerConfig& c) {
  return {c.cruise_speed_mps, controllers::deg_to_rad(c.max_yaw_rate_degps), c.max_accel_mps2,
          controllers::deg_to_rad(c.max_yaw_accel_degps2)};
}

/// A robot held by its team waits once its heading is this near its goal's bearing (rad),
/// and until then moves no faster than this while it turns (the speed guard's creep, m/s).
constexpr double kFacingRad = 0.2;
constexpr double kHeldCreepMps = 0.05;

controllers::GoToGoalConfig go_to_goal_of(const controllers::ControllerConfig& c) {
  controllers::GoToGoalConfig config;
  config.cruise_speed_mps = c.cruise_speed_mps;
  config.heading_gain = c.heading_gain;
  config.max_yaw_rate_radps = controllers::deg_to_rad(c.max_yaw_rate_degps);
  config.max_accel_mps2 = c.max_accel_mps2;
  return config;
}

void write_laps(const std::filesystem::path& dir, const std::vector<controllers::LapRecord>& laps,
                const std::vector<std::optional<double>>& crossings) {
  std::string text = "lap,start_s,end_s,duration_s,crossing_m\n";
  for (std::size_t i = 0; i < laps.size(); ++i) {
    const auto& lap = laps[i];
    text += std::to_string(lap.index) + "," + sim::format_number(lap.start_s) + "," + sim::format_number(lap.end_s) +
            "," + sim::format_number(lap.end_s - lap.start_s) + "," +
            (i < crossings.size() && crossings[i] ? sim::format_number(*crossings[i]) : "") + "\n";
  }
  write_file_atomic(dir / "laps.csv", text);
}

void write_ftos(const std::filesystem::path& dir, const std::vector<controllers::FtoRecord>& records,
                const std::vector<metrics::FtoResponse>& responses) {
  std::string text =
      "index,t_s,t_a,tau_s,placed_s,side,x1_m,y1_m,x2_m,y2_m,in_way,avoided,"
      "mean_speed_mps,sideways_m,max_heading_change_deg,draw,side_drawn\n";
  for (const auto& r : records) {
    text += std::to_string(r.index) + "," + sim::format_number(r.t_s) + "," + sim::format_number(r.t_a) + "," +
            sim::format_number(r.tau_s) + "," + sim::format_number(r.placed_s) + "," +
            std::to_string(controllers::side_number(r.side)) + "," + sim::format_number(r.a_m.x()) + "," +
            sim::format_number(r.a_m.y()) + "," + sim::format_number(r.b_m.x()) + "," + sim::format_number(r.b_m.y()) +
            "," + (r.in_way ? "1," : "0,") + (r.avoided ? "1," : "0,");
    const auto it = std::find_if(responses.begin(), responses.end(), [&](const auto& x) { return x.index == r.index; });
    if (it != responses.end()) {
      text += sim::format_number(it->mean_forward_mps) + "," + sim::format_number(it->sideways_m) + "," +
              sim::format_number(controllers::rad_to_deg(it->max_heading_change_rad));
    } else {
      text += ",,";  // never seen active (it appeared on the run's last tick)
    }
    text += "," + std::to_string(r.draw) + "," + std::to_string(controllers::side_number(r.side_drawn)) + "\n";
  }
  write_file_atomic(dir / "ftos.csv", text);
}

[[noreturn]] void unknown_plugin(const std::string& key, const std::string& name, const std::string& choices) {
  throw sim::ScenarioError({"scenario", 0, 0}, key, choices + " (or a plugin's, loaded with --plugin or plugins:)",
                           "'" + name + "'");
}

/// Loads the scenario's plugin libraries (each once a process): bad input when one is
/// refused, naming its key, its file and why.
void load_plugins_of(const Scenario& scenario) {
  for (std::size_t i = 0; i < scenario.plugins.size(); ++i) {
    try {
      controllers::load_plugin_library(scenario.plugins[i]);
    } catch (const controllers::PluginError& e) {
      throw sim::ScenarioError({"scenario", 0, 0}, "plugins[" + std::to_string(i) + "]", "a protean plugin library",
                               e.what());
    }
  }
}

/// The scenario as the run uses it: the FTO settings under the strategy's intensity.
Scenario under_strategy(Scenario scenario) {
  scenario.fto = controllers::fto_config_for(scenario.strategy, scenario.fto);
  return scenario;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario)
    : scenario_((load_plugins_of(scenario), under_strategy(scenario))),
      workspace_{scenario_.workspace.min_m, scenario_.workspace.max_m},
      engine_(make_engine(scenario_)),
      mission_(scenario_.mission, scenario_.robot.start_position_m),
      limiter_(limits_of(scenario_.controller)),
      cross_section_(scenario_.metrics) {
  const auto& controller = scenario_.controller;
  if (scenario_.team.size > 1) {
    // A team is N of these, stepped together (sim/run/team_run.hpp): one alone would
    // quietly drop the others.
    throw sim::ScenarioError({"scenario", 0, 0}, "team.size",
                             "1 for one robot's run (a team runs through protean run: sim/run/team_run.hpp)",
                             std::to_string(scenario_.team.size));
  }
  // The robot starts with its whole footprint inside the workspace, or the run would end
  // left_workspace before it began.
  const controllers::Pose2 start{scenario_.robot.start_position_m.x(), scenario_.robot.start_position_m.y(),
                                 controllers::deg_to_rad(scenario_.robot.start_yaw_deg)};
  if (const double inside_m =
          controllers::footprint_inside_distance_m(workspace_, engine_->description().footprint(), start);
      inside_m < 0.0) {
    throw sim::ScenarioError(
        {"scenario", 0, 0}, "robot.start.position_m", "a start whose footprint lies inside the workspace",
        "the robot's body " + sim::format_number(std::round(-inside_m * 1000) / 1000) + " m across its border");
  }
  check_placement(scenario_, engine_->description().name, engine_->description().footprint());
  const auto seed = static_cast<std::uint64_t>(scenario_.seed);
  const controllers::PluginContext context{controller,
                                           scenario_.fto,
                                           scenario_.strategy,
                                           go_to_goal_of(controller),
                                           seed,
                                           engine_->description().footprint(),
                                           workspace_,
                                           scenario_.workspace.fence};
  auto& registry = controllers::plugin_registry();
  try {
    avoider_ = registry.make_avoider(controller.avoider, context);
  } catch (const std::out_of_range& e) {
    unknown_plugin("controller.avoider", controller.avoider, e.what());
  }
  // The border first, so every filter after it sees it as the avoider will.
  if (scenario_.workspace.fence && !scenario_.workspace.walls) {
    filters_.push_back(std::make_unique<controllers::WorkspaceFence>(workspace_));
  }
  for (std::size_t i = 0; i < controller.filters.size(); ++i) {
    try {
      filters_.push_back(registry.make_filter(controller.filters[i], context));
    } catch (const std::out_of_range& e) {
      unknown_plugin("controller.filters[" + std::to_string(i) + "]", controller.filters[i], e.what());
    }
    if (injector_ == nullptr) injector_ = dynamic_cast<controllers::FtoFilter*>(filters_.back().get());
  }
  // An FTO filter in the chain (fto_injector, or a plugin's in its place, as scenario files
  // before strategies had it) is where the fto strategy's FTOs come from: the strategy then
  // adds none of its own.
  const bool chain_has_ftos = injector_ != nullptr;
  const std::string strategy =
      chain_has_ftos && scenario_.strategy.name == "fto" ? std::string("none") : scenario_.strategy.name;
  try {
    strategy_ = registry.make_strategy(strategy, context);
  } catch (const std::out_of_range& e) {
    unknown_plugin("strategy.name", scenario_.strategy.name, e.what());
  }
  if (injector_ == nullptr) injector_ = strategy_->ftos();
  if (injector_ == nullptr) {
    injector_ = &no_ftos_;
    scenario_.fto.enabled = false;  // what the metrics read: this run has no FTOs
  }
  mission_.set_route(strategy_->route());
  strategy_->on_goal(mission_.goal_index(), mission_.goal_m(), scenario_.robot.start_position_m, 0.0);
}

Simulation::~Simulation() = default;

/// The run loop's state between calls of `advance` (everything `run` once kept in locals).
struct Simulation::Loop {
  Loop(Simulation& simulation, const RunOptions& run_options)
      : sim(simulation),
        options(run_options),
        step_hz(sim.engine_->step_hz()),
        sensor_every(step_hz / sim.scenario_.sensor.rate_hz),
        control_every(step_hz / sim.scenario_.controller.rate_hz),
        record_every(step_hz / sim.scenario_.output.trajectory_rate_hz),
        frame_every(step_hz / sim.scenario_.output.frame_rate_hz),
        progress_every(kProgressEveryS * step_hz),
        control_dt_s(1.0 / static_cast<double>(sim.scenario_.controller.rate_hz)),
        duration_s(sim.scenario_.duration_s),
        laps_wanted(sim.scenario_.mission.laps),
        pipeline(options.write_trajectory ? std::optional(options.out_dir / "trajectory.csv") : std::nullopt,
                 options.trajectory_table, sim.record_, options.recording_thread),
        geometry(sim.engine_->drive_geometry()),
        footprint(sim.engine_->description().footprint()),
        tracker(sim.scenario_.metrics.tracking_window_s),
        slip_threshold(sim.scenario_.metrics.slip_threshold),
        profile(options.profile) {
    sim.record_.adversary.emplace(metrics::adversary_settings(sim.scenario_));
    sim.record_.filter_snipers.emplace(metrics::adversary_settings(sim.scenario_),
                                       sim.scenario_.metrics.observer_noise_m,
                                       static_cast<std::uint64_t>(sim.scenario_.seed));
    {
      metrics::DodgeDetectorSettings dodge;
      dodge.waypoints_m = sim.scenario_.mission.waypoints_m;
      dodge.dt_s = 1.0 / static_cast<double>(sim.scenario_.sensor.rate_hz);
      sim.record_.dodges.emplace(dodge);
    }
    sim.record_.ambusher.emplace(
        metrics::AmbushSettings{sim.scenario_.mission.waypoints_m, sim.scenario_.metrics.ambush_spacing_m,
                                sim.scenario_.metrics.ambush_corner_margin_m, sim.scenario_.metrics.hit_radius_m});
    result.status = RunStatus::completed;
    steer_goal_m = sim.mission_.goal_m();
  }

  /// One trajectory row: the state after the step just taken.
  TrajectorySample sample() const {
    const Engine& engine = *sim.engine_;
    return {result.sim_time_s,
            engine.pose(),
            engine.body_velocity(),
            engine.wheel(WheelSide::left),
            engine.wheel(WheelSide::right),
            command,
            sim.mission_.goal_index(),
            sim.avoider_->mode(),
            sim.injector_->active_index().value_or(0),
            tracker.kinematic_pose(),
            tracker.current_error_m()};
  }
  /// Phase timing for benchmarks only: charges the time since the last lap to `slot`.
  void lap(double StepProfile::*slot) {
    if (profile == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    profile->*slot += std::chrono::duration<double>(now - phase_start).count();
    phase_start = now;
  }
  /// One physics step k of the tick order (simulation.hpp); false when the run ends.
  bool tick();
  // The tick's stages, in order. sense, decide, observe and record return false when the
  // run ends in them; the checks (run_ends_before_step, left_workspace, stalled,
  // avoider_failed, goal_found_unreachable) return true when it ends there. Either way
  // result.status says why.
  bool run_ends_before_step(double t_s);       ///< mission done, duration, stop
  void sense(const controllers::Pose2& pose);  ///< 1. scan; what sight feeds
  void watch(const controllers::Pose2& pose, double t_s, bool sensing, bool deciding);  ///< the adversaries' sample
  bool decide(const controllers::Pose2& pose, double t_s);           ///< 2. mission, filters, avoider
  bool advance_mission(const controllers::Pose2& pose, double t_s);  ///< true at a new goal
  bool left_workspace(const controllers::Pose2& pose, double t_s);
  bool stalled(double t_s);
  bool avoider_failed(double t_s);
  bool goal_found_unreachable(double t_s, const Eigen::Vector2d& steer_m);
  bool observe();  ///< 5. faults, slip, contacts
  bool record();   ///< 6. frames, trajectory rows
  void report_progress();

  Simulation& sim;
  RunOptions options;
  const std::int64_t step_hz;  ///< the engine's steps per simulated second (engine.hpp)
  const std::int64_t sensor_every;
  const std::int64_t control_every;
  const std::int64_t record_every;
  const std::int64_t frame_every;
  const std::int64_t progress_every;
  // Which steps sense, decide, draw a frame, write a row and report progress: k % every
  // == 0 (a frame and a row: (k + 1) % every == 0, after the step).
  Cadence sense_steps{sensor_every, 0}, decide_steps{control_every, 0}, frame_steps{frame_every, frame_every},
      row_steps{record_every, record_every}, progress_steps{progress_every, 0};
  const double control_dt_s;
  const double duration_s;
  const std::int64_t laps_wanted;
  RecordingPipeline pipeline;  ///< trajectory rows and the adversaries' samples, beside the loop
  const controllers::DiffDriveGeometry geometry;
  const controllers::BodyFootprint footprint;
  metrics::CommandTracker tracker;
  metrics::FtoResponseTracker responses;
  const double slip_threshold;
  StepProfile* const profile;
  std::chrono::steady_clock::time_point phase_start = std::chrono::steady_clock::now();
  std::optional<Eigen::Vector2d> last_sensed_m;
  double driven_m = 0.0;
  controllers::DriveCommand command;
  RunResult result;
  bool touching_obstacle = false;
  bool second_part_started = false;        ///< the filter snipers' second part has begun
  bool avoiding = false;                   ///< the avoider was going round an obstacle at the last control tick
  bool fto_was_active = false;             ///< an FTO was active at the last control tick
  bool was_held = false;                   ///< the team held the robot at the last control tick
  double held_since_s = 0.0;               ///< when the team's hold began
  Eigen::Vector2d steer_goal_m{0.0, 0.0};  ///< where the avoider steered at the last control tick
  // When an FTO was last active, and the avoider's last finding of an unreachable goal.
  double fto_active_at_s = -std::numeric_limits<double>::infinity();
  double verdict_at_s = -std::numeric_limits<double>::infinity();
  std::int64_t k = 0;
  bool ended = false;
  double wall_s = 0.0;  ///< time spent in advance()
};

bool Simulation::Loop::tick() {
  const double t_s = static_cast<double>(k) / static_cast<double>(step_hz);
  if (run_ends_before_step(t_s)) return false;
  // The pose is read where it is used: on sensing and control ticks only.
  const bool sensing = sense_steps.at(k);
  const bool deciding = decide_steps.at(k);
  const controllers::Pose2 pose = sensing || deciding ? sim.engine_->pose() : controllers::Pose2{};
  lap(&StepProfile::observe_s);
  if (sensing) {
    sense(pose);
    if (options.on_scan) options.on_scan(sim, t_s);
  }
  if (sensing || deciding) watch(pose, t_s, sensing, deciding);
  if (deciding && !decide(pose, t_s)) return false;
  sim.engine_->step();
  lap(&StepProfile::physics_s);
  ++result.physics_steps;
  result.sim_time_s = static_cast<double>(k + 1) / static_cast<double>(step_hz);
  if (!observe()) return false;
  lap(&StepProfile::observe_s);
  if (!record()) return false;
  report_progress();
  ++k;
  return true;
}

bool Simulation::Loop::run_ends_before_step(double t_s) {
  if (sim.mission_.finished()) return true;
  if (duration_s > 0.0 && t_s >= duration_s) {
    result.status = RunStatus::duration_reached;
    return true;
  }
  if (sim.stop_requested_.load()) {
    result.status = RunStatus::interrupted;
    result.message = "stopped on request";
    return true;
  }
  return false;
}

void Simulation::Loop::sense(const controllers::Pose2& pose) {
  controllers::RangeScan& scan = sim.scan_;
  metrics::RunRecord& record = sim.record_;
  sim.engine_->sense(scan);
  lap(&StepProfile::sense_s);
  if (last_sensed_m) driven_m += (pose.position_m() - *last_sensed_m).norm();
  last_sensed_m = pose.position_m();
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    if (scan.hit(i))
      record.min_clearance_m = std::min(record.min_clearance_m.value_or(scan.range_m[i]), scan.range_m[i]);
  }
  lap(&StepProfile::record_s);
}

void Simulation::Loop::watch(const controllers::Pose2& pose, double t_s, bool sensing, bool deciding) {
  // What an outsider sees, for the adversaries beside the loop: the snipers, filters and
  // dodge detector at the sensing rate, the ambusher at the control rate.
  metrics::Observation seen;
  seen.t_s = t_s;
  seen.position_m = pose.position_m();
  seen.goal_index = static_cast<std::uint32_t>(sim.mission_.goal_index());
  seen.lap = sim.mission_.laps_completed() + 1;
  seen.flags = static_cast<std::uint8_t>((sensing ? metrics::Observation::kSensed : 0) |
                                         (deciding ? metrics::Observation::kControl : 0));
  // The run's second part, for the snipers that tune themselves on the first: from half
  // the laps wanted (half the duration without a lap target; none for a single lap).
  if (sensing && !second_part_started &&
      (laps_wanted >= 2 ? 2 * sim.mission_.laps_completed() >= laps_wanted
                        : laps_wanted == 0 && 2.0 * t_s >= duration_s)) {
    seen.flags |= metrics::Observation::kSecondPartAfter;
    second_part_started = true;
  }
  pipeline.observe(seen);
  lap(&StepProfile::record_s);
}

bool Simulation::Loop::decide(const controllers::Pose2& pose, double t_s) {
  controllers::PatrolMission& mission = sim.mission_;
  metrics::RunRecord& record = sim.record_;
  tracker.advance(pose, command, k == 0 ? 0.0 : control_dt_s);  // the command in force since the last tick
  sim.cross_section_.observe(pose.position_m());
  bool new_goal = advance_mission(pose, t_s);
  if (mission.finished()) return false;
  if (sim.turn_back_pending_) {
    sim.turn_back_pending_ = false;
    if (mission.turn_back(pose.position_m(), t_s)) {
      sim.avoider_->reset_goal();
      sim.strategy_->on_goal(mission.goal_index(), mission.goal_m(), pose.position_m(), t_s);
      new_goal = true;
    }
  }
  if (left_workspace(pose, t_s)) return false;
  const double no_progress_s = mission.time_without_progress_s(t_s);
  record.longest_no_progress_s = std::max(record.longest_no_progress_s, no_progress_s);
  if (!sim.held_ && stalled(t_s)) return false;  // a team's hold is excused (below)
  // The interface block: the avoider sees min(real, fictive) and nothing else.
  controllers::RangeScan& sensed = sim.sensed_;
  sensed = sim.scan_;
  const controllers::FilterContext context{t_s, pose, mission.goal_m(), avoiding, no_progress_s};
  for (auto& filter : sim.filters_) filter->apply(context, sensed);
  sim.strategy_->filter(context, sensed);
  // Where the avoider steers: the goal, or the strategy's point on the way to it (a
  // change of it is a new goal to the avoider, as a waypoint is).
  const Eigen::Vector2d steer_m = sim.strategy_->steer_goal(context);
  if (!new_goal && steer_m != steer_goal_m) sim.avoider_->reset_goal();
  steer_goal_m = steer_m;
  const bool fto_active = sim.injector_->active_index().has_value();
  // An FTO passed, the robot rejoins the straight line toward the waypoint from where it
  // is (the paper's algorithm): the avoider starts afresh toward its goal, with nothing
  // of what it chose facing a fictive obstacle (as at a new waypoint).
  if (fto_was_active && !fto_active) sim.avoider_->reset_goal();
  fto_was_active = fto_active;
  if (fto_active) fto_active_at_s = t_s;
  responses.observe(sim.injector_->active_index().value_or(0), pose, sim.engine_->body_velocity().forward_mps);
  controllers::DriveCommand request = sim.strategy_->shape(context, sim.avoider_->step(pose, sensed, steer_m, t_s));
  // Held by its team (a turn's hold): the avoider turns the robot toward its new goal (its
  // guard keeping the footprint's swing off walls), at no more than a creep, and once the
  // robot faces the goal it waits there; released, the avoider starts afresh toward the goal.
  if (sim.held_ && !was_held) held_since_s = t_s;
  if (!sim.held_ && was_held) mission.excuse_stall(t_s - held_since_s);
  if (sim.held_) {
    const Eigen::Vector2d to_goal = mission.goal_m() - pose.position_m();
    const double error_rad = controllers::wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - pose.yaw_rad);
    request.v_mps = std::clamp(request.v_mps, -kHeldCreepMps, kHeldCreepMps);
    if (std::abs(error_rad) < kFacingRad) request = {};
  } else if (was_held) {
    sim.avoider_->reset_goal();
  }
  was_held = sim.held_;
  if (sim.speed_factor_ != 1.0) {
    request.v_mps *= sim.speed_factor_;
    request.omega_radps *= sim.speed_factor_;
  }
  if (avoider_failed(t_s)) return false;
  avoiding = sim.avoider_->avoiding();
  if (sim.avoider_->mode() != "to_goal") sim.injector_->mark_active_avoided();
  if (goal_found_unreachable(t_s, steer_m)) return false;
  command = sim.limiter_.limit(request, control_dt_s);
  sim.engine_->set_wheel_targets(controllers::wheel_speeds_for(command, geometry));
  lap(&StepProfile::decide_s);
  if (options.on_decision) options.on_decision(sim, t_s, command);
  return true;
}

bool Simulation::Loop::advance_mission(const controllers::Pose2& pose, double t_s) {
  controllers::PatrolMission& mission = sim.mission_;
  metrics::RunRecord& record = sim.record_;
  const std::int64_t laps_before = mission.laps_completed();
  const std::size_t goal_before = mission.goal_index();
  const bool new_goal = mission.update(pose.position_m(), t_s);
  if (new_goal) {
    record.visits.visit(goal_before, t_s);
    sim.avoider_->reset_goal();
    record.path_marks.emplace_back(t_s, driven_m);
    sim.strategy_->on_goal(mission.goal_index(), mission.goal_m(), pose.position_m(), t_s);
  }
  if (mission.laps_completed() > laps_before) record.crossings.push_back(sim.cross_section_.take_lap_crossing());
  return new_goal;
}

bool Simulation::Loop::left_workspace(const controllers::Pose2& pose, double t_s) {
  // The safety net: the footprint crossed the border (the mechanisms that keep it inside
  // are the fence and the FTOs' border rule; a run should never end here).
  const double inside_m = controllers::footprint_inside_distance_m(sim.workspace_, footprint, pose);
  if (inside_m >= 0.0) return false;
  result.status = RunStatus::left_workspace;
  result.message = "the robot's footprint left the workspace by " +
                   sim::format_number(std::round(-inside_m * 1000) / 1000) + " m with the robot at (" +
                   sim::format_number(std::round(pose.x_m * 100) / 100) + ", " +
                   sim::format_number(std::round(pose.y_m * 100) / 100) +
                   ") at t = " + sim::format_number(std::round(t_s * 10) / 10) + " s";
  return true;
}

bool Simulation::Loop::stalled(double t_s) {
  // Stuck: neither nearer the goal nor on new ground (a square not entered, or not
  // crossed in this direction) for the timeout: a long way round an obstacle is not
  // stuck, however long it keeps away from the goal, nor is that way retraced.
  const double timeout_s = sim.scenario_.mission.stuck_timeout_s;
  if (sim.mission_.time_stalled_s(t_s) <= timeout_s) return false;
  result.status = RunStatus::stuck;
  result.message = "no progress toward waypoint " + std::to_string(sim.mission_.goal_index()) +
                   " and no new ground for " + sim::format_number(timeout_s) + " s";
  return true;
}

bool Simulation::Loop::avoider_failed(double t_s) {
  const auto failure = sim.avoider_->failure();
  if (!failure) return false;
  // The avoider itself failed (a Python avoider raised): the run ends at this tick.
  result.status = RunStatus::avoider_error;
  result.message = "the avoider failed at t = " + sim::format_number(t_s) + " s: " + *failure;
  return true;
}

bool Simulation::Loop::goal_found_unreachable(double t_s, const Eigen::Vector2d& steer_m) {
  // (Only the patrol's own waypoints can be found unreachable: a strategy's are dropped.)
  const auto verdict = sim.avoider_->unreachable();
  if (!verdict || verdict->at_s <= verdict_at_s || steer_m != sim.mission_.goal_m()) return false;
  verdict_at_s = verdict->at_s;
  // A loop round an obstacle that was partly fictive proves nothing about the world.
  if (fto_active_at_s >= verdict->since_s) return false;
  const Eigen::Vector2d& goal = sim.mission_.goal_m();
  result.status = RunStatus::unreachable;
  result.message = "waypoint " + std::to_string(sim.mission_.goal_index()) + " at (" + sim::format_number(goal.x()) +
                   ", " + sim::format_number(goal.y()) +
                   ") is unreachable: following the obstacle in the way, the robot went all the way round (" +
                   sim::format_number(std::round(verdict->loop_m * 10.0) / 10.0) +
                   " m, from t = " + sim::format_number(std::round(verdict->since_s * 10.0) / 10.0) + " s to " +
                   sim::format_number(std::round(t_s * 10.0) / 10.0) + " s) without finding a way nearer to it";
  return true;
}

bool Simulation::Loop::observe() {
  const Engine& engine = *sim.engine_;
  if (const auto fault = engine.fault()) {
    // The state that ended the run is the last row: it is what a person debugging needs.
    if (options.write_trajectory) pipeline.row(sample());
    result.status = fault->kind == EngineFaultKind::runaway_motor ? RunStatus::motor_error : RunStatus::physics_error;
    result.message = fault->message;
    result.error_time_s = result.sim_time_s;
    return false;
  }
  for (const WheelSide side : {WheelSide::left, WheelSide::right}) {
    const std::optional<WheelState> wheel = engine.wheel(side);
    if (wheel && wheel->in_contact) sim.record_.slip.add(std::abs(wheel->slip_ratio), slip_threshold);
  }
  const bool touching = engine.touches_obstacle();
  if (touching && !touching_obstacle) {
    ++result.collisions;
    if (result.collision_events.size() < RunResult::kMaxCollisionEvents) {
      const controllers::Pose2 now = engine.pose();
      result.collision_events.push_back({result.sim_time_s, now.x_m, now.y_m});
    }
  }
  touching_obstacle = touching;
  if (const auto offset = engine.joint_offset_error_m()) {
    result.max_joint_offset_error_m = std::max(result.max_joint_offset_error_m.value_or(0.0), *offset);
  }
  return true;
}

bool Simulation::Loop::record() {
  if (frame_steps.at(k + 1) && options.on_frame) options.on_frame(sim, result.sim_time_s);
  if (!row_steps.at(k + 1) || !options.write_trajectory) return true;
  pipeline.row(sample());
  lap(&StepProfile::record_s);
  const std::optional<double> failed_s = pipeline.failed_row_t_s();
  if (!failed_s) return true;
  result.status = RunStatus::output_error;
  result.message = "writing trajectory.csv failed at t = " + sim::format_number(*failed_s) +
                   " s (disk full, a file size limit, or the folder gone)";
  return false;
}

void Simulation::Loop::report_progress() {
  if (!progress_steps.at(k) || !options.on_progress) return;
  RunProgress progress;
  progress.sim_time_s = result.sim_time_s;
  progress.laps_completed = sim.mission_.laps_completed();
  double fraction = duration_s > 0.0 ? result.sim_time_s / duration_s : 0.0;
  if (laps_wanted > 0) {
    fraction =
        std::max(fraction, static_cast<double>(sim.mission_.laps_completed()) / static_cast<double>(laps_wanted));
  }
  progress.fraction = fraction;
  options.on_progress(progress);
}

RunResult Simulation::run(const RunOptions& options) {
  start(options);
  advance(std::numeric_limits<double>::infinity());
  return finish();
}

void Simulation::start(const RunOptions& options) {
  if (loop_) throw std::logic_error("Simulation::start: a simulation runs once");
  loop_ = std::make_unique<Loop>(*this, options);
}

bool Simulation::advance(double until_s) {
  if (!loop_) throw std::logic_error("Simulation::advance before start");
  Loop& loop = *loop_;
  if (loop.ended) return false;
  const auto wall_start = std::chrono::steady_clock::now();
  loop.phase_start = wall_start;
  while (static_cast<double>(loop.k) / static_cast<double>(loop.step_hz) < until_s) {
    if (!loop.tick()) {
      loop.ended = true;
      break;
    }
  }
  loop.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return !loop.ended;
}

bool Simulation::finished() const { return loop_ && loop_->ended; }

double Simulation::time_s() const {
  return loop_ ? static_cast<double>(loop_->k) / static_cast<double>(loop_->step_hz) : 0.0;
}

RunResult Simulation::finish() {
  if (!loop_) throw std::logic_error("Simulation::finish before start");
  Loop& loop = *loop_;
  if (!loop.ended) {
    // Ended by hand before the mission did: the run stops where it is.
    loop.ended = true;
    loop.result.status = RunStatus::interrupted;
    loop.result.message = "stopped by hand at t = " + sim::format_number(time_s()) + " s";
  }
  RunResult result = loop.result;
  result.laps_completed = mission_.laps_completed();
  result.path_length_m = loop.driven_m;
  const auto drain_start = std::chrono::steady_clock::now();
  try {
    // A failed write leaves trajectory.csv.part: no reader takes it for a result.
    loop.pipeline.finish(result.status != RunStatus::output_error);
    if (const auto failed_s = loop.pipeline.failed_row_t_s(); failed_s && result.status != RunStatus::output_error) {
      // A row the pipeline met after the loop's last look (the run's last rows).
      result.status = RunStatus::output_error;
      result.message = "writing trajectory.csv failed at t = " + sim::format_number(*failed_s) +
                       " s (disk full, a file size limit, or the folder gone)";
    }
    // The run's time includes waiting for the rows and samples still on their way.
    loop.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - drain_start).count();
    write_laps(loop.options.out_dir, mission_.laps(), record_.crossings);
    loop.responses.finish();
    write_ftos(loop.options.out_dir, injector_->records(), loop.responses.responses());
  } catch (const std::exception& e) {
    result.status = RunStatus::output_error;
    result.message = e.what();
  }
  result.wall_time_s = loop.wall_s;
  if (StepProfile* const profile = loop.profile) {
    profile->steps += result.physics_steps;
    profile->beside_s += loop.pipeline.busy_s();
    profile->waiting_s += loop.pipeline.waited_s();
  }
  record_.laps = mission_.laps();
  record_.ftos = injector_->records();
  record_.reach_errors_m = mission_.reach_errors_m();
  record_.tracking_errors_m = loop.tracker.window_errors_m();
  record_.fto_responses = loop.responses.responses();
  record_.fto_holds = injector_->holds();
  result.ftos = static_cast<std::int64_t>(injector_->records().size());
  return result;
}

}  // namespace protean::sim
