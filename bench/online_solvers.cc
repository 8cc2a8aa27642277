// The policy-evaluation solvers on one stream of Bellman samples, as online API-BRMε feeds them:
// bicycle balancing transitions (random heading ψ₀, episodes of 100 steps) under a uniformly random
// behaviour, each next state paired with a uniformly random next action (frozen at arrival, as
// the learner's next-state policy is), C = 10, ε = 0.01, σ = 1.5 on the state-action point, the
// default bias form c_t = 1 − γ(1 − d_t). The solvers kept across samples (exact, tolerance,
// low_rank:M) get the samples in order and settle every 10 (K_P); the batch ones (batch: SMO at
// 10⁻³, primal: finite Newton at Δ − ε = 10⁻³) solve the first n samples from scratch at each size
// n of --sizes. Printed per size n: the seconds to hold the solution at n (cumulative for the kept
// solvers, one solve for the batch ones), its ratio to the batch SMO's at the same n, and for the
// kept solvers the milliseconds per sample over the window ending at n. A solver whose time passes
// --max-seconds stops there ("-" after). Peak memory is the whole process's (run one solver per
// process to read one solver's).
// With --landmarks TOLS it instead counts the landmarks the low-rank solver's rule (pivoted
// Cholesky over the points in batches of 10, no cap) takes on the stream's state-action points at
// each tolerance: how far from low rank the kernel is on this data.
//   bench_online_solvers [--sizes 1000,5000,10000] [--solvers batch,exact,primal,low_rank:200]
//                        [--max-seconds 600] [--seed 1] [--sigma 1.5] [--landmarks 0.1,0.01,0.001]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "core/domains/registry.h"
#include "core/kernels/bellman_kernel.h"
#include "core/kernels/nystrom_basis.h"
#include "core/kernels/sample_stores.h"
#include "core/rl/q_function.h"
#include "core/svr/decomposition.h"
#include "core/svr/incremental.h"
#include "core/svr/low_rank_svr.h"
#include "core/svr/primal_newton.h"
#include "core/svr/smo.h"

namespace {

using namespace apibrm;

struct Sample {
  std::vector<std::pair<Vector, double>> terms;
  double r, c;
};

std::vector<Sample> bicycle_stream(long n, unsigned seed) {
  const auto d = make_domain("bicycle_balance", {{"random_psi", 1.0}});
  const StateActionMap map(*d);
  Rng rng(seed);
  std::uniform_int_distribution<int> action(0, d->num_actions() - 1);
  std::vector<Sample> out;
  const double gamma = d->discount();
  State s = d->initial_state(rng);
  for (long k = 0, in_episode = 0; k < n; ++k) {
    const Action a = action(rng);
    const StepResult st = d->step(s, a, rng);
    Sample smp{{{map(s, a), 1.0}}, st.reward, st.terminal ? 1.0 : 1.0 - gamma};
    if (!st.terminal) smp.terms.emplace_back(map(st.next_state, action(rng)), -gamma);
    out.push_back(std::move(smp));
    if (st.terminal || ++in_episode >= 100) {
      s = d->initial_state(rng);
      in_episode = 0;
    } else {
      s = st.next_state;
    }
  }
  return out;
}

struct Run {
  std::string name;
  std::unique_ptr<BellmanSampleStore> store;
  std::unique_ptr<svr::OnlineSvr> svr;  // null for the batch solvers
  double total_s = 0.0;
  Index n_support = 0;
  svr::Status status = svr::Status::converged;
  bool stopped = false;
};

double g_sigma = 1.5;

Run make_run(const std::string& spec, int dim) {
  svr::ProblemSettings p;
  p.epsilon = 0.01;
  Run r{spec, std::make_unique<BellmanSampleStore>(StateActionRbf::isotropic(dim, g_sigma)), nullptr};
  if (spec == "batch" || spec == "primal") {
    r.store.reset();
  } else if (spec == "exact") {
    r.svr = std::make_unique<svr::IncrementalSvr>(*r.store, p);
  } else if (spec == "tolerance") {
    r.svr = std::make_unique<svr::DecompositionSvr>(*r.store, p);
  } else if (spec.rfind("low_rank:", 0) == 0) {
    svr::LowRankSettings ls;
    ls.rank = std::atol(spec.c_str() + 9);
    r.svr = std::make_unique<svr::LowRankSvr>(*r.store, p, ls);
  } else {
    std::fprintf(stderr, "--solvers: %s: must be batch, exact, tolerance, primal or low_rank:M\n", spec.c_str());
    std::exit(2);
  }
  return r;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == ',') {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

// Feeds samples [from, to) to the run, settling every 10; returns the seconds taken.
double feed(Run& run, const std::vector<Sample>& stream, long from, long to) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = from; k < to; ++k) {
    const Sample& s = stream[static_cast<size_t>(k)];
    run.svr->add(run.store->insert(s.terms), s.r, s.c, 10.0);
    if ((k + 1) % 10 == 0) run.svr->settle();
  }
  run.svr->settle();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The first n samples as one batch problem: their Bellman kernel and targets.
svr::Solution solve_batch(const std::string& name, const std::vector<Sample>& stream, long n) {
  const int dim = static_cast<int>(stream.front().terms.front().first.size());
  BellmanExpansionBuilder builder(dim);
  svr::Problem p;
  p.target.resize(n);
  p.box = Vector::Constant(n, 10.0);
  for (long k = 0; k < n; ++k) {
    const Sample& s = stream[static_cast<size_t>(k)];
    std::vector<std::pair<Index, double>> terms;
    for (const auto& [z, coef] : s.terms) terms.emplace_back(builder.point(z), coef);
    builder.add_sample(terms);
    p.target(k) = s.r;
  }
  const BellmanKernel kernel(StateActionRbf::isotropic(dim, g_sigma), std::move(builder).build());
  p.bias_coef = kernel.expansion().bias_coefficients();
  if (name == "batch") return svr::solve_smo(kernel, p);
  return svr::solve_primal_newton(kernel, p);
}

// Brings the run to the solution at n = to: the kept solvers are fed [from, to), the batch ones
// solve [0, to); returns the seconds taken.
double advance(Run& run, const std::vector<Sample>& stream, long from, long to) {
  if (run.svr) {
    const double s = feed(run, stream, from, to);
    const svr::Info info = run.svr->info();
    run.n_support = info.n_support();
    run.status = info.status;
    return s;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const svr::Solution sol = solve_batch(run.name, stream, to);
  run.n_support = sol.info.n_support();
  run.status = sol.info.status;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void count_landmarks(const std::vector<Sample>& stream, const std::vector<std::string>& tolerances) {
  const Index dim = stream.front().terms.front().first.size();
  Matrix pts(static_cast<Index>(stream.size()), dim);
  for (size_t k = 0; k < stream.size(); ++k) pts.row(static_cast<Index>(k)) = stream[k].terms.front().first.transpose();
  for (const std::string& tol : tolerances) {
    NystromBasis basis(StateActionRbf::isotropic(static_cast<int>(dim), g_sigma), 100000, std::atof(tol.c_str()));
    for (Index from = 0; from < pts.rows(); from += 10) basis.select(pts.middleRows(from, std::min<Index>(10, pts.rows() - from)));
    std::printf("sigma %g, %ld points, tolerance %s: %ld landmarks\n", g_sigma, static_cast<long>(pts.rows()), tol.c_str(),
                static_cast<long>(basis.rank()));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string sizes = "1000,5000,10000", solvers = "batch,exact,primal,low_rank:200";
  std::string landmarks;
  double max_seconds = 600.0;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--sizes")) sizes = argv[i + 1];
    else if (!std::strcmp(argv[i], "--solvers")) solvers = argv[i + 1];
    else if (!std::strcmp(argv[i], "--max-seconds")) max_seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::atol(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--sigma")) g_sigma = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--landmarks")) landmarks = argv[i + 1];
    else {
      std::fprintf(stderr, "%s: unknown option (known: --sizes, --solvers, --max-seconds, --seed, --sigma, --landmarks)\n", argv[i]);
      return 2;
    }
  }
  std::vector<long> ns;
  for (const std::string& s : split(sizes)) ns.push_back(std::atol(s.c_str()));
  const std::vector<Sample> stream = bicycle_stream(ns.back(), seed);
  if (!landmarks.empty()) {
    count_landmarks(stream, split(landmarks));
    return 0;
  }
  std::vector<Run> runs;
  const int dim = static_cast<int>(stream.front().terms.front().first.size());
  for (const std::string& s : split(solvers)) runs.push_back(make_run(s, dim));
  std::printf("| n | solver | s to the solution at n | ratio to batch SMO | ms per sample, window | |S ∪ E| | status |\n"
              "|---|---|---|---|---|---|---|\n");
  long from = 0;
  for (const long to : ns) {
    double batch_s = 0.0;
    for (Run& run : runs) {
      if (run.stopped) {
        std::printf("| %ld | %s | - | - | - | - | stopped after %.0f s |\n", to, run.name.c_str(), run.total_s);
        continue;
      }
      const double s = advance(run, stream, from, to);
      run.total_s = run.svr ? run.total_s + s : s;
      if (run.name == "batch") batch_s = s;
      const std::string window = run.svr ? std::to_string(1e3 * s / static_cast<double>(to - from)).substr(0, 6) : "";
      std::printf("| %ld | %s | %.4g | %s | %s | %ld | %s |\n", to, run.name.c_str(), run.total_s,
                  batch_s > 0 ? std::to_string(run.total_s / batch_s).substr(0, 6).c_str() : "-", window.c_str(),
                  static_cast<long>(run.n_support), svr::to_string(run.status).c_str());
      std::fflush(stdout);
      run.stopped = run.total_s > max_seconds;
    }
    from = to;
  }
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("\npeak resident memory of the process: %.0f MB\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
  return 0;
}
