#pragma once
// What the studies built on a sweep share (`protean strategies`, `protean team`): the
// study's sweep file written into its folder (a folder that holds another study is
// refused), this shard run through the sweep runner (resuming finished runs), and then
// the report, or for one shard of several the command that reports on them all.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/sweep_spec.hpp"

namespace protean::tools {

struct StudySweep {
  std::string command;  ///< the study's command name, for messages ("strategies")
  std::filesystem::path out;
  std::string sweep_file_name;  ///< in `out`, e.g. strategies_sweep.yaml
  std::string sweep_text;
  std::vector<std::string> run_arguments;  ///< added to every run's command line
  std::string shard = "1/1";
  int jobs = 0;
  bool quiet = false;
  bool no_report = false;
};

/// The sweep a study folder (or a shard's) holds, from its sweep.json; empty with `error`
/// set when there is none or it cannot be read (`what`: "a strategies folder").
std::optional<sim::scenario::SweepSpec> study_spec(const std::filesystem::path& dir, const std::string& what,
                                                   std::string& error);

/// Whether every --set of a study is key.path=value on a key the study does not set itself
/// (`claimed`); says why not on stderr, with `why` after a claimed key.
bool study_sets_valid(const std::string& command, const std::vector<std::string>& sets,
                      const std::function<bool(const std::string& key)>& claimed, const std::string& why);

/// Whether `engine` is one a study runs on (kinematic or bullet); says why not on stderr.
bool study_engine_valid(const std::string& command, const std::string& engine);

/// Writes a study's report into `out`: NAME.csv and NAME.md (the markdown printed unless
/// `quiet`), then IMAGE by `draw` (a failure there leaves the tables, and says so). The
/// process exit status.
int write_study_report(const std::filesystem::path& out, const std::string& name, const std::string& csv,
                       const std::string& markdown, const std::string& image,
                       const std::function<void(const std::filesystem::path&)>& draw, bool quiet);

/// Runs the study's shard; calls `report` with the wall time when the whole study (shard
/// 1/1) has finished. The process exit status.
int run_study_sweep(const StudySweep& study, const std::function<int(double wall_s)>& report);

}  // namespace protean::tools
