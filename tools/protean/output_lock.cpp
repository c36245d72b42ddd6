#include "tools/protean/output_lock.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

namespace protean::tools {

std::optional<sim::FolderLock> lock_output_folder(const std::filesystem::path& dir, double wait_s) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "protean: cannot create output folder %s: %s\n", dir.string().c_str(), ec.message().c_str());
    return std::nullopt;
  }
  long holder = 0;
  std::optional<sim::FolderLock> lock;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  try {
    while (!(lock = sim::FolderLock::try_lock(dir, &holder)) && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "protean: cannot write %s: %s\n", dir.string().c_str(), e.what());
    return std::nullopt;
  }
  if (!lock) {
    std::fprintf(stderr,
                 "protean: %s is being written by process %ld; wait for it to finish, or choose another --out\n",
                 dir.string().c_str(), holder);
  }
  return lock;
}

bool not_being_written(const std::filesystem::path& dir) {
  if (const auto writer = sim::folder_writer(dir)) {
    std::fprintf(stderr, "protean: %s is being written by process %ld; read it when that has finished\n",
                 dir.string().c_str(), *writer);
    return false;
  }
  return true;
}

}  // namespace protean::tools
