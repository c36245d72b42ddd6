#pragma once
// sweep.csv: one row per run of a sweep (its parameters, its summary's results and
// metrics, its status), built from the runs' summary.json files. The sweep and merge
// commands both build it here, so a merged table equals the unsharded one.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario/sweep_spec.hpp"

namespace protean::tools {

/// What a sweep folder's sweep.json records: enough to expand the sweep again.
nlohmann::ordered_json sweep_record(const sim::scenario::SweepSpec& spec, std::int64_t shard_k, std::int64_t shard_n);
/// The spec's parameters, seeds and fingerprint back from sweep.json (no files read).
sim::scenario::SweepSpec spec_from_record(const nlohmann::ordered_json& record);

/// The summary of a finished run in `runs_dir`, if there is one (interrupted runs are not
/// finished: a resumed sweep runs them again).
std::optional<nlohmann::ordered_json> finished_summary(const std::filesystem::path& run_dir);

struct SweepRow {
  sim::scenario::SweepRun run;
  nlohmann::ordered_json summary;
};

/// A number in a summary by its sweep.csv column name ("metrics.rmsd_m",
/// "metrics.prediction_errors.1.cv_median_m"); empty when absent or not a number.
std::optional<double> summary_number(const nlohmann::ordered_json& summary, const std::string& column);

/// The CSV text: columns run, seed_index, each parameter, then the summary's results
/// and flattened metrics (wall times and versions left out: they are not results).
std::string sweep_csv(const std::vector<sim::scenario::SweepParameter>& parameters, std::vector<SweepRow> rows);

/// sweep_means.csv: one row per setting of the parameters (its runs over the seeds), in
/// sweep order: each parameter, `runs`, then every numeric column of sweep.csv as its mean
/// and its sample standard deviation (`_std`, empty for one run).
std::string sweep_means_csv(const std::vector<sim::scenario::SweepParameter>& parameters, std::vector<SweepRow> rows);

/// The same as a Markdown table of the chosen columns (mean, "± std" over several seeds).
/// Throws std::invalid_argument naming a column that no run has.
std::string sweep_means_markdown(const std::vector<sim::scenario::SweepParameter>& parameters,
                                 std::vector<SweepRow> rows, const std::vector<std::string>& columns);

}  // namespace protean::tools
