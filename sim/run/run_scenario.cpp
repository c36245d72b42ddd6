#include "sim/run/run_scenario.hpp"

namespace protean::sim {

RunResult run_scenario(const Scenario& scenario, Simulation& simulation, const RunOptions& options) {
  write_resolved_scenario(options.out_dir, scenario);
  const RunResult result = simulation.run(options);
  write_summary(options.out_dir, scenario, result);
  return result;
}

}  // namespace protean::sim
