#include "sim/run/team_run.hpp"

#include <chrono>
#include <limits>

#include <nlohmann/json.hpp>

#include "controllers/geometry/closed_loop.hpp"
#include "controllers/team/following_guard.hpp"
#include "controllers/team/headway.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/run_scenario.hpp"
#include "sim/run/team_layout.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim {

TeamRun::TeamRun(const Scenario& scenario) : scenario_(scenario) {
  // Robot 0 as written first: its engine says whether teams can run on it, and its body
  // is the team's.
  Scenario first = scenario;
  first.team.size = 1;
  // As team_robot_scenarios makes robot 0: no FTO-free twin of a lone robot in a team.
  if (scenario.team.size > 1) first.metrics.compare_with_fto_free = false;
  auto lead = std::make_unique<Simulation>(first);
  if (scenario.team.size > 1 && !lead->engine().hosts_other_robots()) {
    throw ScenarioError(
        {"scenario", 0, 0}, "team.size",
        std::string("1 on the ") + lead->engine().name() + " engine (teams run on physics.engine: kinematic for now)",
        std::to_string(scenario.team.size));
  }
  scenarios_ = team_robot_scenarios(scenario, lead->engine().description().footprint());
  robots_.push_back(std::move(lead));
  for (std::size_t k = 1; k < scenarios_.size(); ++k) robots_.push_back(std::make_unique<Simulation>(scenarios_[k]));
}

TeamRun::~TeamRun() = default;

void TeamRun::request_stop() {
  for (auto& robot : robots_) robot->request_stop();
}

TeamResult TeamRun::run(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::size_t n = robots_.size();
  std::vector<RunOptions> each(n);
  for (std::size_t k = 0; k < n; ++k) {
    each[k].out_dir = options.out_dir / robot_folder(k);
    each[k].recording_thread = options.recording_thread;
    each[k].write_trajectory = options.write_trajectory;
    if (k == 0) each[k].on_progress = options.on_progress;
    prepare_run_folder(each[k].out_dir);
    write_resolved_scenario(each[k].out_dir, scenarios_[k]);
    robots_[k]->start(each[k]);
  }
  const double step_s = 1.0 / static_cast<double>(robots_.front()->engine().step_hz());
  std::vector<OtherRobot> bodies(n), others;
  others.reserve(n);
  // The speed factors' inputs: the spacing strategy's loop and headway, the following guard.
  const bool spacing = scenario_.team.strategy == "spacing";
  const controllers::geometry::ClosedLoop loop(scenario_.mission.waypoints_m);
  const controllers::team::HeadwaySettings headway{scenario_.team.spacing_gain, scenario_.team.spacing_min_factor};
  const controllers::team::FollowingSettings following;
  const controllers::BodyFootprint body = robots_.front()->engine().description().footprint();
  std::vector<double> places;
  std::vector<std::size_t> on_duty;
  std::vector<controllers::Pose2> poses, others_poses;
  std::vector<double> factors;
  for (std::int64_t tick = 0;; ++tick) {
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      const Engine& engine = robots_[k]->engine();
      bodies[k].corners_W = controllers::footprint_corners_W(engine.description().footprint(), engine.pose());
    }
    // Each robot's speed factor: the following guard, and the spacing strategy's headway.
    poses.clear();
    on_duty.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (robots_[k]->finished()) continue;
      poses.push_back(robots_[k]->engine().pose());
      on_duty.push_back(k);
    }
    factors.assign(on_duty.size(), 1.0);
    if (spacing) {
      places.clear();
      for (const auto& pose : poses)
        places.push_back(loop.nearest_s(pose.position_m(), std::numeric_limits<double>::infinity()).value_or(0.0));
      factors = controllers::team::headway_factors(places, loop.length_m(), headway);
    }
    for (std::size_t i = 0; i < on_duty.size(); ++i) {
      others_poses.clear();
      for (std::size_t j = 0; j < on_duty.size(); ++j) {
        if (j != i) others_poses.push_back(poses[j]);
      }
      factors[i] *= controllers::team::following_factor(poses[i], body, others_poses, following);
      robots_[on_duty[i]]->set_speed_factor(factors[i]);
    }
    const double until_s = static_cast<double>(tick + 1) * step_s;
    for (std::size_t k = 0; k < n; ++k) {
      if (robots_[k]->finished()) continue;
      others.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (j != k && !robots_[j]->finished()) others.push_back(bodies[j]);
      }
      robots_[k]->engine().set_other_robots(others);
      any = robots_[k]->advance(until_s) || any;
    }
    if (!any) break;
  }
  TeamResult team;
  for (std::size_t k = 0; k < n; ++k) {
    RunResult result = robots_[k]->finish();
    complete_run_folder(scenarios_[k], *robots_[k], each[k], result);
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
  const nlohmann::ordered_json summary{{"version", 1},
                                       {"scenario", scenario_.name},
                                       {"size", n},
                                       {"strategy", scenario_.team.strategy},
                                       {"status", std::string(to_string(team.status))},
                                       {"message", team.message},
                                       {"collisions", team.collisions},
                                       {"sim_time_s", team.sim_time_s},
                                       {"wall_time_s", team.wall_time_s},
                                       {"robots", robots}};
  write_file_atomic(options.out_dir / "team.json", summary.dump(2) + "\n");
  return team;
}

}  // namespace protean::sim
