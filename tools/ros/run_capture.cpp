#include "tools/ros/run_capture.hpp"

#include <fstream>
#include <iterator>

#include "sim/run/simulation.hpp"
#include "sim/run/team_run.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace protean::ros_bridge {

namespace fs = std::filesystem;

namespace {
std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaptureError("cannot read " + file.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Compares two trajectory.csv texts line by line: the first data row (1-based, the
/// header is row 0) where they differ, if any, and the rows of `rerun`.
TrajectoryCheck compare_trajectories(const std::string& original, const std::string& rerun) {
  TrajectoryCheck check;
  check.compared = true;
  check.identical = original == rerun;
  std::int64_t line = 0;
  std::size_t a = 0, b = 0;
  while (b < rerun.size()) {
    const std::size_t b_end = rerun.find('\n', b);
    const std::size_t a_end = a < original.size() ? original.find('\n', a) : std::string::npos;
    const std::string_view rerun_line(rerun.data() + b, (b_end == std::string::npos ? rerun.size() : b_end) - b);
    const std::string_view original_line =
        a < original.size()
            ? std::string_view(original.data() + a, (a_end == std::string::npos ? original.size() : a_end) - a)
            : std::string_view();
    if (!check.first_difference_row && (a >= original.size() || rerun_line != original_line))
      check.first_difference_row = line;
    if (line > 0) ++check.rows;
    ++line;
    if (b_end == std::string::npos) break;
    b = b_end + 1;
    a = a_end == std::string::npos ? original.size() : a_end + 1;
  }
  // The original is longer: they part at the first row the re-run lacks.
  if (!check.identical && !check.first_difference_row) check.first_difference_row = line;
  return check;
}
}  // namespace

namespace {
/// The run's copy for the capture: what the bag shows. The baseline and the images change
/// nothing of it.
sim::Scenario alone(sim::Scenario scenario) {
  scenario.metrics.compare_with_fto_free = false;
  scenario.output.render = false;
  scenario.output.frames = false;
  scenario.output.video = false;
  return scenario;
}

/// Sets `options`' hooks to fill `captured` as the run goes.
void capture_into(CapturedRun& captured, sim::RunOptions& options) {
  options.trajectory_table = &captured.rows;
  options.on_scan = [&captured](const sim::Simulation& sim, double t_s) {
    captured.scans.push_back({t_s, sim.engine().pose(), sim.real_scan()});
  };
  options.on_decision = [&captured](const sim::Simulation& sim, double t_s, const controllers::DriveCommand& command) {
    CapturedDecision decision{t_s, sim.sensed_scan(), command, {}};
    for (const controllers::FtoRecord* fto : sim.injector().active()) decision.active_ftos.push_back(fto->index);
    captured.decisions.push_back(std::move(decision));
  };
}

/// The robot's URDF and frames, from its scenario.
void describe_robot(CapturedRun& captured) {
  captured.urdf_xml = read_file(captured.scenario.robot.urdf_file);
  captured.robot = sim::load_robot_description(captured.scenario.robot);
  captured.stand_height_m = -sim::lowest_point_z(captured.robot);
}

/// The re-run's trajectory.csv (in `rerun_dir`) against the folder's (in `run_dir`).
void check_against(CapturedRun& captured, const fs::path& run_dir, const fs::path& rerun_dir) {
  const fs::path original = run_dir / "trajectory.csv";
  if (fs::is_regular_file(original)) {
    captured.check = compare_trajectories(read_file(original), read_file(rerun_dir / "trajectory.csv"));
  } else {
    captured.check.rows =
        static_cast<std::int64_t>(captured.rows.numbers.empty() ? 0 : captured.rows.numbers[0].size());
  }
}
}  // namespace

CapturedRun capture_run(const fs::path& run_dir, const fs::path& scratch_dir) {
  if (fs::exists(run_dir / "team.json"))
    throw CaptureError(run_dir.string() + " is a team's folder (team.json): capture_team makes it again");
  const fs::path scenario_file = run_dir / "scenario.yaml";
  if (!fs::is_regular_file(scenario_file))
    throw CaptureError(run_dir.string() + " holds no scenario.yaml: it is not a run folder of protean run");
  CapturedRun captured;
  captured.scenario = sim::scenario::load_scenario_file(scenario_file);
  describe_robot(captured);
  sim::Simulation simulation(alone(captured.scenario));
  sim::RunOptions options;
  options.out_dir = scratch_dir;
  capture_into(captured, options);
  captured.result = simulation.run(options);
  captured.ftos = simulation.injector().records();
  check_against(captured, run_dir, scratch_dir);
  return captured;
}

std::vector<CapturedRun> capture_team(const fs::path& team_dir, const fs::path& scratch_dir) {
  const fs::path scenario_file = team_dir / sim::TeamRun::kScenarioFile;
  if (!fs::is_regular_file(scenario_file))
    throw CaptureError(team_dir.string() + " holds no " + sim::TeamRun::kScenarioFile +
                       ": a team's folder written before teams kept their scenario; run the team again to export it");
  sim::TeamRun team(alone(sim::scenario::load_scenario_file(scenario_file)));
  std::vector<CapturedRun> captured(team.size());
  std::vector<const sim::Simulation*> robots(team.size(), nullptr);
  for (std::size_t k = 0; k < team.size(); ++k) {
    captured[k].scenario = team.robot_scenario(k);
    describe_robot(captured[k]);
  }
  sim::RunOptions options;
  options.out_dir = scratch_dir;
  const sim::TeamResult result = team.run(options, [&captured, &robots](std::size_t k, sim::RunOptions& each) {
    capture_into(captured[k], each);
    // Which simulation is robot k's, for its FTOs once the team is done.
    const auto on_scan = each.on_scan;
    each.on_scan = [on_scan, &robots, k](const sim::Simulation& sim, double t_s) {
      robots[k] = &sim;
      on_scan(sim, t_s);
    };
  });
  for (std::size_t k = 0; k < team.size(); ++k) {
    captured[k].result = result.robots.at(k);
    if (robots[k] != nullptr) captured[k].ftos = robots[k]->injector().records();
    const std::string folder = sim::TeamRun::robot_folder(k);
    check_against(captured[k], team_dir / folder, scratch_dir / folder);
  }
  return captured;
}

}  // namespace protean::ros_bridge
