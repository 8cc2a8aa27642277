#include "core/parallel.h"

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include <omp.h>

namespace apibrm {

namespace {
int g_threads = 0;  // 0: every core
}  // namespace

void set_threads(int n) {
  if (n < 0) throw std::invalid_argument("threads: " + std::to_string(n) + " must be >= 0 (0: every core)");
  g_threads = n;
}

int threads_setting() { return g_threads; }

int threads() { return g_threads > 0 ? g_threads : omp_get_num_procs(); }

void parallel_for(long n, const std::function<void(long)>& body) {
  if (n <= 0) return;
  const int t = threads();
  if (t == 1 || n == 1) {
    for (long i = 0; i < n; ++i) body(i);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 1) num_threads(t)
  for (long i = 0; i < n; ++i) {
    try {
      body(i);
    } catch (...) {
      errors[static_cast<size_t>(i)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace apibrm
