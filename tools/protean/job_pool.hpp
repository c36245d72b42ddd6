#pragma once
// Runs protean commands (runs) in parallel: at most `max_parallel` worker processes
// (`protean worker`), each running one job after another in its own process, so that the
// runs one worker makes share what a process reads once (a world's meshes, a robot's
// URDF, a seed's check), and no two runs ever share a process at the same time (Bullet's
// process-wide state), with a combined progress bar fed by each run's progress file. A
// worker that dies takes only its job with it: the next jobs go to a new one.

#include <functional>
#include <string>
#include <vector>

namespace protean::tools {

struct Job {
  std::vector<std::string> arguments;  ///< after the program name: a command, as `protean` takes it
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
