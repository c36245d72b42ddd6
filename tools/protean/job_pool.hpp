#pragma once
// Runs protean subprocesses in parallel (one per run: every run has its own process,
// so Bullet's process-wide state is never shared between runs), at most `jobs` at a
// time, with a combined progress bar fed by each child's progress file.

#include <functional>
#include <string>
#include <vector>

namespace protean::tools {

struct Job {
  std::vector<std::string> arguments;  ///< after the program name
  std::string progress_file;           ///< the child writes its fraction done here
  std::string log_file;                ///< the child's stdout and stderr
  int exit_status = -1;
};

/// Runs every job; returns when all have ended (or after SIGINT/SIGTERM, when the
/// children are stopped too and the unstarted jobs keep exit_status -1). `on_done`, if
/// given, hears of each job as it ends, with the number ended so far.
void run_jobs(std::vector<Job>& jobs, int max_parallel, const std::string& label, bool show_progress,
              const std::function<void(const Job&, std::size_t done)>& on_done = {});

/// Whether an interrupt (SIGINT or SIGTERM) stopped the last run_jobs.
bool jobs_were_interrupted();

/// The path of the running executable.
std::string self_executable();

}  // namespace protean::tools
