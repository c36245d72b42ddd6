// protean worker (not listed in --help): runs the jobs the job pool hands it, one after
// another in this one process, so that runs which share a world share its set-up
// (job_pool.hpp). Each job is a line on stdin: a JSON array whose first string is the log
// file and the rest the command line (a `run`). The job's output goes to its log; its
// exit status, a line, to file descriptor 3. The worker ends at the end of its input.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/protean/command_line.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

namespace {

/// Sends the process's output to `log` from now on (both streams).
bool redirect_output(const std::string& log) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::cout.flush();
  std::cerr.flush();
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  dup2(fd, STDOUT_FILENO);
  dup2(fd, STDERR_FILENO);
  close(fd);
  return true;
}

int work() {
  std::FILE* reports = fdopen(3, "w");
  if (reports == nullptr) {
    std::fprintf(stderr, "protean worker: no report channel (file descriptor 3)\n");
    return kExitBadInput;
  }
  for (std::string line; std::getline(std::cin, line);) {
    int status = kExitInternalError;
    try {
      const auto job = nlohmann::json::parse(line).get<std::vector<std::string>>();
      if (job.size() >= 2 && redirect_output(job.front())) {
        status = run_command_line({job.begin() + 1, job.end()});
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "protean worker: a job it cannot read: %s\n", e.what());
    }
    std::fflush(stdout);
    std::fflush(stderr);
    std::cout.flush();
    std::cerr.flush();
    std::fprintf(reports, "%d\n", status);
    std::fflush(reports);
  }
  return kExitOk;
}

}  // namespace

Command add_worker_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("worker", "runs the job pool's jobs in one process (used by table1, sweep, ...)");
  sub->group("");  // not listed: nobody runs it by hand
  return {sub, [] { return work(); }};
}

}  // namespace protean::tools
