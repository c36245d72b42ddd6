#pragma once
// trajectory.csv's columns in memory, filled row by row as the file is written (for the
// Python module: a run's arrays without reading its CSV back).

#include <string>
#include <vector>

namespace protean::sim {

struct TrajectoryTable {
  std::vector<std::string> names;              ///< the header's columns, in order
  std::vector<std::vector<double>> numbers;    ///< per column; NaN for empty cells; empty for text columns
  std::vector<std::vector<std::string>> text;  ///< per column; filled for text columns only
};

}  // namespace protean::sim
