#include "experiments/durable_io.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace apibrm::experiments::io {

namespace fs = std::filesystem;

namespace {

// The fault hook, read once from the environment.
struct Hook {
  std::string fail_op;
  long fail_at = 0, crash_at = 0;
  bool count = false;
  std::atomic<long> total{0};
  std::atomic<long> of_op{0};

  Hook() {
    if (const char* f = std::getenv("APIBRM_TEST_FAIL_IO")) {
      const std::string text(f);
      const size_t colon = text.find(':');
      if (colon != std::string::npos) {
        fail_op = text.substr(0, colon);
        fail_at = std::atol(text.c_str() + colon + 1);
      }
    }
    if (const char* c = std::getenv("APIBRM_TEST_CRASH_IO")) crash_at = std::atol(c);
    if (const char* c = std::getenv("APIBRM_TEST_COUNT_IO")) count = std::string(c) == "1";
  }
  ~Hook() {
    if (count) std::fprintf(stderr, "apibrm: io operations: %ld\n", total.load());
  }
  // 0, or the errno the operation op is to fail with.
  int step(const char* op) {
    const long n = ++total;
    if (crash_at > 0 && n == crash_at) ::kill(::getpid(), SIGKILL);
    if (fail_at <= 0) return 0;
    const bool counted = fail_op == "any" || fail_op == op;
    if (!counted) return 0;
    const long k = fail_op == "any" ? n : ++of_op;
    if (k != fail_at) return 0;
    return std::strcmp(op, "write") == 0 ? ENOSPC : EIO;
  }
};

Hook& hook() {
  static Hook h;
  return h;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw InputError(path.string() + ": " + what + " failed: " + std::strerror(error));
}

fs::path folder_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

int open_checked(const fs::path& path, int flags, mode_t mode) {
  if (const int e = hook().step("open")) fail(path, "open", e);
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, mode);
  if (fd < 0) fail(path, "open", errno);
  return fd;
}

void fsync_checked(int fd, const fs::path& path) {
  const int e = hook().step("fsync");
  if (e != 0 || ::fsync(fd) != 0) {
    const int err = e != 0 ? e : errno;
    ::close(fd);
    fail(path, "fsync", err);
  }
}

void close_checked(int fd, const fs::path& path) {
  const int e = hook().step("close");
  const int rc = ::close(fd);
  if (e != 0 || rc != 0) fail(path, "close", e != 0 ? e : errno);
}

}  // namespace

long operations() { return hook().total.load(); }

void write_synced(const fs::path& path, const std::string& content) {
  const int fd = open_checked(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  size_t done = 0;
  while (done < content.size()) {
    const int e = hook().step("write");
    const ssize_t w = e != 0 ? -1 : ::write(fd, content.data() + done, content.size() - done);
    if (w < 0 && e == 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int err = e != 0 ? e : (w == 0 ? ENOSPC : errno);
      ::close(fd);
      fail(path, "write", err);
    }
    done += static_cast<size_t>(w);
  }
  fsync_checked(fd, path);
  close_checked(fd, path);
}

void sync_folder(const fs::path& path) {
  const int fd = open_checked(path, O_RDONLY | O_DIRECTORY, 0);
  fsync_checked(fd, path);
  close_checked(fd, path);
}

namespace {
// After a rename the new state is in place: a failed sync says so (it may not survive a power loss).
void sync_after_rename(const fs::path& to, const fs::path& folder) {
  try {
    sync_folder(folder);
  } catch (const InputError& e) {
    throw UnsyncedError(to.string() + ": in place, but not synced to disk (" + e.what() + "); it may not survive a power loss");
  }
}
}  // namespace

void rename_synced(const fs::path& from, const fs::path& to) {
  if (const int e = hook().step("rename")) fail(to, "rename", e);
  if (::rename(from.c_str(), to.c_str()) != 0) fail(to, "rename from " + from.string(), errno);
  sync_after_rename(to, folder_of(to));
  if (folder_of(from) != folder_of(to)) sync_after_rename(to, folder_of(from));
}

bool exchange_synced(const fs::path& a, const fs::path& b) {
  if (const int e = hook().step("rename")) fail(b, "rename", e);
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno == EINVAL || errno == ENOSYS) return false;
    fail(b, "exchange with " + a.string(), errno);
  }
  sync_after_rename(b, folder_of(b));
  return true;
}

void make_folder(const fs::path& path, bool parents) {
  if (parents && path.has_parent_path() && path.parent_path() != path && !fs::is_directory(path.parent_path()))
    make_folder(path.parent_path(), true);
  if (const int e = hook().step("mkdir")) fail(path, "mkdir", e);
  if (::mkdir(path.c_str(), 0755) != 0) {
    if (errno == EEXIST && fs::is_directory(path)) return;
    fail(path, "mkdir", errno == EEXIST ? ENOTDIR : errno);
  }
  sync_folder(folder_of(path));
}

void remove_all(const fs::path& path) {
  if (const int e = hook().step("remove")) fail(path, "remove", e);
  std::error_code ec;
  fs::remove_all(path, ec);
  if (ec) fail(path, "remove", ec.value());
}

}  // namespace apibrm::experiments::io
