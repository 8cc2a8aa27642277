// Atomic output (docs/REFERENCE.md, "Durability"): every file of a run appears at once or not at
// all, and a replaced folder is either the old one or the complete new one, whatever fails or
// whenever the process is killed.
//   output_path       — a folder path as the user typed it, normalised and checked before use;
//   write_file_atomic — one file: written beside the target, fsync'd, renamed over it, its folder
//                       synced;
//   RunFolder         — a run's folder: created hidden beside the target when the run starts (an
//                       unwritable place is refused before any computation), filled, and swapped
//                       into place at commit(); if the run fails before commit(), the temporary
//                       folder is removed and the target is untouched.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace apibrm::experiments {

// TEXT (the value of `flag`, e.g. --out) as a folder path: "." and ".." resolved lexically, a
// trailing '/' dropped ("runs/x/" is the folder runs/x). ConfigError naming the flag when it is
// empty, the root, "." or "..", when one of its names has more than 255 bytes (NAME_MAX) or the
// whole more than 4095 (PATH_MAX).
std::filesystem::path output_path(const std::string& flag, const std::string& text);

// ".<name>.<tag>-<pid>" beside target, the name shortened so that the whole fits NAME_MAX.
std::filesystem::path hidden_temp(const std::filesystem::path& target, const std::string& tag);
// Removes the hidden temporaries of target (its folder's and its checkpoint's) left by processes
// that no longer run.
void remove_stale_temps(const std::filesystem::path& target);

void write_file_atomic(const std::filesystem::path& path, const std::string& content);
// The whole file as bytes; "" when it cannot be opened.
std::string read_file(const std::filesystem::path& path);

class RunFolder {
 public:
  // Refuses (InputError naming `flag`) a target that exists, unless overwrite; with overwrite, one
  // that is not an output folder (a file, or a non-empty folder without manifest.json). Creates
  // the parent folders and the hidden temporary folder now, so that an unwritable place fails here.
  RunFolder(std::filesystem::path target, bool overwrite, std::string flag = "--out");
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // name: a path inside the folder ("runs/lspi-seed1/q_values.csv"); its folders are created.
  void write(const std::string& name, const std::string& content);
  // Syncs the folder and puts it in place: renamed in, or atomically exchanged with the existing
  // target (whose old contents are then removed).
  void commit();
  const std::filesystem::path& target() const { return target_; }

  // First free folder among base, base-2, base-3, ...
  static std::filesystem::path first_free(const std::filesystem::path& base);

 private:
  void replace_existing();
  std::filesystem::path target_, temp_;
  std::string flag_;
  bool committed_ = false;
  std::set<std::filesystem::path> folders_;  // the folders inside temp_ that received files
};

// Peak resident set size of this process in kB (getrusage).
long peak_memory_kb();

}  // namespace apibrm::experiments
