#pragma once
// A parameter sweep: a scenario, fixed overrides, parameter lists (any scenario key
// path) and a number of seeds. Its runs are the Cartesian product of the lists, in the
// file's order with the last parameter varying fastest, times the seeds (innermost).
//
//   version: 1
//   scenario: ../paper_empty.yaml       # relative to the sweep file
//   seeds: 3                            # runs per combination (default 1)
//   set: {mission.laps: 2}              # the same for every run (optional)
//   parameters:
//     ground.friction: [0.8, 0.3, 0.1, 0.05]
//     fto.enabled: [true, false]
//
// Seed r = 0 is the scenario's own; r >= 1 adds r to `seed` and, for cat-map FTO
// sources, shifts fto.seed_xy (see repeat_seed_overrides).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/text/scenario_error.hpp"

namespace protean::sim::scenario {

/// One value of a swept parameter, as YAML text, and where the sweep file gives it.
struct SweepValue {
  std::string yaml;
  SourceLocation where;
};

struct SweepParameter {
  std::string key;  ///< a scenario key path, as for --set
  std::vector<SweepValue> values;
};

struct SweepSpec {
  std::filesystem::path file;           ///< the sweep file (absolute)
  std::filesystem::path scenario_file;  ///< absolute
  std::int64_t seeds = 1;
  std::vector<SweepValue> fixed;  ///< "key=value" overrides for every run
  std::vector<SweepParameter> parameters;
  std::string fingerprint;  ///< identifies the expansion (for resume and merge)
};

/// One run of a sweep.
struct SweepRun {
  std::int64_t index = 0;              ///< position in the expansion, from 0
  std::vector<std::string> values;     ///< one YAML text per parameter
  std::int64_t seed_index = 0;         ///< r, from 0
  std::vector<std::string> overrides;  ///< everything to --set, in order
  std::string name() const;            ///< "run-000017"
};

/// Reads and checks a sweep file (not yet the scenarios it makes). Throws ScenarioError
/// with the file, line and column.
SweepSpec load_sweep_file(const std::filesystem::path& file);

/// Every run of the sweep, in expansion order.
std::vector<SweepRun> expand_sweep(const SweepSpec& spec);

/// Loads one run's scenario and appends the repeat's seed overrides to run.overrides;
/// errors point at the sweep file's value that caused them.
Scenario resolve_sweep_run(const SweepSpec& spec, SweepRun& run);

/// The overrides that make repeat r of a scenario a different random draw (none for r 0).
std::vector<std::string> repeat_seed_overrides(const Scenario& scenario, std::int64_t r);

/// fto.seed_xy moved along for repeat r (r 0: unchanged), off the map's short orbits in
/// practice (the loader still checks).
Eigen::Vector2d shifted_seed_xy(const Eigen::Vector2d& seed_xy, std::int64_t r);

/// Shard k of n (1-based k): runs whose index % n == k - 1, a deterministic partition.
bool in_shard(const SweepRun& run, std::int64_t k, std::int64_t n);

}  // namespace protean::sim::scenario
