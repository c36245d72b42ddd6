#include "tools/protean/job_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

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

/// A `protean worker` process: jobs go down its standard input, their exit statuses come
/// back on its file descriptor 3.
struct Worker {
  pid_t pid = -1;
  int jobs_fd = -1;
  int reports_fd = -1;
  std::optional<std::size_t> job;  ///< the job it is running
  std::string reports;             ///< report text not yet ended by a newline
  bool stopped = false;            ///< sent SIGTERM
};

Worker start_worker() {
  int jobs[2], reports[2];
  if (pipe2(jobs, O_CLOEXEC) != 0 || pipe2(reports, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, jobs[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, reports[1], 3);
  // Until its first job sends them to a log, nothing of its own is worth reading.
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // A fork of this process: /proc/self/exe is this very binary, even if it was rebuilt
  // (deleted) meanwhile, so a study never mixes two builds.
  const std::string program = "/proc/self/exe";
  char worker[] = "worker";
  char* argv[] = {const_cast<char*>(program.c_str()), worker, nullptr};
  Worker w;
  const int error = posix_spawn(&w.pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(jobs[0]);
  close(reports[1]);
  if (error != 0) {
    close(jobs[1]);
    close(reports[0]);
    throw std::runtime_error("cannot start " + self_executable());
  }
  w.jobs_fd = jobs[1];
  w.reports_fd = reports[0];
  return w;
}

/// Hands `job` to the idle `worker`; false if the worker is gone.
bool assign(Worker& worker, const Job& job, std::size_t index) {
  nlohmann::json line = nlohmann::json::array({job.log_file});
  for (const auto& a : job.arguments) line.push_back(a);
  const std::string text = line.dump() + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(worker.jobs_fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  worker.job = index;
  return true;
}

/// A worker's exit status as a job's (a signal: 128 + its number).
int status_of(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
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
  // A worker that dies leaves its pipe closed: writing to it must fail, not kill us.
  auto previous_pipe = std::signal(SIGPIPE, SIG_IGN);
  ProgressBar bar(label, show_progress);
  std::vector<Worker> workers;
  std::size_t next = 0;
  std::size_t done = 0;
  auto finish_job = [&](Worker& w, int status) {
    Job& job = jobs[*w.job];
    job.exit_status = status;
    w.job.reset();
    ++done;
    if (on_done) on_done(job, done);
  };
  auto retire = [&](std::size_t i) {
    Worker& w = workers[i];
    if (w.jobs_fd >= 0) close(w.jobs_fd);
    close(w.reports_fd);
    int status = 0;
    while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (w.job) finish_job(w, status_of(status));  // it died running one
    workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(i));
  };
  const std::size_t wanted = std::min(jobs.size(), static_cast<std::size_t>(std::max(1, max_parallel)));
  while (done < jobs.size()) {
    const bool stopping = g_stop.load();
    // Every idle worker gets the next job; workers are started while jobs wait for one.
    while (!stopping && next < jobs.size()) {
      Worker* idle = nullptr;
      for (Worker& w : workers) {
        if (!w.job && w.jobs_fd >= 0) {
          idle = &w;
          break;
        }
      }
      if (idle == nullptr && workers.size() < wanted) {
        workers.push_back(start_worker());
        idle = &workers.back();
      }
      if (idle == nullptr) break;
      if (!assign(*idle, jobs[next], next)) {
        close(idle->jobs_fd);  // gone: it is retired when its reports end
        idle->jobs_fd = -1;
        continue;
      }
      ++next;
    }
    if (stopping) {
      // The runs under way flush and say interrupted; unstarted jobs keep exit status -1.
      for (Worker& w : workers) {
        if (w.jobs_fd >= 0) {
          close(w.jobs_fd);
          w.jobs_fd = -1;
        }
        if (w.job && !w.stopped) {
          kill(w.pid, SIGTERM);
          w.stopped = true;
        }
      }
      bool any_running = false;
      for (const Worker& w : workers) any_running = any_running || w.job.has_value();
      if (!any_running) break;
    }
    std::vector<pollfd> fds;
    for (const Worker& w : workers) fds.push_back({w.reports_fd, POLLIN, 0});
    const int ready = poll(fds.data(), fds.size(), 100);
    if (ready > 0) {
      for (std::size_t i = fds.size(); i-- > 0;) {
        if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
        Worker& w = workers[i];
        char buffer[256];
        const ssize_t n = read(w.reports_fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          retire(i);  // the worker is gone
          continue;
        }
        w.reports.append(buffer, static_cast<std::size_t>(n));
        for (std::size_t end; (end = w.reports.find('\n')) != std::string::npos;) {
          const int status = std::stoi(w.reports.substr(0, end));
          w.reports.erase(0, end + 1);
          if (w.job) finish_job(w, status);
        }
      }
    }
    double progress = static_cast<double>(done);
    std::size_t running = 0;
    for (const Worker& w : workers) {
      if (!w.job) continue;
      ++running;
      progress += std::min(1.0, read_fraction(jobs[*w.job].progress_file));
    }
    bar.update(progress / static_cast<double>(jobs.size()), std::to_string(done) + "/" + std::to_string(jobs.size()) +
                                                                " runs, " + std::to_string(running) + " running");
  }
  // Done (or stopped): each worker ends at the end of its input.
  while (!workers.empty()) retire(workers.size() - 1);
  bar.finish();
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  std::signal(SIGPIPE, previous_pipe);
}

}  // namespace protean::tools
