// The file operations every result goes through (docs/REFERENCE.md, "Durability"): each one
// checked, each failure an InputError naming the path and the system's reason (exit code 2), and
// each one counted by the fault hook below, so that the fault-injection suite
// (tests/experiments/fault_test.py) can fail or crash any one of them.
//
// Fault hook (tests only):
//   APIBRM_TEST_FAIL_IO=OP:K   the K-th operation OP of this process fails (EIO; ENOSPC for a
//                               write), OP one of open, write, fsync, close, rename, mkdir, remove,
//                               or any (the K-th of all of them);
//   APIBRM_TEST_CRASH_IO=K      the process kills itself (SIGKILL) just before its K-th operation;
//   APIBRM_TEST_COUNT_IO=1      prints "apibrm: io operations: N" on stderr at exit.
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"

namespace apibrm::experiments::io {

// A rename that happened, followed by a folder sync that failed: the new state is visible and
// complete, but may not survive a power loss (exit code 2 like every InputError).
class UnsyncedError : public InputError {
 public:
  using InputError::InputError;
};

// content into a new file at path (created or truncated), written in full, fsync'd and closed.
void write_synced(const std::filesystem::path& path, const std::string& content);
// rename(from, to) (to replaced when it is a file or an empty folder), then the folders of both
// synced; UnsyncedError when a sync fails after the rename.
void rename_synced(const std::filesystem::path& from, const std::filesystem::path& to);
// Swaps two existing paths atomically (renameat2 RENAME_EXCHANGE); false when the file system
// cannot (EINVAL), with nothing changed. Syncs their folder.
bool exchange_synced(const std::filesystem::path& a, const std::filesystem::path& b);
// mkdir; with parents, every missing folder above it too. An existing folder is fine.
void make_folder(const std::filesystem::path& path, bool parents);
// Removes a file or a folder with everything in it (absent is fine).
void remove_all(const std::filesystem::path& path);
// fsync of a folder, so that a rename or a new entry in it survives a power loss.
void sync_folder(const std::filesystem::path& path);

// The hook's counter (tests): operations made so far by this process.
long operations();

}  // namespace apibrm::experiments::io
