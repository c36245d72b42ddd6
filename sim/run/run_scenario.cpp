#include "sim/run/run_scenario.hpp"

#include "controllers/strategy/fto_strategy.hpp"

namespace protean::sim {

RunResult run_scenario(const Scenario& scenario, Simulation& simulation, const RunOptions& options) {
  write_resolved_scenario(options.out_dir, scenario);
  const RunResult result = simulation.run(options);
  complete_run_folder(scenario, simulation, options, result);
  return result;
}

nlohmann::ordered_json complete_run_folder(const Scenario& scenario, const Simulation& simulation,
                                           const RunOptions& options, const RunResult& result) {
  std::optional<metrics::Baseline> baseline;
  if (controllers::perturbs(scenario.strategy, scenario.fto) && scenario.metrics.compare_with_fto_free &&
      result.status != RunStatus::interrupted && result.status != RunStatus::output_error) {
    // The same scenario unperturbed (no FTOs, or strategy none), for the mission's
    // overheads: a run folder of its own.
    Scenario without = scenario;
    if (scenario.strategy.name == "fto") {
      without.fto.enabled = false;
    } else {
      without.strategy.name = "none";
    }
    without.metrics.compare_with_fto_free = false;
    without.name = scenario.name + "-fto_free";
    RunOptions baseline_options;
    baseline_options.out_dir = options.out_dir / "baseline";
    baseline_options.recording_thread = options.recording_thread;
    baseline_options.write_trajectory = options.write_trajectory;
    prepare_run_folder(baseline_options.out_dir);
    Simulation fto_free(without);
    run_scenario(without, fto_free, baseline_options);
    baseline = metrics::baseline_of(fto_free.record());
  }
  auto metrics = metrics::to_json(metrics::compute_run_metrics(simulation.scenario(), simulation.record(), baseline));
  write_summary(options.out_dir, scenario, result, metrics);
  return metrics;
}

}  // namespace protean::sim
