// The status of a planned run of a sweep, as sweep.csv, FOLDER.failed.json and the MPI messages
// spell it (docs/REFERENCE.md, "Sweeps and checkpoints").
#pragma once

#include <string>

#include "core/names.h"

namespace apibrm::experiments {

enum class RunStatus {
  pending,  // not made yet
  ok,       // finished: its manifest.json has the planned config_hash
  failed,   // exited non-zero, crashed, or its manifest does not match the plan
  timeout,  // killed at --timeout
  skipped,  // not made: its cell had a failed screening run (--skip-failed-cells)
};

inline constexpr NameTable<RunStatus, 5> kRunStatuses{{{RunStatus::pending, "pending"},
                                                      {RunStatus::ok, "ok"},
                                                      {RunStatus::failed, "failed"},
                                                      {RunStatus::timeout, "timeout"},
                                                      {RunStatus::skipped, "skipped"}}};

inline std::string to_string(RunStatus s) { return name_of(kRunStatuses, s); }
// ConfigError naming `where` (a file) when text is not a status.
inline RunStatus parse_run_status(const std::string& text, const std::string& where) { return parse_name(kRunStatuses, text, where); }
// failed or timeout: a made run that did not finish.
inline bool did_not_finish(RunStatus s) { return s == RunStatus::failed || s == RunStatus::timeout; }

}  // namespace apibrm::experiments
