#include "sim/run/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

namespace protean::sim {

namespace {
long read_pid(int fd) {
  char buffer[32] = {};
  const ssize_t n = pread(fd, buffer, sizeof buffer - 1, 0);
  return n > 0 ? std::strtol(buffer, nullptr, 10) : 0;
}
}  // namespace

std::optional<FolderLock> FolderLock::try_lock(const std::filesystem::path& dir, long* holder_pid) {
  const std::string path = (dir / kFolderLockFile).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (holder_pid) *holder_pid = 0;
    throw std::filesystem::filesystem_error("cannot open the lock file", path,
                                            std::error_code(errno, std::generic_category()));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (holder_pid) *holder_pid = read_pid(fd);
    ::close(fd);
    return std::nullopt;
  }
  const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds even if its note of who holds it could not be written.
  }
  return FolderLock(fd);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() { release(); }

void FolderLock::release() {
  if (fd_ < 0) return;
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
  fd_ = -1;
}

std::optional<long> folder_writer(const std::filesystem::path& dir) {
  const std::string path = (dir / kFolderLockFile).string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<long> writer;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    writer = read_pid(fd);
  } else {
    ::flock(fd, LOCK_UN);
  }
  ::close(fd);
  return writer;
}

}  // namespace protean::sim
