#pragma once
// Child protean processes for the benchmarks: each run's wall time and its own peak
// resident memory.

#include <filesystem>
#include <string>
#include <vector>

namespace protean::tools {

/// A child protean process (this very binary): its exit status, wall time and peak
/// resident memory.
struct ChildRun {
  int status = -1;
  double wall_s = 0.0;
  long peak_kib = 0;
};

/// Forks the process that starts every later child, while this one is still small.
/// Linux counts the pages a forked child inherits into its peak resident memory
/// (ru_maxrss), so a child forked by a process that has grown reports that process's
/// size when it is the larger. Call it first thing; without it, run_child forks directly.
void start_child_launcher();

/// Runs `protean ARGUMENTS...` with its stdout and stderr in `log`, and waits for it.
ChildRun run_child(const std::vector<std::string>& arguments, const std::filesystem::path& log);

}  // namespace protean::tools
