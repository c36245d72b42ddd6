#include "sim/run/team_run.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "controllers/geometry/closed_loop.hpp"
#include "controllers/team/following_guard.hpp"
#include "controllers/team/grid_pace.hpp"
#include "controllers/team/headway.hpp"
#include "sim/engine/footprint_world.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/run_scenario.hpp"
#include "sim/run/team_adversaries.hpp"
#include "sim/run/team_layout.hpp"
#include "sim/run/team_metrics.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/number_format.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

namespace {

/// The rate the team samples its robots' centres at for team.json's figures (Hz).
constexpr std::int64_t kTrackRateHz = 10;

}  // namespace

TeamRun::TeamRun(const Scenario& scenario) : scenario_(scenario) {
  // Robot 0 as written first: its body is the team's.
  Scenario first = scenario;
  first.team.size = 1;
  // As team_robot_scenarios makes robot 0: no FTO-free twin of a robot in a team.
  first.metrics.compare_with_fto_free = false;
  auto lead = std::make_unique<Simulation>(first);
  if (scenario.team.strategy == "agmon") agmon_ = agmon_plan(scenario);
  scenarios_ = team_robot_scenarios(scenario, lead->engine().description().footprint());
  // partition moves robot 0 too, onto its own stretch, and the long form may change it.
  if (scenario.team.strategy == "partition" || !scenario.team.robots.empty())
    lead = std::make_unique<Simulation>(scenarios_.front());
  robots_.push_back(std::move(lead));
  for (std::size_t k = 1; k < scenarios_.size(); ++k) robots_.push_back(std::make_unique<Simulation>(scenarios_[k]));
  // Every robot's body, as built (the long form may give a robot a URDF of its own), clear
  // of the others at the start.
  std::vector<FootprintWorld::Mover> placed;
  for (std::size_t k = 0; k < robots_.size(); ++k) {
    const Engine& engine = robots_[k]->engine();
    const auto corners = controllers::footprint_corners_W(engine.description().footprint(), engine.pose());
    const std::vector<Eigen::Vector2d> body(corners.begin(), corners.end());
    if (FootprintWorld::overlaps_any(placed, body)) {
      throw ScenarioError(
          {"scenario", 0, 0}, k < scenario.team.robots.size() ? "team.robots[" + std::to_string(k) + "]" : "team.size",
          "robots whose bodies are clear of each other at the start",
          "robot " + std::to_string(k) + " (" + engine.description().name + ") at " + format_number(engine.pose().x_m) +
              ", " + format_number(engine.pose().y_m) + " overlaps a robot before it");
    }
    placed.push_back({body, -1.0, 1.0});
  }
}

TeamRun::~TeamRun() = default;

void TeamRun::request_stop() {
  for (auto& robot : robots_) robot->request_stop();
}

bool TeamRun::frame_rate_fits(const Scenario& scenario) {
  return scenario.output.frame_rate_hz > 0 && scenario.controller.rate_hz % scenario.output.frame_rate_hz == 0;
}

TeamResult TeamRun::run(const RunOptions& options,
                        const std::function<void(std::size_t k, RunOptions& robot_options)>& each_robot,
                        const FrameHook& on_frame) {
  if (on_frame && !frame_rate_fits(scenario_))
    throw std::invalid_argument("a team's frames are drawn at its ticks: output.frame_rate_hz " +
                                std::to_string(scenario_.output.frame_rate_hz) +
                                " does not divide controller.rate_hz " + std::to_string(scenario_.controller.rate_hz));
  const auto wall_start = std::chrono::steady_clock::now();
  const std::size_t n = robots_.size();
  write_file_atomic(options.out_dir / kScenarioFile, scenario::scenario_to_yaml(scenario_));
  std::vector<RunOptions> each(n);
  for (std::size_t k = 0; k < n; ++k) {
    each[k].out_dir = options.out_dir / robot_folder(k);
    each[k].recording_thread = options.recording_thread;
    each[k].write_trajectory = options.write_trajectory;
    if (k == 0) each[k].on_progress = options.on_progress;
    if (each_robot) each_robot(k, each[k]);
    prepare_run_folder(each[k].out_dir);
    write_resolved_scenario(each[k].out_dir, scenarios_[k]);
    robots_[k]->start(each[k]);
  }
  // The team's tick: its robots' control rate, which divides every engine's step rate (the
  // kinematic engine steps at it; on Bullet a tick is 12 physics steps of 240 Hz). A robot's
  // controller reads its speed factor and the team's orders only at its own ticks, so they
  // are set once a tick. So are the others' bodies in each robot's world: they lag at most a
  // tick, 1.25 cm at 0.25 m/s, on both engines.
  const std::int64_t tick_hz = scenarios_.front().controller.rate_hz;
  const double tick_s = 1.0 / static_cast<double>(tick_hz);
  std::vector<OtherRobot> bodies(n), others;
  others.reserve(n);
  // The speed factors' inputs: the spacing strategy's loop and headway, the following guard.
  const bool spacing = scenario_.team.strategy == "spacing";
  const controllers::geometry::ClosedLoop loop(scenario_.mission.waypoints_m);
  const controllers::team::HeadwaySettings headway{scenario_.team.spacing_gain, scenario_.team.spacing_min_factor,
                                                   scenario_.team.spacing_pace};
  const controllers::team::FollowingSettings following;
  std::vector<controllers::BodyFootprint> footprints;  // each robot's, worked out once from its shapes
  for (const auto& robot : robots_) footprints.push_back(robot->engine().description().footprint());
  const controllers::BodyFootprint& body = footprints.front();  // the team's, for the following guard
  std::vector<double> places;
  std::vector<std::size_t> on_duty;
  std::vector<controllers::Pose2> poses;
  std::vector<double> factors;
  std::optional<controllers::team::AgmonClock> clock;
  std::vector<double> start_s;  // agmon: each robot's start along the loop, its place at displacement 0
  const controllers::team::GridPaceSettings pace{scenario_.team.agmon_pace};
  if (agmon_) {
    clock.emplace(agmon_->clock);
    for (const auto& robot : scenarios_)
      start_s.push_back(
          loop.nearest_s(robot.robot.start_position_m, std::numeric_limits<double>::infinity()).value_or(0.0));
  }
  // The robots' centres for team.json's figures, at 10 Hz (every tick at a slower rate).
  std::vector<metrics::RobotTrack> tracks(n);
  const auto sample_every = std::max<std::int64_t>(1, tick_hz / kTrackRateHz);
  const std::int64_t frame_every = std::max<std::int64_t>(1, tick_hz / scenario_.output.frame_rate_hz);
  std::vector<const Simulation*> frame_robots;
  for (const auto& robot : robots_) frame_robots.push_back(robot.get());
  for (std::int64_t tick = 0;; ++tick) {
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      const Engine& engine = robots_[k]->engine();
      bodies[k].corners_W = controllers::footprint_corners_W(footprints[k], engine.pose());
    }
    // Each robot's speed factor: the following guard, and the spacing strategy's headway.
    poses.clear();
    on_duty.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (robots_[k]->finished()) continue;
      poses.push_back(robots_[k]->engine().pose());
      on_duty.push_back(k);
    }
    places.clear();
    for (const auto& pose : poses)
      places.push_back(loop.nearest_s(pose.position_m(), std::numeric_limits<double>::infinity()).value_or(0.0));
    factors.assign(on_duty.size(), 1.0);
    if (spacing) factors = controllers::team::headway_factors(places, loop.length_m(), headway);
    // agmon: the team's decision for this tick, which may turn its direction of travel.
    const double t_s = static_cast<double>(tick) * tick_s;
    std::optional<controllers::team::AgmonClock::Orders> orders;
    int direction = 1;
    if (clock) {
      orders = clock->at(t_s);
      direction = clock->decisions().back().direction;
    }
    const auto following_factors =
        controllers::team::following_factors(poses, places, loop.length_m(), direction, body, following);
    for (std::size_t i = 0; i < on_duty.size(); ++i) {
      factors[i] *= following_factors[i];
      robots_[on_duty[i]]->set_speed_factor(factors[i]);
    }
    if (clock) {
      // Each robot's pace to its place on the model's grid.
      const double moved_m = clock->displacement_steps(t_s) * agmon_->segment_m;
      for (std::size_t i = 0; i < on_duty.size(); ++i) {
        const std::size_t k = on_duty[i];
        if (orders->turn_back) robots_[k]->turn_back();
        robots_[k]->set_held(orders->holding);
        if (orders->holding) continue;  // turning toward its goal: the following guard alone
        const double lead_m =
            direction * controllers::geometry::wrapped_arc_m(places[i] - (start_s[k] + moved_m), loop.length_m());
        robots_[k]->set_speed_factor(
            factors[i] * controllers::team::grid_pace_factor(lead_m, agmon_->clock.step_s,
                                                             scenarios_[k].controller.cruise_speed_mps, pace));
      }
    }
    const double until_s = static_cast<double>(tick + 1) * tick_s;
    for (std::size_t k = 0; k < n; ++k) {
      if (robots_[k]->finished()) continue;
      others.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (j != k && !robots_[j]->finished()) others.push_back(bodies[j]);
      }
      robots_[k]->engine().set_other_robots(others);
      any = robots_[k]->advance(until_s) || any;
      if ((tick + 1) % sample_every == 0) tracks[k].push_back({until_s, robots_[k]->engine().pose().position_m()});
    }
    if (on_frame && (tick + 1) % frame_every == 0) on_frame(frame_robots, until_s);
    if (!any) break;
  }
  TeamResult team;
  std::vector<std::vector<controllers::LapRecord>> laps(n);
  std::vector<nlohmann::ordered_json> robot_metrics(n);
  for (std::size_t k = 0; k < n; ++k) {
    RunResult result = robots_[k]->finish();
    laps[k] = robots_[k]->record().laps;
    robot_metrics[k] = complete_run_folder(scenarios_[k], *robots_[k], each[k], result);
    team.collisions += result.collisions;
    team.sim_time_s = std::max(team.sim_time_s, result.sim_time_s);
    if (team.status == RunStatus::completed && result.status != RunStatus::completed) {
      team.status = result.status;
      team.message = "robot " + std::to_string(k) + ": " + result.message;
    }
    team.robots.push_back(std::move(result));
  }
  team.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < n; ++k) {
    const RunResult& r = team.robots[k];
    robots.push_back({{"folder", robot_folder(k)},
                      {"status", std::string(to_string(r.status))},
                      {"message", r.message},
                      {"laps", r.laps_completed},
                      {"collisions", r.collisions},
                      {"sim_time_s", r.sim_time_s}});
  }
  nlohmann::ordered_json summary{{"version", 1},
                                 {"scenario", scenario_.name},
                                 {"engine", robots_.front()->engine().name()},
                                 {"size", n},
                                 {"strategy", scenario_.team.strategy},
                                 {"status", std::string(to_string(team.status))},
                                 {"message", team.message},
                                 {"collisions", team.collisions},
                                 {"sim_time_s", team.sim_time_s},
                                 {"wall_time_s", team.wall_time_s},
                                 {"robots", robots}};
  if (clock) {
    std::string rows = "t_s,turn,direction\n";
    std::int64_t turns = 0;
    for (const auto& decision : clock->decisions()) {
      rows += format_number(decision.t_s) + "," + (decision.turn ? "1" : "0") + "," +
              std::to_string(decision.direction) + "\n";
      turns += decision.turn ? 1 : 0;
    }
    write_file_atomic(options.out_dir / "decisions.csv", rows);
    summary["agmon"] = {{"p", agmon_->clock.p},
                        {"p_optimal", agmon_->p_optimal},
                        {"p_degenerate", agmon_->p_degenerate},
                        {"segments", agmon_->model.d_segments},
                        {"segment_m", agmon_->segment_m},
                        {"step_s", agmon_->clock.step_s},
                        {"turn_steps", agmon_->model.tau_steps},
                        {"intruder_steps", agmon_->model.t_steps},
                        {"model_min_ppd", agmon_->model_min_ppd},
                        {"decisions", clock->decisions().size()},
                        {"turns", turns}};
  }
  static const std::vector<controllers::team::AgmonDecision> kNoDecisions;
  summary["metrics"] =
      team_metrics(scenario_, scenarios_, tracks, laps, agmon_, clock ? clock->decisions() : kNoDecisions);
  summary["adversaries"] = team_adversaries(robot_metrics);
  std::vector<const metrics::Ambusher*> ambushers;
  std::vector<std::int64_t> robot_laps;
  for (std::size_t k = 0; k < n; ++k) {
    if (!robots_[k]->record().ambusher) continue;
    ambushers.push_back(&*robots_[k]->record().ambusher);
    robot_laps.push_back(team.robots[k].laps_completed);
  }
  summary["ambush_pooled"] = team_ambush_json(metrics::team_ambush_report(ambushers, robot_laps));
  write_file_atomic(options.out_dir / "team.json", summary.dump(2) + "\n");
  return team;
}

}  // namespace protean::sim
