// protean sweep SWEEP.yaml: the Cartesian product of parameter lists times seeds, one
// process per run on all cores, one row per run in sweep.csv; shardable for clusters
// and resumable (a sweep run again into its folder skips the runs that finished).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sim/run/atomic_file.hpp"
#include "sim/scenario/scenario_loader.hpp"
#include "sim/scenario/sweep_spec.hpp"
#include "tools/protean/claimed_keys.hpp"
#include "tools/protean/commands.hpp"
#include "tools/protean/job_pool.hpp"
#include "tools/protean/output_lock.hpp"
#include "tools/protean/sweep_plot.hpp"
#include "tools/protean/sweep_runner.hpp"
#include "tools/protean/sweep_table.hpp"

namespace protean::tools {

namespace {

namespace fs = std::filesystem;
using sim::scenario::SweepRun;

bool parse_shard(const std::string& text, std::int64_t& k, std::int64_t& n) {
  long long a = 0, b = 0;
  char slash = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%lld%c%lld%c", &a, &slash, &b, &rest) != 3 || slash != '/') return false;
  if (b < 1 || a < 1 || a > b) return false;
  k = a;
  n = b;
  return true;
}

/// Keeps what a row needs (summary.json, or a team's team.json) and the resolved
/// scenario; drops the rest.
void trim_run_folder(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name != "summary.json" && name != "scenario.yaml" && name != "team.json") fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

int run_sweep(const SweepOptions& options) {
  std::int64_t shard_k = 1, shard_n = 1;
  if (!parse_shard(options.shard, shard_k, shard_n)) {
    std::fprintf(stderr, "protean: --shard: expected k/N with 1 <= k <= N, found '%s'\n", options.shard.c_str());
    return kExitBadInput;
  }
  const sim::scenario::SweepSpec spec = sim::scenario::load_sweep_file(options.sweep_file);
  std::vector<SweepRun> runs;
  // The runs draw no images (--no-render): a sweep that sets output.render would be
  // refused by every run.
  std::vector<std::string> keys;
  for (const auto& f : spec.fixed) keys.push_back(f.yaml);
  for (const auto& p : spec.parameters) keys.push_back(p.key + "=" + p.values.front().yaml);
  const ClaimedKey render{"output.render", "draw a run folder's images with protean render"};
  if (!overrides_free_of("sweep", keys, {&render, 1})) return kExitBadInput;
  for (auto& run : sim::scenario::expand_sweep(spec)) {
    if (!sim::scenario::in_shard(run, shard_k, shard_n)) continue;
    // Every run is checked before any starts: a bad value costs a message, not a night.
    sim::scenario::resolve_sweep_run(spec, run);
    runs.push_back(std::move(run));
  }
  const fs::path out =
      options.out_dir.empty() ? fs::path("runs") / fs::path(options.sweep_file).stem() : fs::path(options.out_dir);
  // One sweep at a time in a folder (its runs are written by its own children).
  const auto lock = lock_output_folder(out);
  if (!lock) return kExitBadInput;
  const fs::path record_file = out / "sweep.json";
  if (std::ifstream existing{record_file}) {
    try {
      const auto record = nlohmann::ordered_json::parse(existing);
      if (record.at("fingerprint") != spec.fingerprint || record.at("shard") != options.shard) {
        std::fprintf(stderr, "protean: %s holds another sweep or shard (fingerprint %s, shard %s); use another --out\n",
                     out.string().c_str(), record.at("fingerprint").get<std::string>().c_str(),
                     record.at("shard").get<std::string>().c_str());
        return kExitBadInput;
      }
    } catch (const nlohmann::json::exception& e) {
      std::fprintf(stderr, "protean: %s is not a sweep record (%s); use another --out\n", record_file.string().c_str(),
                   e.what());
      return kExitBadInput;
    }
  }
  try {
    fs::create_directories(out / "runs");
    sim::write_file_atomic(record_file, sweep_record(spec, shard_k, shard_n).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write the sweep folder %s: %s\n", out.string().c_str(), e.what());
    return kExitBadInput;
  }

  std::vector<SweepRow> rows;
  std::vector<Job> jobs;
  std::vector<const SweepRun*> job_runs;
  for (const auto& run : runs) {
    const fs::path dir = out / "runs" / run.name();
    if (auto summary = finished_summary(dir)) {
      rows.push_back({run, *summary});  // resumed: finished before
      continue;
    }
    Job job;
    // Only unfinished runs run again: an interrupted one is replaced whole.
    job.arguments = {"run",
                     spec.scenario_file.string(),
                     "--quiet",
                     "--no-render",
                     "--overwrite",
                     "--out",
                     dir.string(),
                     "--progress-file",
                     (out / "runs" / (run.name() + ".progress")).string()};
    // Runs the sweep does not keep write no trajectory (every figure it tables is the same).
    if (!options.keep_runs) job.arguments.push_back("--no-trajectory");
    job.arguments.insert(job.arguments.end(), options.run_arguments.begin(), options.run_arguments.end());
    for (const auto& o : run.overrides) job.arguments.insert(job.arguments.end(), {"--set", o});
    job.progress_file = (out / "runs" / (run.name() + ".progress")).string();
    job.log_file = (out / "runs" / (run.name() + ".log")).string();
    jobs.push_back(job);
    job_runs.push_back(&run);
  }
  const int parallel = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (!options.quiet) {
    std::printf("sweep %s: %zu runs in shard %s (%zu finished before), %d parallel jobs -> %s\n",
                fs::path(options.sweep_file).filename().c_str(), runs.size(), options.shard.c_str(), rows.size(),
                parallel, out.string().c_str());
    std::fflush(stdout);
  }
  // Without a terminal (a batch job's log) a line per finished run stands in for the bar.
  const bool log_lines = !options.quiet && !isatty(fileno(stderr));
  const auto start = std::chrono::steady_clock::now();
  run_jobs(jobs, parallel, "sweep", !options.quiet, [&](const Job& job, std::size_t done) {
    if (!log_lines) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
    std::fprintf(stderr, "[%zu/%zu] %s exit %d, %.0f s elapsed, about %.0f s to go\n", done, jobs.size(),
                 fs::path(job.log_file).stem().c_str(), job.exit_status, elapsed, eta);
  });
  std::size_t failed = 0, unfinished = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const fs::path dir = out / "runs" / job_runs[i]->name();
    std::error_code ec;
    fs::remove(jobs[i].progress_file, ec);
    auto summary = finished_summary(dir);
    if (!summary) {
      ++unfinished;  // interrupted or never started: the next sweep into this folder runs it
      continue;
    }
    if (jobs[i].exit_status != 0) ++failed;  // physics_error, stuck, unreachable: a result, kept in the table
    if (!options.keep_runs) trim_run_folder(dir);
    fs::remove(jobs[i].log_file, ec);
    rows.push_back({*job_runs[i], *summary});
  }
  const std::size_t finished = rows.size();
  try {
    sim::write_file_atomic(out / "sweep.csv", sweep_csv(spec.parameters, rows));
    sim::write_file_atomic(out / "sweep_means.csv", sweep_means_csv(spec.parameters, rows));
    if (!options.table.empty()) {
      const std::string md = sweep_means_markdown(spec.parameters, rows, options.table);
      sim::write_file_atomic(out / "sweep_means.md", md);
      if (!options.quiet) std::fputs(md.c_str(), stdout);
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "protean: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write the tables in %s: %s\n", out.string().c_str(), e.what());
    return kExitInternalError;
  }
  if (!options.plots.empty()) {
    try {
      for (const auto& file : plot_sweep(spec.parameters, rows, options.plots, out)) {
        if (!options.quiet) std::printf("wrote %s\n", file.string().c_str());
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "protean: sweep.csv is written, but the plots are not: %s\n", e.what());
    }
  }
  if (!options.quiet) {
    std::printf("%zu of %zu runs in sweep.csv (%zu ended early: physics_error, stuck or unreachable)\n", finished,
                runs.size(), failed);
  }
  if (unfinished > 0) {
    std::fprintf(stderr, "protean: %zu runs did not finish%s; run the same command again to resume\n", unfinished,
                 jobs_were_interrupted() ? " (interrupted)" : " (see their .log files)");
    return kExitRunFailed;
  }
  return kExitOk;
}

Command add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Run a parameter sweep: parameter lists x seeds, one row per run");
  sub->add_option("sweep_file", options->sweep_file, "sweep file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", options->out_dir, "sweep folder (default runs/<sweep name>); run again to resume");
  sub->add_option("--shard", options->shard, "run only share k of N: k/N (runs whose index % N == k - 1)");
  sub->add_option("--jobs", options->jobs, "parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--keep-runs", options->keep_runs, "keep every run's files (default: summary.json and scenario.yaml)");
  sub->add_flag("--quiet", options->quiet, "no progress and no report");
  sub->add_option("--plot", options->plots,
                  "sweep.csv columns to plot against each numeric parameter, e.g. metrics.rmsd_m,metrics.slip_mean")
      ->delimiter(',');
  sub->add_option("--table", options->table,
                  "sweep.csv columns for sweep_means.md: their mean (and spread) over the seeds of each setting")
      ->delimiter(',');
  return {sub, [options]() { return run_sweep(*options); }};
}

}  // namespace protean::tools
