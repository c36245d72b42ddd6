#pragma once
// Files that readers never see half-written: content goes to a temporary name in the
// same folder and is renamed into place.

#include <filesystem>
#include <fstream>
#include <string_view>

namespace protean::sim {

/// Writes `content` to `path` through a temporary file and a rename. Throws
/// std::runtime_error naming the path when the folder is not writable or the disk is full.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// A file streamed to "<path>.part" and renamed to `path` by commit(). Until then readers
/// see no file at `path`; an uncommitted stream is left as .part for inspection.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames into place; throws on any write error.
  void commit();
  bool committed() const { return committed_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path part_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace protean::sim
