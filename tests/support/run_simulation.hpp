#pragma once
// Runs a scenario through the whole stack into a temporary folder and reads back what
// it wrote, for scenario tests.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/run/run_scenario.hpp"
#include "tests/support/run_process.hpp"
#include "tests/support/tiny_world.hpp"

namespace protean::test {

struct TrajectoryRow {
  double t_s, x_m, y_m, yaw_rad, v_forward_mps;
  std::string mode;
  int fto;  ///< the active FTO's index, 0 for none
};

struct FinishedRun {
  sim::RunResult result;
  std::vector<TrajectoryRow> rows;
  std::vector<std::vector<std::string>> ftos;  ///< ftos.csv rows, split, without header
  std::vector<std::vector<std::string>> laps;
  nlohmann::json summary;  ///< summary.json
};

inline std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

inline FinishedRun run_simulation(const sim::Scenario& scenario) {
  TempDir dir;
  sim::Simulation simulation(scenario);
  sim::RunOptions options;
  options.out_dir = dir.path();
  FinishedRun run;
  run.result = sim::run_scenario(scenario, simulation, options);
  for (const auto& cells : read_csv(dir.path() + "/trajectory.csv")) {
    run.rows.push_back({std::stod(cells[0]), std::stod(cells[1]), std::stod(cells[2]), std::stod(cells[3]),
                        std::stod(cells[4]), cells[22], std::stoi(cells[23])});
  }
  run.ftos = read_csv(dir.path() + "/ftos.csv");
  run.laps = read_csv(dir.path() + "/laps.csv");
  std::ifstream summary(dir.path() + "/summary.json");
  run.summary = nlohmann::json::parse(summary);
  return run;
}

inline sim::Scenario world_file(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return sim::scenario::load_scenario_file(sim::scenario::worlds_dir() / name, overrides);
}

inline bool inside_box(const TrajectoryRow& r, double x0, double y0, double x1, double y1) {
  return r.x_m > x0 && r.x_m < x1 && r.y_m > y0 && r.y_m < y1;
}

}  // namespace protean::test
