// protean merge DIR... --out OUT: joins the folders of a sharded sweep into one
// sweep.csv, the same table (row for row) as the sweep run in one piece.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "sim/run/atomic_file.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/sweep_table.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
};

int merge_command(const MergeOptions& options) {
  std::optional<sim::scenario::SweepSpec> spec;
  std::map<std::int64_t, SweepRow> rows;
  std::vector<sim::scenario::SweepRun> all_runs;
  for (const auto& dir_text : options.dirs) {
    const fs::path dir(dir_text);
    if (!not_being_written(dir)) return kExitBadInput;  // a shard still running is no result yet
    std::ifstream in(dir / "sweep.json");
    if (!in) {
      std::fprintf(stderr, "protean: %s: no sweep.json (not a sweep folder)\n", dir_text.c_str());
      return kExitBadInput;
    }
    sim::scenario::SweepSpec this_spec;
    try {
      this_spec = spec_from_record(nlohmann::ordered_json::parse(in));
    } catch (const nlohmann::json::exception& e) {
      std::fprintf(stderr, "protean: %s/sweep.json: not a sweep record (%s)\n", dir_text.c_str(), e.what());
      return kExitBadInput;
    }
    if (!spec) {
      spec = this_spec;
      all_runs = sim::scenario::expand_sweep(*spec);
    } else if (this_spec.fingerprint != spec->fingerprint) {
      std::fprintf(stderr, "protean: %s is another sweep (fingerprint %s, not %s)\n", dir_text.c_str(),
                   this_spec.fingerprint.c_str(), spec->fingerprint.c_str());
      return kExitBadInput;
    }
    for (const auto& run : all_runs) {
      const auto summary = finished_summary(dir / "runs" / run.name());
      if (!summary) continue;
      if (rows.count(run.index) && rows.at(run.index).summary != *summary) {
        std::fprintf(stderr, "protean: %s appears in two folders with different results\n", run.name().c_str());
        return kExitBadInput;
      }
      rows[run.index] = {run, *summary};
    }
  }
  std::vector<SweepRow> table;
  for (auto& [index, row] : rows) table.push_back(std::move(row));
  const fs::path out(options.out_dir);
  // Two shards' last tasks may merge at once (a Slurm array): the second waits its turn.
  const auto lock = lock_output_folder(out, 120.0);
  if (!lock) return kExitBadInput;
  try {
    sim::write_file_atomic(out / "sweep.csv", sweep_csv(spec->parameters, table));
    sim::write_file_atomic(out / "sweep_means.csv", sweep_means_csv(spec->parameters, table));
    nlohmann::ordered_json record = sweep_record(*spec, 1, 1);
    record["merged_from"] = options.dirs;
    sim::write_file_atomic(out / "sweep.json", record.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write %s: %s\n", out.string().c_str(), e.what());
    return kExitBadInput;
  }
  std::printf("merged %zu of %zu runs -> %s\n", table.size(), all_runs.size(), (out / "sweep.csv").string().c_str());
  if (table.size() < all_runs.size()) {
    std::string missing;
    int shown = 0;
    for (const auto& run : all_runs) {
      if (rows.count(run.index) == 0 && shown++ < 10) missing += " " + run.name();
    }
    std::fprintf(stderr, "protean: %zu runs are missing:%s%s\n", all_runs.size() - table.size(), missing.c_str(),
                 all_runs.size() - table.size() > 10 ? " ..." : "");
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand("merge", "Join the folders of a sharded sweep into one sweep.csv");
  sub->add_option("dirs", options->dirs, "sweep folders (one per shard)")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--out", options->out_dir, "folder for the merged sweep.csv")->required();
  return {sub, [options]() { return merge_command(*options); }};
}

}  // namespace protean::tools
