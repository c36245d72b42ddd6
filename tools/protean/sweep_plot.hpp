#pragma once
// Summary plots of a sweep: for each swept parameter with numeric values, a metric
// against it (the mean over seeds), one line per setting of the other parameters.

#include <filesystem>
#include <string>
#include <vector>

#include "tools/protean/sweep_table.hpp"

namespace protean::tools {

/// Writes DIR/plot-<metric>-vs-<parameter>.png for every metric and numeric parameter;
/// returns the files written.
std::vector<std::filesystem::path> plot_sweep(const std::vector<sim::scenario::SweepParameter>& parameters,
                                              const std::vector<SweepRow>& rows,
                                              const std::vector<std::string>& metrics,
                                              const std::filesystem::path& dir);

}  // namespace protean::tools
