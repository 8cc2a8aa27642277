// SIGTERM and SIGINT as a request to stop at the next safe point (docs/REFERENCE.md, "Durability"):
// while a StopSignals lives, either signal only sets a flag; a checkpointed online run reads it at
// the end of each policy period, writes its final checkpoint and throws Interrupted, and a sweep
// stops launching, passes the signal to its runs and waits for them. Without a StopSignals the
// signals keep their default action (the process ends at once).
//   requires: one StopSignals at a time (a second one, nested, restores the first's handlers).
//   ensures:  stop_requested() is 0 until SIGTERM or SIGINT arrives while a StopSignals lives, then
//             that signal's number; the handlers only store it (async-signal-safe).
#pragma once

#include <stdexcept>
#include <string>

namespace apibrm {

class StopSignals {
 public:
  StopSignals();   // installs the handlers of SIGTERM and SIGINT
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

// The signal that asked to stop (SIGTERM or SIGINT), or 0.
int stop_requested();

// A run or sweep stopped by a signal at a safe point: the command line exits 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// "SIGTERM", "SIGINT", or "signal N".
std::string signal_name(int signal);

}  // namespace apibrm
