#include "sim/run/run_folder.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "controllers/strategy/fto_strategy.hpp"
#include "sim/run/atomic_file.hpp"
#include "sim/run/versions.hpp"
#include "sim/scenario/scenario_loader.hpp"

namespace protean::sim {

void prepare_run_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output folder " + dir.string() + ": " + ec.message());
  // Probe writability now rather than after hours of simulation.
  write_file_atomic(dir / ".protean-write-test", "ok\n");
  std::filesystem::remove(dir / ".protean-write-test", ec);
}

FolderContents inspect_output_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  static const char* kRunFiles[] = {"summary.json",        "scenario.yaml", "trajectory.csv",
                                    "trajectory.csv.part", "laps.csv",      "ftos.csv"};
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  FolderContents contents;
  std::string other;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == ".protean.lock") continue;
    bool run_file = false;
    for (const char* f : kRunFiles) run_file = run_file || name == f;
    // A team's run: team.json and a folder per robot (sim/run/team_run.hpp).
    run_file = run_file || name == "team.json" ||
               (name.rfind("robot", 0) == 0 && fs::exists(entry.path() / "scenario.yaml", ec));
    if (run_file) {
      contents.kind = FolderContents::Kind::run;
    } else if (other.empty()) {
      other = name;
    }
  }
  if (contents.kind == FolderContents::Kind::run) {
    contents.description = "an unfinished run (no summary.json)";
    std::ifstream in(fs::exists(dir / "team.json", ec) ? dir / "team.json" : dir / "summary.json");
    if (in) {
      try {
        const auto summary = nlohmann::json::parse(in);
        contents.description = "a run of '" + summary.value("scenario", std::string("?")) + "' (" +
                               summary.value("status", std::string("?")) + ")";
      } catch (const std::exception&) {
        contents.description = "a run whose summary.json does not parse";
      }
    }
  } else if (!other.empty()) {
    contents.kind = FolderContents::Kind::other;
    contents.description = "files such as " + other;
  }
  return contents;
}

void replace_folder(const std::filesystem::path& old_dir, const std::filesystem::path& fresh_dir) {
  namespace fs = std::filesystem;
  const fs::path aside = old_dir.string() + ".replaced-" + fresh_dir.filename().string();
  std::error_code ec;
  fs::rename(old_dir, aside, ec);
  if (ec) throw std::runtime_error("cannot move the old run " + old_dir.string() + " aside: " + ec.message());
  fs::rename(fresh_dir, old_dir, ec);
  if (ec) {
    std::error_code back;
    fs::rename(aside, old_dir, back);  // the old run stays where it was
    throw std::runtime_error("cannot put the new run in place of " + old_dir.string() + ": " + ec.message());
  }
  fs::remove_all(aside, ec);
}

std::uint64_t estimated_output_bytes(const Scenario& scenario) {
  double seconds = scenario.duration_s;
  if (scenario.mission.laps > 0) {
    double contour_m = 0.0;
    const auto& w = scenario.mission.waypoints_m;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) contour_m += (w[i + 1] - w[i]).norm();
    if (scenario.mission.loop && w.size() > 1) contour_m += (w.front() - w.back()).norm();
    const double lap_s = 2.0 * contour_m / std::max(0.01, scenario.controller.cruise_speed_mps);
    const double laps_s = static_cast<double>(scenario.mission.laps) * lap_s;
    seconds = seconds > 0.0 ? std::min(seconds, laps_s) : laps_s;
  }
  constexpr double kBytesPerRow = 420.0;  // above a row of trajectory.csv at its widest
  double bytes = seconds * static_cast<double>(scenario.output.trajectory_rate_hz) * kBytesPerRow + 1e5;
  if (controllers::perturbs(scenario.strategy, scenario.fto) && scenario.metrics.compare_with_fto_free) bytes *= 2.0;
  return static_cast<std::uint64_t>(bytes);
}

void check_free_space(const std::filesystem::path& dir, std::uint64_t bytes) {
  std::error_code ec;
  const auto space = std::filesystem::space(dir, ec);
  if (ec) return;  // unknown: the write checks will tell
  if (space.available < bytes) {
    auto mb = [](std::uint64_t b) { return std::to_string((b + 999999) / 1000000) + " MB"; };
    throw std::runtime_error("the run needs about " + mb(bytes) + " in " + dir.string() + ", and its disk has " +
                             mb(space.available) + " free");
  }
}

void write_resolved_scenario(const std::filesystem::path& dir, const Scenario& scenario) {
  write_file_atomic(dir / "scenario.yaml", scenario::scenario_to_yaml(scenario));
}

void write_summary(const std::filesystem::path& dir, const Scenario& scenario, const RunResult& result,
                   const nlohmann::ordered_json& metrics) {
  nlohmann::ordered_json summary;
  summary["status"] = std::string(to_string(result.status));
  summary["message"] = result.message;
  summary["scenario"] = scenario.name;
  summary["seed"] = scenario.seed;
  summary["sim_time_s"] = result.sim_time_s;
  summary["wall_time_s"] = result.wall_time_s;
  summary["real_time_factor"] = result.real_time_factor();
  summary["physics_steps"] = result.physics_steps;
  summary["laps_completed"] = result.laps_completed;
  summary["path_length_m"] = result.path_length_m;
  summary["collisions"] = result.collisions;
  summary["ftos"] = result.ftos;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : result.collision_events) events.push_back({{"t_s", e.t_s}, {"x_m", e.x_m}, {"y_m", e.y_m}});
  summary["collision_events"] = events;
  if (result.status == RunStatus::physics_error || result.status == RunStatus::motor_error) {
    summary["error_time_s"] = result.error_time_s;
  }
  if (result.max_joint_offset_error_m) {
    summary["max_joint_offset_error_m"] = *result.max_joint_offset_error_m;
  } else {
    summary["max_joint_offset_error_m"] = nullptr;  // an engine without joints
  }
  if (!metrics.is_null()) summary["metrics"] = metrics;
  nlohmann::ordered_json versions;
  for (const auto& [name, version] : dependency_versions()) versions[name] = version;
  summary["versions"] = versions;
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace protean::sim
