// Threads for the work that splits into independent pieces: evaluation episodes, rollouts, grid
// points. The rule that keeps every output independent of the thread count: piece i writes only to
// its own slot i (its own random stream included), and the caller reduces the slots in index order
// afterwards, so a sum is added up in the same order whatever the number of threads.
//   set_threads(N)  the --threads flag: N ≥ 1 threads, or 0 for every core (the default)
//   threads()       the number parallel_for uses
//   threads_setting() the N of the last set_threads (0: every core)
//   parallel_for    runs body(i) for i in [0, n), in any order, on threads() threads; an exception
//                   thrown by a piece is rethrown (the one of the lowest index) after all have run
//   requires: set_threads: 0 ≤ n ≤ limits::kMaxThreads (the callers check it and name the flag);
//             body safe to run concurrently for distinct i, touching only slot i's state.
//   ensures:  parallel_for returns after body(i) ran exactly once for every i in [0, n) (n ≤ 0:
//             none); threads() ≥ 1.
#pragma once

#include <functional>

namespace apibrm {

void set_threads(int n);
int threads();
int threads_setting();
void parallel_for(long n, const std::function<void(long)>& body);

}  // namespace apibrm
