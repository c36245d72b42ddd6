#pragma once
// Runs one scenario to its end and writes its run folder.

#include <nlohmann/json.hpp>

#include "sim/run/run_folder.hpp"
#include "sim/run/run_result.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario.hpp"

namespace protean::sim {

/// Writes scenario.yaml, runs `simulation` (built from `scenario`) and writes
/// trajectory.csv, laps.csv and summary.json into options.out_dir (which must exist).
/// Never throws for a failed run: the status says how it ended.
RunResult run_scenario(const Scenario& scenario, Simulation& simulation, const RunOptions& options);

/// What run_scenario does after the run: the FTO-free baseline run (when the scenario
/// asks for it) and summary.json. For a simulation stepped by hand (start, advance,
/// finish) into a folder that already holds scenario.yaml. Returns the metrics it wrote
/// (summary.json's "metrics").
nlohmann::ordered_json complete_run_folder(const Scenario& scenario, const Simulation& simulation,
                                           const RunOptions& options, const RunResult& result);

}  // namespace protean::sim
