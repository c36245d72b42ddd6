#include "sim/run/atomic_file.hpp"

#include <stdexcept>

namespace protean::sim {

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  AtomicOutputFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), part_path_(path_.string() + ".part") {
  out_.open(part_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const auto folder = path_.parent_path();
    const bool no_folder = !folder.empty() && !std::filesystem::is_directory(folder);
    throw std::runtime_error("cannot write " + path_.string() +
                             (no_folder ? ": the folder " + folder.string() + " does not exist" : ""));
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (out_.is_open()) out_.close();
}

void AtomicOutputFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    throw std::runtime_error("writing " + part_path_.string() + " failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(part_path_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + part_path_.string() + ": " + ec.message());
  committed_ = true;
}

}  // namespace protean::sim
