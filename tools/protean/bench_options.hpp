#pragma once
// What `protean bench` was asked to measure, shared by its parts.

#include <algorithm>
#include <string>
#include <vector>

#include "sim/scenario/scenario_loader.hpp"

namespace protean::tools {

struct BenchOptions {
  std::vector<std::string> what{"pipeline", "sensor"};
  std::vector<std::string> worlds{(sim::scenario::worlds_dir() / "paper_empty.yaml").string(),
                                  (sim::scenario::worlds_dir() / "paper_obstacles.yaml").string()};
  double duration_s = 120.0;
  int repeat = 5;
  std::string out_dir;
  std::vector<std::string> overrides;

  bool wants(const std::string& item) const { return std::find(what.begin(), what.end(), item) != what.end(); }
};

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

}  // namespace protean::tools
