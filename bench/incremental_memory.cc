// Memory of the exact incremental SVR at scale (our target: n = 50 000 with |S| ≈ 2 500 in
// 4 GB). Builds n samples (5-D RBF ε-SVR, ε = 0.3: the sparse regime), solves them in batch at
// tolerance 1e-9 (ε = 0.1 gives |S| ≈ 3 000 at n = 50 000), warm-starts the incremental solver, releases the batch solver's cache, then
// times `adds` further exact additions. Prints |S|, the solver's own bytes and the peak RSS.
// usage: bench_incremental_memory [n = 50000] [adds = 20] [epsilon = 0.1] [--threads N]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/kernels/feature_kernel.h"
#include "core/kernels/sample_stores.h"
#include "core/svr/incremental.h"
#include "core/svr/smo.h"
#include "bench/threads_flag.h"

int main(int argc, char** argv) {
  using namespace apibrm;
  const int threads = bench::take_threads_flag(argc, argv);
  std::printf("threads: %d (--threads N; 0: every core)\n", threads);
  const int n = argc > 1 ? std::atoi(argv[1]) : 50000;
  const int adds = argc > 2 ? std::atoi(argv[2]) : 20;
  const double eps = argc > 3 ? std::atof(argv[3]) : 0.1;
  const double gamma = 0.5, C = 1.0;
  Rng rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  Matrix x(n + adds, 5);
  Vector y(n + adds);
  for (int i = 0; i < n + adds; ++i) {
    for (int j = 0; j < 5; ++j) x(i, j) = normal(rng);
    y(i) = std::sin(x(i, 0)) + 0.5 * x(i, 1) - 0.3 * x(i, 2) * x(i, 3) + 0.1 * normal(rng);
  }
  const auto t0 = std::chrono::steady_clock::now();
  PointSampleStore store(gamma);
  std::vector<svr::SampleId> ids;
  for (int i = 0; i < n; ++i) ids.push_back(store.insert(x.row(i).transpose()));
  svr::ProblemSettings io;
  io.epsilon = eps;
  svr::IncrementalSvr inc(store, io);
  {
    const FeatureKernelMatrix k(x.topRows(n), FeatureKernelMatrix::Type::rbf, gamma);
    svr::SmoSettings so;
    so.tolerance = 1e-9;
    so.cache_bytes = std::size_t(1) << 30;
    const svr::Problem p = svr::Problem::uniform(y.head(n), C, eps);
    const svr::Solution batch = svr::solve_smo(k, p, so);
    std::printf("epsilon %.2f; batch: %ld iterations, %.1f s, nSV %ld\n", eps, batch.info.iterations, batch.info.solve_seconds,
                static_cast<long>(batch.info.n_support()));
    inc.load(ids, p.target, p.bias_coef, p.box, batch.beta, batch.bias);
  }
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  for (int i = n; i < n + adds; ++i) inc.add(store.insert(x.row(i).transpose()), y(i), 1.0, C);
  const double per_add = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() / adds;
  const svr::Info info = inc.info();
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("n = %d: |S| = %ld, |E| = %ld, KKT violation %.2g, status %s\n", static_cast<int>(inc.size()),
              static_cast<long>(info.n_margin), static_cast<long>(info.n_error), info.kkt_violation,
              svr::to_string(info.status).c_str());
  std::printf("incremental solver memory %.0f MB; peak RSS of the process %.0f MB (batch cache of 1 GB included)\n",
              static_cast<double>(inc.memory_bytes()) / (1 << 20), static_cast<double>(ru.ru_maxrss) / 1024.0);
  std::printf("set-up (batch + load) %.1f s; mean time per exact add %.1f ms over %d adds\n", setup, per_add * 1e3, adds);
  return 0;
}
