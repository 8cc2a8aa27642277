// The cost of one score (thesis §5.4) with a 5000-point Q̂ on the inverted pendulum, the shipped
// evaluation settings (experiments/configs/inverted_pendulum_online.toml): the reference path (the
// argmax of KernelQFunction::values, Eigen's exponential, one thread), the certified fast path
// (core/rl/certified_greedy.h) on one thread, and on every core. Q̂ is an expansion over the states
// of uniform-policy episodes with the weights of an SVR-like dual (|β| ≤ C = 10, a third zero), so
// near-ties occur where they would. All three give the same score to the bit (checked here); the
// table prints each cost as a ratio of the reference path's.
// usage: bench_evaluation_speed [--benchmark_repetitions=5 ...]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <thread>

#include "bench/ratio_reporter.h"
#include "config/config.h"
#include "config/evaluation_settings.h"
#include "core/domains/registry.h"
#include "core/parallel.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"

namespace apibrm {
namespace {

// The greedy policy of the reference path only.
class ReferenceGreedy final : public Policy {
 public:
  ReferenceGreedy(std::shared_ptr<const QFunction> q, int n) : q_(std::move(q)), n_(n) {}
  int num_actions() const override { return n_; }
  Vector distribution(const State& s) const override {
    Vector p = Vector::Zero(n_);
    p(QFunction::argmax_lowest(q_->values(s))) = 1.0;
    return p;
  }
  Action sample(const State& s, Rng&) const override { return QFunction::argmax_lowest(q_->values(s)); }

 private:
  std::shared_ptr<const QFunction> q_;
  int n_;
};

struct Setup {
  std::unique_ptr<Domain> domain = make_domain("inverted_pendulum", {});
  EvaluationOptions eval;
  std::shared_ptr<const KernelQFunction> q;
  Setup() {
    Config c = Config::defaults();
    c.set("domain.name=\"inverted_pendulum\"");
    eval = continuous_settings(c, *domain).eval;
    const StateActionMap map(*domain);
    Rng rng(1);
    std::normal_distribution<double> g(0.0, 3.0);
    std::uniform_int_distribution<int> act(0, 2);
    const int m = 5000;
    Matrix pts(m, map.dim());
    Vector alpha(m);
    State s = domain->initial_state(rng);
    for (int u = 0; u < m; ++u) {
      const Action a = act(rng);
      pts.row(u) = map(s, a).transpose();
      alpha(u) = u % 3 == 0 ? 0.0 : std::max(-10.0, std::min(10.0, g(rng)));
      const StepResult r = domain->step(s, a, rng);
      s = r.terminal ? domain->initial_state(rng) : r.next_state;
    }
    q = std::make_shared<const KernelQFunction>(map, StateActionRbf::isotropic(map.dim(), 0.5), pts, alpha, -0.1);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

double score(bool reference, int threads) {
  const Setup& s = setup();
  set_threads(threads);
  const GreedyPolicy fast(s.q, 3);
  const ReferenceGreedy ref(s.q, 3);
  return evaluate_policy(*s.domain, reference ? static_cast<const Policy&>(ref) : fast, s.eval, {1, 0}).score;
}

void BM_score(benchmark::State& state) {
  const bool reference = state.range(0) == 0;
  const int threads = static_cast<int>(state.range(1));
  double v = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(v = score(reference, threads));
  state.counters["score"] = v;
}
BENCHMARK(BM_score)->Args({0, 1})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kSecond)->Iterations(1);

class Table final : public bench::RatioReporter {
  void finish() override {
    const double ref = time("BM_score/0/1");
    std::printf("\nscore over the pendulum grid, 5000-point Q-hat (%d cores):\n", std::thread::hardware_concurrency() > 0 ? static_cast<int>(std::thread::hardware_concurrency()) : 1);
    std::printf("  reference path, 1 thread   %.2f s  1\n", ref);
    std::printf("  certified, 1 thread        %.2f s  %.3f of the reference\n", time("BM_score/1/1"), time("BM_score/1/1") / ref);
    std::printf("  certified, every core      %.2f s  %.3f of the reference\n", time("BM_score/1/0"), time("BM_score/1/0") / ref);
    const bool same = counter("BM_score/0/1", "score") == counter("BM_score/1/1", "score") &&
                      counter("BM_score/0/1", "score") == counter("BM_score/1/0", "score");
    std::printf("  scores identical: %s\n", same ? "yes" : "NO");
  }
};

}  // namespace
}  // namespace apibrm

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  apibrm::Table table;
  benchmark::RunSpecifiedBenchmarks(&table);
  return 0;
}
