#include "tools/protean/job_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "tools/protean/progress_bar.hpp"

extern char** environ;

namespace protean::tools {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

double read_fraction(const std::string& path) {
  std::ifstream in(path);
  double fraction = 0.0;
  if (in >> fraction) return fraction;
  return 0.0;
}

pid_t spawn(const Job& job) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // The child is a fork of this process, so /proc/self/exe is this very binary, even if
  // it was rebuilt (deleted) meanwhile: a study never mixes two builds.
  const std::string program = "/proc/self/exe";
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : job.arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + self_executable());
  return pid;
}

}  // namespace

std::string self_executable() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot find the protean executable (/proc/self/exe)");
  return std::string(buffer, static_cast<std::size_t>(n));
}

bool jobs_were_interrupted() { return g_stop.load(); }

void run_jobs(std::vector<Job>& jobs, int max_parallel, const std::string& label, bool show_progress,
              const std::function<void(const Job&, std::size_t done)>& on_done) {
  g_stop.store(false);
  auto previous_int = std::signal(SIGINT, request_stop);
  auto previous_term = std::signal(SIGTERM, request_stop);
  ProgressBar bar(label, show_progress);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::size_t done = 0;
  while (done < jobs.size()) {
    while (!g_stop.load() && next < jobs.size() && static_cast<int>(running.size()) < max_parallel) {
      running[spawn(jobs[next])] = next;
      ++next;
    }
    if (g_stop.load()) {
      for (const auto& [pid, index] : running) kill(pid, SIGTERM);  // children flush and say interrupted
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      jobs[running[pid]].exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      const std::size_t index = running[pid];
      running.erase(pid);
      ++done;
      if (on_done) on_done(jobs[index], done);
      continue;
    }
    if (g_stop.load() && running.empty()) break;
    double progress = static_cast<double>(done);
    for (const auto& [p, index] : running) progress += std::min(1.0, read_fraction(jobs[index].progress_file));
    bar.update(progress / static_cast<double>(jobs.size()), std::to_string(done) + "/" + std::to_string(jobs.size()) +
                                                                " runs, " + std::to_string(running.size()) +
                                                                " running");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  bar.finish();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
}

}  // namespace protean::tools
