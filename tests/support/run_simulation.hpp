#pragma once
// Runs a scenario through the whole stack into a temporary folder and reads back what
// it wrote, for scenario tests.

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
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

/// The columns of trajectory.csv the tests read (a 40-lap run has 130,000 rows of 30
/// columns: splitting each into strings took longer than the run).
inline std::vector<TrajectoryRow> read_trajectory(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<TrajectoryRow> rows;
  std::size_t at = text.find('\n');  // past the header
  std::vector<std::string_view> cells;
  while (at != std::string::npos && at + 1 < text.size()) {
    const std::size_t begin = at + 1;
    at = text.find('\n', begin);
    const std::string_view line(text.data() + begin, (at == std::string::npos ? text.size() : at) - begin);
    cells.clear();
    for (std::size_t from = 0;;) {
      const std::size_t comma = line.find(',', from);
      cells.push_back(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    if (cells.size() < 24) throw std::runtime_error(path + ": a row of " + std::to_string(cells.size()) + " columns");
    auto number = [&](std::size_t i) { return std::stod(std::string(cells[i])); };
    rows.push_back({number(0), number(1), number(2), number(3), number(4), std::string(cells[22]),
                    std::stoi(std::string(cells[23]))});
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
  run.rows = read_trajectory(dir.path() + "/trajectory.csv");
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
