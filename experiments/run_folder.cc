#include "experiments/run_folder.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "experiments/durable_io.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {

// ".<name>" cut to this many bytes leaves room for ".checkpoint.tmp-<pid>" within NAME_MAX.
constexpr size_t kTempStem = 200;

fs::path folder_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

// Built by appending: GCC 12 misreports operator+ chains (-Wrestrict).
std::string temp_stem(const fs::path& target) {
  std::string s(".");
  s.append(target.filename().string(), 0, kTempStem);
  return s;
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// The pid of a hidden temporary name ending in "tmp-<pid>", or 0.
long temp_pid(const std::string& name) {
  const size_t at = name.rfind("tmp-");
  if (at == std::string::npos || at + 4 >= name.size()) return 0;
  for (size_t i = at + 4; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return 0;
  return std::atol(name.c_str() + at + 4);
}

bool is_output_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && (fs::exists(p / "manifest.json", ec) || fs::is_empty(p, ec));
}

}  // namespace

fs::path output_path(const std::string& flag, const std::string& text) {
  const std::string shown = flag + " " + (text.size() > 60 ? text.substr(0, 60) + "..." : text);
  if (text.empty()) throw ConfigError(flag + ": an empty path");
  if (text.size() >= PATH_MAX) throw ConfigError(shown + ": the path has more than " + std::to_string(PATH_MAX - 1) + " bytes (PATH_MAX)");
  fs::path p = fs::path(text).lexically_normal();
  while (!p.empty() && !p.has_filename() && p != p.root_path()) p = p.parent_path();
  const std::string name = p.filename().string();
  if (p.empty() || p == p.root_path() || name == "." || name == "..")
    throw ConfigError(shown + ": names no folder that can be created or replaced (give a new folder's name)");
  for (const fs::path& part : p)
    if (part.string().size() > NAME_MAX)
      throw ConfigError(shown + ": the name '" + part.string().substr(0, 40) + "...' has more than " + std::to_string(NAME_MAX) +
                        " bytes (NAME_MAX)");
  return p;
}

fs::path hidden_temp(const fs::path& target, const std::string& tag) {
  std::string s = temp_stem(target);
  s.append(".").append(tag).append("-").append(std::to_string(::getpid()));
  return folder_of(target) / s;
}

void remove_stale_temps(const fs::path& target) {
  const std::string stem = temp_stem(target);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_of(target), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem + ".", 0) != 0) continue;
    const long pid = temp_pid(name);
    if (pid > 0 && !alive(pid)) fs::remove_all(e.path(), ec);
  }
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  const fs::path parent = folder_of(path);
  if (!fs::is_directory(parent)) throw InputError(path.string() + ": folder does not exist");
  const fs::path temp = hidden_temp(path, "tmp");
  try {
    io::write_synced(temp, content);
    io::rename_synced(temp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunFolder::RunFolder(fs::path target, bool overwrite, std::string flag)
    : target_(std::move(target)), flag_(std::move(flag)) {
  const std::string what = flag_ + " " + target_.string();
  std::error_code ec;
  const bool exists = fs::symlink_status(target_, ec).type() != fs::file_type::not_found && !ec;
  const std::string replace = flag_.rfind("--", 0) == 0 ? "--overwrite" : "overwrite=True";
  if (exists && !overwrite) throw InputError(what + ": already exists (choose another folder or pass " + replace + ")");
  if (exists && !is_output_folder(target_))
    throw InputError(what + ": not an apibrm output folder (a file, or a folder without manifest.json); " + replace + " replaces only those");
  io::make_folder(folder_of(target_), true);
  remove_stale_temps(target_);
  temp_ = hidden_temp(target_, "tmp");
  io::remove_all(temp_);
  io::make_folder(temp_, false);
  folders_.insert(temp_);
}

RunFolder::~RunFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void RunFolder::write(const std::string& name, const std::string& content) {
  const fs::path rel(name);
  if (rel.empty() || rel.is_absolute() || name.find("..") != std::string::npos)
    throw InputError("run folder: \"" + name + "\" is not a file name inside the folder");
  if (rel.has_parent_path()) {
    fs::path at = temp_;
    for (const fs::path& part : rel.parent_path()) {
      at /= part;
      if (folders_.insert(at).second) io::make_folder(at, false);
    }
  }
  io::write_synced(temp_ / rel, content);
}

// The old folder goes to temp_'s name in the same step as the new one comes in; then it is removed.
void RunFolder::replace_existing() {
  bool exchanged = false;
  try {
    exchanged = io::exchange_synced(temp_, target_);
  } catch (const io::UnsyncedError&) {
    committed_ = true;  // the new folder is in place; temp_ holds the old one, removed as a stale temporary later
    throw;
  }
  if (!exchanged) {
    // No RENAME_EXCHANGE on this file system: the old folder aside, the new one in, the old removed.
    const fs::path aside = hidden_temp(target_, "old.tmp");
    io::rename_synced(target_, aside);
    try {
      io::rename_synced(temp_, target_);
    } catch (...) {
      std::error_code ec;
      fs::rename(aside, target_, ec);  // the old folder back in place
      throw;
    }
    temp_ = aside;
  }
  committed_ = true;
  try {
    io::remove_all(temp_);
  } catch (const std::exception& e) {
    std::cerr << "apibrm: warning: the replaced folder was left at " << temp_.string() << " (" << e.what() << ")\n";
  }
}

void RunFolder::commit() {
  for (auto it = folders_.rbegin(); it != folders_.rend(); ++it) io::sync_folder(*it);
  std::error_code ec;
  if (fs::symlink_status(target_, ec).type() != fs::file_type::not_found && !ec) return replace_existing();
  try {
    io::rename_synced(temp_, target_);
  } catch (const io::UnsyncedError&) {
    committed_ = true;
    throw;
  }
  committed_ = true;
}

fs::path RunFolder::first_free(const fs::path& base) {
  if (!fs::exists(base)) return base;
  for (int k = 2;; ++k) {
    fs::path p = base;
    p += std::string("-").append(std::to_string(k));
    if (!fs::exists(p)) return p;
  }
}

long peak_memory_kb() {
  struct rusage ru {};
  ::getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

}  // namespace apibrm::experiments
