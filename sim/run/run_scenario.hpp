#pragma once
// Runs one scenario to its end and writes its run folder.

#include "sim/run/run_folder.hpp"
#include "sim/run/run_result.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// Simulates `scenario` and writes scenario.yaml, trajectory.csv and summary.json into
/// options.out_dir (which must exist). Never throws for a failed run: the status says.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace protean::sim
