// protean check FILE: validate a scenario, optionally print it resolved.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "controllers/plugins/plugin_registry.hpp"
#include "sim/run/simulation.hpp"
#include "sim/run/team_run.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/text/number_format.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/plugin_options.hpp"

namespace protean::tools {

namespace {
struct CheckOptions {
  std::string file;
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  bool print = false;
};
/// What the URDF became: the robot as built, its motor gains, and the loader's notes.
void print_robot(const sim::RobotDescription& d, const sim::MotorGains& gains) {
  int casters = 0;
  for (const auto& link : d.links) casters += link.role == sim::LinkRole::caster;
  const auto fmt = [](double value) { return sim::format_significant(value, 4); };
  std::printf(
      "robot '%s': %s kg, wheels r = %s m, track %s m ('%s', '%s'), %d caster%s; wheel loops kp %s N m s/rad, "
      "ki %s N m/rad, crossover %s Hz%s\n",
      d.name.c_str(), fmt(d.total_mass_kg()).c_str(), fmt(d.wheel_radius_m).c_str(), fmt(d.track_width_m).c_str(),
      d.links[d.left_wheel].joint_name.c_str(), d.links[d.right_wheel].joint_name.c_str(), casters,
      casters == 1 ? "" : "s", fmt(gains.kp_nm_per_radps).c_str(), fmt(gains.ki_nm_per_rad).c_str(),
      fmt(gains.crossover_hz).c_str(), gains.lowered ? " (lowered to what a slipping wheel allows)" : "");
  for (const auto& note : d.notes) std::printf("note: %s\n", note.c_str());
}

/// The registry's description of `name` (a built-in's or a plugin's).
std::string description_of(const std::vector<std::pair<std::string, std::string>>& entries, const std::string& name) {
  for (const auto& [entry, description] : entries) {
    if (entry == name) return description;
  }
  return "?";
}

/// The kinematic engine's robot: the footprint and wheel geometry it moves with.
void print_kinematic_robot(const sim::Engine& engine) {
  const auto& d = engine.description();
  const auto fp = d.footprint();
  const auto fmt = [](double value) { return sim::format_significant(value, 4); };
  std::printf(
      "robot '%s' on the kinematic engine: a unicycle turning about the axle (%s m ahead of the chassis "
      "frame), wheels r = %s m, track %s m, top wheel speed %s rad/s; body %s m long, %s m wide "
      "(no masses, motors or slip)\n",
      d.name.c_str(), fmt(fp.turn_centre_x_m).c_str(), fmt(d.wheel_radius_m).c_str(), fmt(d.track_width_m).c_str(),
      fmt(d.max_wheel_speed_radps).c_str(), fmt(fp.front_m + fp.back_m).c_str(), fmt(2.0 * fp.half_width_m).c_str());
  for (const auto& note : d.notes) std::printf("note: %s\n", note.c_str());
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scenario file (exit 0 if valid, 2 if not)");
  sub->add_option("scenario", options->file, "scenario YAML file")->required();
  sub->add_option("--set", options->overrides, "override a key: key.path=value (repeatable)");
  sub->add_option("--plugin", options->plugins, "load avoiders or filters from a shared library first (repeatable)");
  sub->add_flag("--print", options->print, "print the resolved scenario (all defaults filled in)");
  return {sub, [options]() {
            if (!load_plugins(options->plugins)) return static_cast<int>(kExitBadInput);
            const auto scenario = sim::scenario::load_scenario_file(options->file, options->overrides);
            // The robot's URDF, the obstacle meshes and the controllers' names too:
            // building the simulation reads and resolves them (it runs nothing).
            sim::Scenario lead = scenario;  // a team's robot 0 as a run of its own
            lead.team.size = 1;
            const sim::Simulation simulation(lead);
            // A team: every robot's place along the loop, and an engine that holds them.
            std::optional<sim::TeamRun> team;
            if (sim::TeamRun::needed(scenario)) team.emplace(scenario);
            if (options->print) {
              std::fputs(sim::scenario::scenario_to_yaml(scenario).c_str(), stdout);
            } else {
              std::printf("%s: ok (scenario '%s': %zu obstacles, %zu waypoints, %s)\n", options->file.c_str(),
                          scenario.name.c_str(), scenario.obstacles.size(), scenario.mission.waypoints_m.size(),
                          scenario.fto.enabled ? "FTOs on" : "FTOs off");
              const auto& registry = controllers::plugin_registry();
              std::printf("avoider '%s': %s; strategy '%s': %s\n", scenario.controller.avoider.c_str(),
                          description_of(registry.avoiders(), scenario.controller.avoider).c_str(),
                          scenario.strategy.name.c_str(),
                          description_of(registry.strategies(), scenario.strategy.name).c_str());
              if (team) {
                std::printf("a team of %zu (%s):", team->size(), scenario.team.strategy.c_str());
                for (std::size_t k = 0; k < team->size(); ++k) {
                  const auto& start = team->robot_scenario(k).robot;
                  std::printf(" robot %zu at (%s, %s) facing %s deg;", k,
                              sim::format_significant(start.start_position_m.x(), 4).c_str(),
                              sim::format_significant(start.start_position_m.y(), 4).c_str(),
                              sim::format_significant(start.start_yaw_deg, 4).c_str());
                }
                std::printf("\n");
                if (const auto& plan = team->agmon()) {
                  std::printf(
                      "agmon: d = %d segments of %s m, a step of %s s, t = %d steps, tau = %d, p = %s (%s; its min "
                      "PPD %s)\n",
                      plan->model.d_segments, sim::format_significant(plan->segment_m, 4).c_str(),
                      sim::format_significant(plan->clock.step_s, 4).c_str(), plan->model.t_steps,
                      plan->model.tau_steps, sim::format_significant(plan->clock.p, 4).c_str(),
                      plan->p_degenerate ? "every p leaves a segment undetected: going on always"
                      : plan->p_optimal  ? "the model's optimum"
                                         : "as given",
                      sim::format_significant(plan->model_min_ppd, 3).c_str());
                }
              }
              if (const auto gains = simulation.engine().motor_gains()) {
                print_robot(simulation.engine().description(), *gains);
              } else {
                print_kinematic_robot(simulation.engine());
              }
            }
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace protean::tools
