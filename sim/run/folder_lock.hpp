#pragma once
// One writer per output folder: an exclusive lock (flock) on DIR/.protean.lock, taken
// before anything is written and held until the writer ends (the kernel drops it when
// the process dies, however it dies). The lock file holds the writer's process id, so a
// second writer or a reader can say who is writing.

#include <filesystem>
#include <optional>

namespace protean::sim {

class FolderLock {
 public:
  /// Takes the lock on `dir` (which must exist). Empty when another process holds it;
  /// then `*holder_pid` is that process's id (0 if it could not be read).
  static std::optional<FolderLock> try_lock(const std::filesystem::path& dir, long* holder_pid);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  /// Lets go of the lock now.
  void release();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

/// The name of the lock file in a locked folder.
inline constexpr const char* kFolderLockFile = ".protean.lock";

/// The process id of whoever holds `dir`'s lock, if anyone does.
std::optional<long> folder_writer(const std::filesystem::path& dir);

}  // namespace protean::sim
