#include "experiments/run_folder.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/error.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {
// ".<name>.tmp-<pid>" beside the target (built by appending: GCC 12 misreports operator+ chains).
fs::path hidden_temp(const fs::path& parent, const fs::path& name) {
  std::string s(".");
  s.append(name.filename().string());
  s.append(".tmp-");
  s.append(std::to_string(::getpid()));
  return parent / s;
}

void write_and_sync(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw InputError(path.string() + ": cannot create file");
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w <= 0) {
      ::close(fd);
      throw InputError(path.string() + ": write failed (disk full?)");
    }
    done += static_cast<size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
}
}  // namespace

void write_file_atomic(const fs::path& path, const std::string& content) {
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent)) throw InputError(std::string(path.string()).append(": folder does not exist"));
  const fs::path temp = hidden_temp(parent, path);
  try {
    write_and_sync(temp, content);
    fs::rename(temp, path);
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

RunFolder::RunFolder(fs::path target, bool overwrite) : target_(std::move(target)), overwrite_(overwrite) {
  if (fs::exists(target_) && !overwrite_)
    throw InputError(std::string("--out ").append(target_.string()).append(": already exists (choose another folder or pass --overwrite)"));
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError("--out " + target_.string() + ": cannot create " + parent.string() + ": " + ec.message());
  temp_ = hidden_temp(parent, target_);
  fs::remove_all(temp_, ec);
  fs::create_directory(temp_, ec);
  if (ec) throw InputError("--out " + target_.string() + ": cannot create " + temp_.string() + ": " + ec.message());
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
  if (rel.has_parent_path()) fs::create_directories(temp_ / rel.parent_path());
  write_and_sync(temp_ / rel, content);
}

void RunFolder::commit() {
  std::error_code ec;
  if (overwrite_ && fs::exists(target_)) fs::remove_all(target_, ec);
  fs::rename(temp_, target_, ec);
  if (ec) throw InputError("--out " + target_.string() + ": cannot move results into place: " + ec.message());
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
