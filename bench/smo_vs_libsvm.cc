// Batch SMO against LIBSVM's svm_train on the same Bellman kernel (precomputed, -t 4), in one
// process, at the same tolerance (-e 1e-3), C = 1, ε = 0.01, shrinking on, 100 MB cache.
// Data sets: chain walk (8 states, 50-step random episodes, one SVR sample per transition so that
// LIBSVM can solve the same problem: no merging, all c_t = 1 − γ, all C_t = C) and random
// continuous transitions (2-D states, 3 actions, s' = s + 0.1 a + noise). n = 2000 and 5000.
// Prints Google Benchmark's table, then a table of time ratios ours / LIBSVM. Building LIBSVM's
// svm_node rows (n² nodes) is outside the timed region; the objective of each solution is evaluated
// in double precision on the same kernel.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/kernels/bellman_kernel.h"
#include "core/rl/q_function.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"
#include "bench/ratio_reporter.h"
#include "bench/threads_flag.h"
#include "tests/support/libsvm_peer.h"

namespace {

using namespace apibrm;

struct Data {
  Matrix k;
  Vector r;
};

// Bellman expansion with one sample per transition and a uniform next-state policy (|A| terms).
Data chain_walk(int n, unsigned seed) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  Rng rng(seed);
  BellmanExpansionBuilder b(map.dim());
  Vector r(n);
  State s = cw.initial_state(rng);
  std::uniform_int_distribution<int> pick(0, 1);
  for (int t = 0; t < n; ++t) {
    if (t % 50 == 0) s = cw.initial_state(rng);
    const Action a = pick(rng);
    const StepResult st = cw.step(s, a, rng);
    b.add_sample({{b.point(map(s, a)), 1.0}, {b.point(map(st.next_state, 0)), -0.45}, {b.point(map(st.next_state, 1)), -0.45}});
    r(t) = st.reward;
    s = st.next_state;
  }
  const BellmanKernel k(StateActionRbf::isotropic(map.dim(), 1.0), std::move(b).build());
  return {k.to_dense(), r};
}

Data random_transitions(int n, unsigned seed) {
  Rng rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 2);
  BellmanExpansionBuilder b(3);
  Vector r(n);
  for (int t = 0; t < n; ++t) {
    const double x = normal(rng), y = normal(rng);
    const int a = pick(rng);
    const double x2 = x + 0.1 * (a - 1) + 0.05 * normal(rng), y2 = y + 0.05 * normal(rng);
    Vector z(3), z2(3);
    z << x, y, a + 1.0;
    std::vector<std::pair<Index, double>> terms{{b.point(z), 1.0}};
    for (int a2 = 0; a2 < 3; ++a2) {
      z2 << x2, y2, a2 + 1.0;
      terms.emplace_back(b.point(z2), -0.9 / 3.0);
    }
    b.add_sample(terms);
    r(t) = -x * x - y * y + 0.1 * normal(rng);
  }
  const BellmanKernel k(StateActionRbf(Vector::Constant(3, 1.0)), std::move(b).build());
  return {k.to_dense(), r};
}

const Data& data(int which, int n) {
  static std::map<std::pair<int, int>, Data> cache;
  auto it = cache.find({which, n});
  if (it == cache.end()) it = cache.emplace(std::make_pair(which, n), which == 0 ? chain_walk(n, 1) : random_transitions(n, 1)).first;
  return it->second;
}

constexpr double kC = 1.0, kEps = 0.01, kTol = 1e-3;

void BM_Ours(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const DenseKernelMatrix k(d.k);
  svr::SmoSettings o;
  o.tolerance = kTol;
  double obj = 0;
  for (auto _ : state) {
    const svr::Solution s = svr::solve_smo(k, svr::Problem::uniform(d.r, kC, kEps), o);
    obj = s.info.objective;
    state.counters["iter"] = static_cast<double>(s.info.iterations);
    state.counters["nSV"] = static_cast<double>(s.info.n_support());
  }
  state.counters["obj"] = obj;
}

void libsvm(benchmark::State& state, double cache_mb) {
  const Data& d = data(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  testing::LibsvmPeer peer(d.k, d.r, 4);  // svm_node rows built outside the timed loop
  double obj = 0;
  for (auto _ : state) {
    const testing::LibsvmResult l = peer.train(0.0, kC, kEps, kTol, true, cache_mb);
    state.counters["iter"] = static_cast<double>(l.iterations);
    state.counters["nSV"] = static_cast<double>((l.beta.array() != 0.0).count());
    obj = svr::objective(DenseKernelMatrix(d.k), svr::Problem::uniform(d.r, kC, kEps), l.beta);
  }
  state.counters["obj"] = obj;
}

// LIBSVM's default 100 MB cache, and 1 GB (every row of n = 5000 fits; ours reads the stored matrix).
void BM_Libsvm(benchmark::State& state) { libsvm(state, 100.0); }
void BM_LibsvmBigCache(benchmark::State& state) { libsvm(state, 1024.0); }

// range(0): 0 chain walk, 1 random transitions; range(1): n.
BENCHMARK(BM_Ours)->ArgsProduct({{0, 1}, {2000, 5000}})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Libsvm)->ArgsProduct({{0, 1}, {2000, 5000}})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_LibsvmBigCache)->ArgsProduct({{0, 1}, {2000, 5000}})->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The ratio table ours / LIBSVM.
class SmoRatios final : public bench::RatioReporter {
  void finish() override {
    std::printf("\n| data | n | ours (ms) | LIBSVM -m 100 (ms) | ours / LIBSVM | LIBSVM -m 1024 (ms) | ours / LIBSVM -m 1024 |\n|---|---|---|---|---|---|---|\n");
    for (int which : {0, 1})
      for (int n : {2000, 5000}) {
        std::string args("/");
        args.append(std::to_string(which)).append("/").append(std::to_string(n));
        const double ours = time("BM_Ours" + args), theirs = time("BM_Libsvm" + args), big = time("BM_LibsvmBigCache" + args);
        std::printf("| %s | %d | %.1f | %.1f | %.2f | %.1f | %.2f |\n", which == 0 ? "chain walk" : "random", n, ours, theirs,
                    ours / theirs, big, ours / big);
      }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int threads = apibrm::bench::take_threads_flag(argc, argv);
  benchmark::Initialize(&argc, argv);
  std::printf("threads: %d (--threads N; 0: every core)\n", threads);
  SmoRatios reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
