// The exact incremental SVR against re-solving from scratch, in one process:
// amortised time of one add at size n (the sample is then removed, untimed, so n stays fixed)
// against a retrain on n + 1 samples with our batch SMO and with LIBSVM's svm_train.
// Problem: plain ε-SVR (the incremental solver is generic over its kernel store, and LIBSVM can
// then use its own RBF kernel, -t 2): 5-D Gaussian inputs, y = sin(x₁) + ½x₂ − 0.3x₃x₄ + noise,
// RBF γ = 0.5, C = 1, ε = 0.1, retrain tolerance 1e-3 (LIBSVM's default). The incremental
// solver is warm-started from a batch solution at tolerance 1e-9 (outside the timing).
// Counters: nSV, |S| (margin support vectors), the solver's own memory (MB) and peak RSS (MB).
// Ends with a table of ratios.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

#include "core/kernels/feature_kernel.h"
#include "core/kernels/sample_stores.h"
#include "core/svr/incremental.h"
#include "core/svr/smo.h"
#include "bench/ratio_reporter.h"
#include "bench/threads_flag.h"
#include "tests/support/libsvm_peer.h"

namespace {

using namespace apibrm;

constexpr double kGamma = 0.5, kC = 1.0;
// range(1) picks the tube: 0 → ε = 0.1 (dense: |S|/n ≈ 10-40 %), 1 → ε = 0.3 (sparse, the thesis'
// regime where support vectors stay below 5-10 % of the samples).
double eps_of(long code) { return code == 0 ? 0.1 : 0.3; }

struct Data {
  Matrix x;
  Vector y;
};

Data make_data(int n, unsigned seed) {
  Rng rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Data d{Matrix(n, 5), Vector(n)};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 5; ++j) d.x(i, j) = normal(rng);
    d.y(i) = std::sin(d.x(i, 0)) + 0.5 * d.x(i, 1) - 0.3 * d.x(i, 2) * d.x(i, 3) + 0.1 * normal(rng);
  }
  return d;
}

double peak_rss_mb() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

// A warm-started incremental solver of size n, built once per n.
struct Warm {
  Data data, extra;
  std::unique_ptr<PointSampleStore> store;
  std::unique_ptr<svr::IncrementalSvr> svr;
};

Warm& warm(int n, double kEps) {
  static std::map<std::pair<int, double>, std::unique_ptr<Warm>> cache;
  auto& w = cache[{n, kEps}];
  if (w) return *w;
  w = std::make_unique<Warm>();
  w->data = make_data(n, 1);
  w->extra = make_data(1000, 2);
  const FeatureKernelMatrix k(w->data.x, FeatureKernelMatrix::Type::rbf, kGamma);
  svr::SmoSettings so;
  so.tolerance = 1e-9;
  so.cache_bytes = 1u << 30;
  const svr::Problem p = svr::Problem::uniform(w->data.y, kC, kEps);
  const svr::Solution batch = svr::solve_smo(k, p, so);
  w->store = std::make_unique<PointSampleStore>(kGamma);
  std::vector<svr::SampleId> ids;
  for (int i = 0; i < n; ++i) ids.push_back(w->store->insert(w->data.x.row(i).transpose()));
  svr::ProblemSettings io;
  io.epsilon = kEps;
  w->svr = std::make_unique<svr::IncrementalSvr>(*w->store, io);
  w->svr->load(ids, p.target, p.bias_coef, p.box, batch.beta, batch.bias);
  return *w;
}

void BM_IncrementalAdd(benchmark::State& state) {
  const double kEps = eps_of(state.range(1));
  Warm& w = warm(static_cast<int>(state.range(0)), kEps);
  int next = 0;
  const long steps0 = w.svr->steps(), ops0 = w.svr->operations();
  for (auto _ : state) {
    const int i = next++ % static_cast<int>(w.extra.y.size());
    const svr::SampleId id = w.store->insert(w.extra.x.row(i).transpose());
    const auto t0 = std::chrono::steady_clock::now();
    w.svr->add(id, w.extra.y(i), 1.0, kC);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    w.svr->remove(id);
    w.store->erase(id);
  }
  const svr::Info info = w.svr->info();
  state.counters["nSV"] = static_cast<double>(info.n_support());
  state.counters["S"] = static_cast<double>(info.n_margin);
  state.counters["solver_MB"] = static_cast<double>(w.svr->memory_bytes()) / (1 << 20);
  state.counters["peak_RSS_MB"] = peak_rss_mb();
  state.counters["kkt"] = info.kkt_violation;
  state.counters["steps_per_op"] = static_cast<double>(w.svr->steps() - steps0) / static_cast<double>(std::max(1L, w.svr->operations() - ops0));
}

Data plus_one(const Data& d, const Data& extra) {
  Data out{Matrix(d.x.rows() + 1, d.x.cols()), Vector(d.y.size() + 1)};
  out.x << d.x, extra.x.row(0);
  out.y << d.y, extra.y(0);
  return out;
}

void BM_BatchRetrain(benchmark::State& state) {
  const double kEps = eps_of(state.range(1));
  Warm& w = warm(static_cast<int>(state.range(0)), kEps);
  const Data d = plus_one(w.data, w.extra);
  const FeatureKernelMatrix k(d.x, FeatureKernelMatrix::Type::rbf, kGamma);
  for (auto _ : state) {
    const svr::Solution s = svr::solve_smo(k, svr::Problem::uniform(d.y, kC, kEps));
    state.counters["nSV"] = static_cast<double>(s.info.n_support());
  }
}

void BM_LibsvmRetrain(benchmark::State& state) {
  const double kEps = eps_of(state.range(1));
  Warm& w = warm(static_cast<int>(state.range(0)), kEps);
  const Data d = plus_one(w.data, w.extra);
  testing::LibsvmPeer peer(d.x, d.y, 2);
  for (auto _ : state) {
    const testing::LibsvmResult l = peer.train(kGamma, kC, kEps, 1e-3);
    state.counters["nSV"] = static_cast<double>((l.beta.array() != 0.0).count());
  }
}

BENCHMARK(BM_IncrementalAdd)->ArgsProduct({{1000, 5000, 10000, 20000}, {0, 1}})->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_BatchRetrain)->ArgsProduct({{1000, 5000, 10000, 20000}, {0, 1}})->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_LibsvmRetrain)->ArgsProduct({{1000, 5000, 10000, 20000}, {0, 1}})->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The ratio table: one add against a retrain, ours and LIBSVM.
class IncrementalRatios final : public bench::RatioReporter {
  void finish() override {
    std::printf("\n| ε | n | nSV | S | add (ms) | our retrain (ms) | LIBSVM retrain (ms) | add / LIBSVM | add / our retrain | solver MB |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n");
    for (int e : {0, 1})
      for (int n : {1000, 5000, 10000, 20000}) {
        std::string a("/");
        a.append(std::to_string(n)).append("/").append(std::to_string(e));
        const std::string add = std::string("BM_IncrementalAdd").append(a);
        const double t_add = time(add), t_ours = time(std::string("BM_BatchRetrain").append(a)),
                     t_lib = time(std::string("BM_LibsvmRetrain").append(a));
        std::printf("| %.1f | %d | %.0f | %.0f | %.3f | %.1f | %.1f | 1/%.0f | 1/%.0f | %.1f |\n", eps_of(e), n,
                    counter(add, "nSV"), counter(add, "S"), t_add, t_ours, t_lib, t_lib / t_add, t_ours / t_add,
                    counter(add, "solver_MB"));
      }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int threads = apibrm::bench::take_threads_flag(argc, argv);
  benchmark::Initialize(&argc, argv);
  std::printf("threads: %d (--threads N; 0: every core)\n", threads);
  IncrementalRatios reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::printf("peak RSS of the whole run: %.0f MB\n", peak_rss_mb());
  return 0;
}
