// A one-line progress bar on stderr for long runs: shown only when stderr is a terminal, from two
// seconds into the run, redrawn at most four times a second, erased when the run ends. Set
// APIBRM_NO_PROGRESS=1 to silence it, APIBRM_PROGRESS=always to draw it at every update on any
// stderr (tests, logs).
#pragma once

#include <chrono>
#include <string>

namespace apibrm::experiments {

class ProgressBar {
 public:
  explicit ProgressBar(long total_steps);
  ~ProgressBar();
  // done: steps so far; text: what follows the bar (simulated time, samples, |S|, score).
  void update(long done, const std::string& text);
  void finish();

 private:
  long total_;
  bool enabled_;
  bool always_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace apibrm::experiments
