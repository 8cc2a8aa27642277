// The batch SMO at tight tolerances on the hard Bellman problems of offline API-BRMε:
// every policy evaluation of a config (default: the offline pendulum of Lagoudakis & Parr, §5.6)
// solved by core/svr/smo.h (smo: as `apibrm run` solves them; smo_nopolish: without its active-set
// polish; smo_noshrink: without polish or shrinking) and by the reference second-order SMO
// without shrinking (tests/support/reference_smo.h), at each tolerance, under each bias form.
// The policies are the ones the run itself makes: π_{k+1} is greedy in the Q̂_k of the first
// solver at the last tolerance, as `apibrm run` with that solver would make them. Printed per
// seed, bias form, iteration and tolerance: each solver's pair steps, whether it converged, its
// exit gap, its objective minus the reference's, and its seconds.
//   bench_smo_convergence [--config PATH] [--set KEY=VALUE ...] [--seeds 1,2,3] [--bias absorbing,thesis]
//                         [--iterations K] [--tolerances 1e-6,1e-9] [--solvers smo,smo_nopolish,smo_noshrink,reference]
//                         [--max-iterations 10000000] [--polish-after N] [--polish-every N] (SmoSettings)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/kernels/bellman_kernel.h"
#include "core/rl/api_brm.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/q_function.h"
#include "core/svr/smo.h"
#include "core/text.h"
#include "experiments/offline_data.h"
#include "tests/support/reference_smo.h"

namespace {

using namespace apibrm;

struct Args {
  std::string config = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml";
  std::vector<std::string> sets, bias = {"absorbing", "thesis"}, solvers = {"smo", "smo_noshrink", "reference"};
  std::vector<long> seeds = {1, 2, 3};
  std::vector<double> tolerances = {1e-6, 1e-9};
  int iterations = 10;
  long max_iterations = 10000000;
  long polish_after = svr::SmoSettings{}.polish_after, polish_every = svr::SmoSettings{}.polish_every;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t a = 0;
  while (a <= s.size()) {
    const size_t b = std::min(s.find(',', a), s.size());
    out.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    if (i + 1 >= argc) throw ConfigError(f + ": needs a value");
    const std::string v = argv[++i];
    if (f == "--config") a.config = v;
    else if (f == "--set") a.sets.push_back(v);
    else if (f == "--bias") a.bias = split(v);
    else if (f == "--solvers") a.solvers = split(v);
    else if (f == "--iterations") a.iterations = std::stoi(v);
    else if (f == "--max-iterations") a.max_iterations = std::stol(v);
    else if (f == "--polish-after") a.polish_after = std::stol(v);
    else if (f == "--polish-every") a.polish_every = std::stol(v);
    else if (f == "--seeds") { a.seeds.clear(); for (const auto& s : split(v)) a.seeds.push_back(std::stol(s)); }
    else if (f == "--tolerances") { a.tolerances.clear(); for (const auto& s : split(v)) a.tolerances.push_back(std::stod(s)); }
    else throw ConfigError(f + ": unknown flag");
  }
  for (const auto& s : a.solvers)
    if (s != "smo" && s != "smo_nopolish" && s != "smo_noshrink" && s != "reference")
      throw ConfigError("--solvers " + s + ": must be smo, smo_nopolish, smo_noshrink or reference");
  return a;
}

struct Outcome {
  long iterations = 0;
  bool converged = false;
  double gap = 0, objective = 0, seconds = 0;
  Vector beta;
  double bias = 0;
};

Outcome solve(const std::string& solver, const DenseKernelMatrix& k, const svr::Problem& p, double tol, long max_iter,
              long polish_after, long polish_every) {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  if (solver == "reference") {
    const auto r = testing::reference_smo(k.matrix(), p, tol, max_iter);
    o = {r.iterations, r.converged, r.gap, r.objective, 0, r.beta, r.bias};
  } else {
    svr::SmoSettings s;
    s.tolerance = tol;
    s.shrinking = solver != "smo_noshrink";
    s.polish_after = solver == "smo" ? polish_after : 0;
    s.polish_every = polish_every;
    s.max_iterations = max_iter;
    const svr::Solution sol = svr::solve_smo(k, p, s);
    o = {sol.info.iterations, sol.info.status == svr::Status::converged, sol.info.dual_gap, sol.info.objective, 0, sol.beta,
         sol.bias};
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

void run_seed(const Args& a, long seed, const std::string& bias) {
  Config config = Config::from_file(a.config);
  for (const auto& s : a.sets) config.set(s);
  config.set("experiment.seed=" + std::to_string(seed));
  config.set("svr.bias_coefficient=\"" + bias + "\"");
  const Setup setup = make_setup(config);
  const ApiBrmOptions options = api_options(config, false);
  const experiments::OfflineData d = experiments::collect_offline_data(config, *setup.domain, seed);
  std::shared_ptr<const QFunction> previous = std::make_shared<ZeroQFunction>(setup.map->num_actions());
  for (int k = 1; k <= a.iterations; ++k) {
    const auto next = options.evaluation.readings.next_policy(previous, setup.map->num_actions());
    BellmanSamples samples = build_bellman_samples(d.data, *setup.map, *next, setup.domain->discount(),
                                                   options.evaluation.formulation, options.evaluation.readings);
    const svr::Problem p = samples.problem(options.evaluation.C, options.evaluation.problem);
    BellmanKernel bk(*setup.kernel, std::move(samples.expansion));
    const DenseKernelMatrix km(bk.to_dense());  // once per evaluation, shared by every solver and tolerance
    Outcome driver;
    for (double tol : a.tolerances) {
      std::vector<Outcome> out;
      for (const auto& s : a.solvers) out.push_back(solve(s, km, p, tol, a.max_iterations, a.polish_after, a.polish_every));
      const double ref_obj = out.back().objective;
      for (size_t i = 0; i < out.size(); ++i)
        std::printf("%ld,%s,%d,%ld,%g,%s,%ld,%s,%.3g,%.3g,%.2f\n", seed, bias.c_str(), k, p.size(), tol, a.solvers[i].c_str(),
                    out[i].iterations, out[i].converged ? "converged" : "max_iter", out[i].gap, out[i].objective - ref_obj,
                    out[i].seconds);
      std::fflush(stdout);
      driver = out.front();
    }
    previous = std::make_shared<KernelQFunction>(*setup.map, *setup.kernel, bk.expansion().points,
                                                 bk.expansion().point_weights(driver.beta), driver.bias);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    std::printf("seed,bias,iteration,samples,tolerance,solver,pair_steps,status,gap,objective_minus_last,seconds\n");
    for (long seed : a.seeds)
      for (const auto& b : a.bias) run_seed(a, seed, b);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_smo_convergence: %s\n", e.what());
    return 2;
  }
  return 0;
}
