// Atomic output: every file of a run appears at once or not at all (docs/ARCHITECTURE.md).
//   write_file_atomic — one file: written beside the target, fsync'd, renamed over it.
//   RunFolder         — a run's folder: files go into a hidden temporary folder beside the target
//                       and appear all at once when commit() renames it; if the run fails before
//                       commit(), the temporary folder is removed and nothing is left behind.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace apibrm::experiments {

void write_file_atomic(const std::filesystem::path& path, const std::string& content);
// The whole file as bytes; "" when it cannot be opened.
std::string read_file(const std::filesystem::path& path);

class RunFolder {
 public:
  // Throws InputError if `target` exists (unless overwrite) or its parent cannot be created.
  RunFolder(std::filesystem::path target, bool overwrite);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // name: a path inside the folder ("runs/lspi-seed1/q_values.csv"); its folders are created.
  void write(const std::string& name, const std::string& content);
  void commit();
  const std::filesystem::path& target() const { return target_; }

  // First free folder among base, base-2, base-3, ...
  static std::filesystem::path first_free(const std::filesystem::path& base);

 private:
  std::filesystem::path target_, temp_;
  bool overwrite_;
  bool committed_ = false;
};

// Peak resident set size of this process in kB (getrusage).
long peak_memory_kb();

}  // namespace apibrm::experiments
