// The cost of one score (thesis §5.4) with a saved Q̂ (a run's model.json), on the evaluation grid
// of the model's own config: the reference path (the argmax of KernelQFunction::values, Eigen's
// exponential, one thread), the certified fast path (core/rl/certified_greedy.h) on one thread,
// and on --threads N threads (default: every core). All three must give the same score to the bit (checked and printed); the
// table prints each cost as a ratio of the reference path's.
// The model of docs/REFERENCE.md's table (7308 points, 4840 support vectors): the shipped pendulum
// run under the K1 reading, written by
//   apibrm run experiments/configs/inverted_pendulum_online.toml --set svr.bias_coefficient=absorbing
//              --set evaluation.every=0 --out /tmp/pendulum-k1
//   bench_evaluation_speed /tmp/pendulum-k1/model.json [--benchmark_repetitions=5]
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "bench/ratio_reporter.h"
#include "bench/threads_flag.h"
#include "config/evaluation_settings.h"
#include "core/parallel.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "experiments/model_file.h"

namespace apibrm {
namespace {

// The greedy policy of the reference path only.
class ReferenceGreedy final : public Policy {
 public:
  ReferenceGreedy(std::shared_ptr<const QFunction> q, int n) : q_(std::move(q)), n_(n) {}
  int num_actions() const override { return n_; }
  Vector distribution(const State& s) const override {
    Vector p = Vector::Zero(n_);
    p(sample(s)) = 1.0;
    return p;
  }
  Action sample(const State& s, Rng&) const override { return sample(s); }

 private:
  Action sample(const State& s) const { return QFunction::argmax_lowest(q_->values(s)); }
  std::shared_ptr<const QFunction> q_;
  int n_;
};

experiments::SavedModel* g_model = nullptr;
int g_threads = 1;  // --threads N: the threaded run's count

EvaluationResult score(bool reference, int threads) {
  const experiments::SavedModel& m = *g_model;
  const Domain& domain = *m.setup.domain;
  set_threads(threads == 0 ? g_threads : threads);
  const EvaluationOptions eval = continuous_settings(m.config, domain).eval;
  const GreedyPolicy fast(m.q, domain.num_actions());
  const ReferenceGreedy ref(m.q, domain.num_actions());
  return evaluate_policy(domain, reference ? static_cast<const Policy&>(ref) : fast, eval,
                         {static_cast<std::uint64_t>(m.seed), m.evaluation_point});
}

void BM_score(benchmark::State& state) {
  EvaluationResult r;
  for (auto _ : state) r = score(state.range(0) == 0, static_cast<int>(state.range(1)));
  state.counters["score"] = r.score;
  state.counters["steps"] = r.mean_steps;
}
BENCHMARK(BM_score)->Args({0, 1})->Args({1, 1})->Args({1, 0})->Unit(benchmark::kSecond)->Iterations(1)->Name("score");

class Table final : public bench::RatioReporter {
  void finish() override {
    const double ref = time("score/0/1/iterations:1");
    std::printf("\nscore of a %ld-point Q-hat, %ld-step episodes on average (%u cores):\n",
                static_cast<long>(g_model->q->num_points()), static_cast<long>(counter("score/0/1/iterations:1", "steps")),
                std::thread::hardware_concurrency());
    std::printf("  reference path, 1 thread   %7.2f s  1\n", ref);
    for (const char* name : {"score/1/1/iterations:1", "score/1/0/iterations:1"}) {
      const std::string label = std::string(name) == "score/1/1/iterations:1" ? "1 thread" : std::to_string(g_threads) + " threads";
      std::printf("  certified, %-15s %7.2f s  %.3f of the reference\n", label.c_str(), time(name), time(name) / ref);
    }
    const double s = counter("score/0/1/iterations:1", "score");
    const bool same = s == counter("score/1/1/iterations:1", "score") && s == counter("score/1/0/iterations:1", "score");
    std::printf("  scores identical: %s (%.17g)\n", same ? "yes" : "NO", s);
  }
};

}  // namespace
}  // namespace apibrm

int main(int argc, char** argv) {
  apibrm::g_threads = apibrm::bench::take_threads_flag(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_evaluation_speed MODEL.json [--threads N] [benchmark flags]\n");
    return 2;
  }
  apibrm::experiments::SavedModel model = apibrm::experiments::read_model(argv[1]);
  apibrm::g_model = &model;
  apibrm::Table table;
  benchmark::RunSpecifiedBenchmarks(&table);
  return 0;
}
