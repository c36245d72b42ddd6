#pragma once
// Running a sweep file into a folder: every run of this shard as its own process on all
// cores, resuming the runs that finished before, then sweep.csv. `protean sweep` is this;
// `protean strategies` runs the sweep file it writes through it.

#include <string>
#include <vector>

namespace protean::tools {

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  std::string shard = "1/1";
  int jobs = 0;
  bool keep_runs = false;
  bool quiet = false;
  std::vector<std::string> plots;          ///< sweep.csv columns to plot against each parameter
  std::vector<std::string> table;          ///< sweep.csv columns for sweep_means.md (mean over seeds)
  std::vector<std::string> run_arguments;  ///< added to every run's command line (the team study's --team)
};

/// The process exit status (ExitStatus): 0 when every run of the shard finished.
int run_sweep(const SweepOptions& options);

}  // namespace protean::tools
