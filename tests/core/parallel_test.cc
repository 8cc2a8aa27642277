// core/parallel.h: every index runs exactly once whatever the thread count, the count is set and
// read back (0: every core), negative counts are refused, and the exception of the lowest failing
// index is the one rethrown.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel.h"

namespace apibrm {
namespace {

TEST(Parallel, EveryIndexRunsOnceForEveryThreadCount) {
  for (int t : {1, 2, 3}) {
    set_threads(t);
    EXPECT_EQ(threads(), t);
    std::vector<int> hits(1000, 0);
    parallel_for(1000, [&](long i) { hits[static_cast<size_t>(i)] += 1; });
    for (int h : hits) ASSERT_EQ(h, 1);
  }
  set_threads(0);
  EXPECT_GE(threads(), 1);
  EXPECT_THROW(set_threads(-1), std::invalid_argument);
  parallel_for(0, [](long) { FAIL(); });
}

TEST(Parallel, RethrowsTheLowestFailingIndex) {
  for (int t : {1, 2}) {
    set_threads(t);
    try {
      parallel_for(100, [](long i) {
        if (i == 17 || i == 60) throw std::runtime_error("piece " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "piece 17");
    }
  }
  set_threads(0);
}

}  // namespace
}  // namespace apibrm
