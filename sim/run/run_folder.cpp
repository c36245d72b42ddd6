#include "sim/run/run_folder.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <stdexcept>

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
  summary["collisions"] = result.collisions;
  summary["ftos"] = result.ftos;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : result.collision_events) events.push_back({{"t_s", e.t_s}, {"x_m", e.x_m}, {"y_m", e.y_m}});
  summary["collision_events"] = events;
  if (result.status == RunStatus::physics_error) summary["error_time_s"] = result.error_time_s;
  summary["max_joint_offset_error_m"] = result.max_joint_offset_error_m;
  if (!metrics.is_null()) summary["metrics"] = metrics;
  nlohmann::ordered_json versions;
  for (const auto& [name, version] : dependency_versions()) versions[name] = version;
  summary["versions"] = versions;
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace protean::sim
