#include "tools/protean/child_process.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace protean::tools {

namespace {

/// The launcher's two pipes, from this process's side; -1 when there is no launcher.
int to_launcher = -1;
int from_launcher = -1;

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, p, size);
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = read(fd, p, size);
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool write_string(int fd, const std::string& s) {
  const std::uint64_t size = s.size();
  return write_all(fd, &size, sizeof size) && write_all(fd, s.data(), s.size());
}

bool read_string(int fd, std::string& s) {
  std::uint64_t size = 0;
  if (!read_all(fd, &size, sizeof size)) return false;
  s.resize(size);
  return read_all(fd, s.data(), size);
}

/// Forks and execs `protean ARGUMENTS...` with its output in `log`; waits for it.
void fork_and_wait(const std::vector<std::string>& arguments, const std::string& log, int& status_out,
                   long& peak_kib_out) {
  std::fflush(stdout);  // or the child would print our buffered lines again
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out != nullptr) dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> argv{const_cast<char*>("protean")};
    for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  status_out = -1;
  peak_kib_out = 0;
  if (pid > 0 && wait4(pid, &status, 0, &usage) == pid) {
    status_out = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    peak_kib_out = usage.ru_maxrss;
  }
}

/// The launcher: one request after another (arguments, log path), answered with the
/// child's status and peak; it ends when the pipe closes.
[[noreturn]] void launcher_loop(int requests, int answers) {
  for (;;) {
    std::uint64_t count = 0;
    if (!read_all(requests, &count, sizeof count)) _exit(0);
    std::vector<std::string> arguments(count);
    for (auto& a : arguments) {
      if (!read_string(requests, a)) _exit(0);
    }
    std::string log;
    if (!read_string(requests, log)) _exit(0);
    int status = -1;
    long peak_kib = 0;
    fork_and_wait(arguments, log, status, peak_kib);
    if (!write_all(answers, &status, sizeof status) || !write_all(answers, &peak_kib, sizeof peak_kib)) _exit(0);
  }
}

}  // namespace

void start_child_launcher() {
  if (to_launcher >= 0) return;
  int requests[2];
  int answers[2];
  if (pipe(requests) != 0) return;
  if (pipe(answers) != 0) {
    close(requests[0]);
    close(requests[1]);
    return;
  }
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(requests[1]);
    close(answers[0]);
    launcher_loop(requests[0], answers[1]);
  }
  close(requests[0]);
  close(answers[1]);
  if (pid < 0) {
    close(requests[1]);
    close(answers[0]);
    return;
  }
  to_launcher = requests[1];
  from_launcher = answers[0];
}

ChildRun run_child(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  const auto start = std::chrono::steady_clock::now();
  ChildRun run;
  bool asked = false;
  if (to_launcher >= 0) {
    const std::uint64_t count = arguments.size();
    asked = write_all(to_launcher, &count, sizeof count);
    for (const auto& a : arguments) asked = asked && write_string(to_launcher, a);
    asked = asked && write_string(to_launcher, log.string()) &&
            read_all(from_launcher, &run.status, sizeof run.status) &&
            read_all(from_launcher, &run.peak_kib, sizeof run.peak_kib);
  }
  if (to_launcher >= 0 && !asked) {  // the launcher is gone: fork from here from now on
    close(to_launcher);
    close(from_launcher);
    to_launcher = from_launcher = -1;
  }
  if (!asked) fork_and_wait(arguments, log.string(), run.status, run.peak_kib);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace protean::tools
