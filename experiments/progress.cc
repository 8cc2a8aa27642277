#include "experiments/progress.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace apibrm::experiments {

ProgressBar::ProgressBar(long total_steps)
    : total_(std::max(1L, total_steps)), start_(std::chrono::steady_clock::now()), last_(start_) {
  const char* off = std::getenv("APIBRM_NO_PROGRESS");
  const char* force = std::getenv("APIBRM_PROGRESS");
  always_ = force && std::strcmp(force, "always") == 0;
  enabled_ = always_ || (isatty(fileno(stderr)) && !(off && std::strcmp(off, "0") != 0 && *off));
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long done, const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!always_ && (now - start_ < std::chrono::seconds(2) || (drawn_ && now - last_ < std::chrono::milliseconds(250))))
    return;
  last_ = now;
  const double frac = std::clamp(static_cast<double>(done) / static_cast<double>(total_), 0.0, 1.0);
  constexpr int width = 30;
  const int filled = static_cast<int>(frac * width);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(width - filled), '.');
  std::fprintf(stderr, "\r\033[K[%s] %3.0f%% %s  %.0f s", bar.c_str(), 100 * frac, text.c_str(), elapsed);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace apibrm::experiments
