#include "core/rl/api_brm.h"

#include <chrono>

#include "core/error.h"
#include "core/kernels/bellman_kernel.h"

namespace apibrm {

NextStatePolicy parse_next_state_policy(const std::string& name) {
  if (name == "greedy") return NextStatePolicy::greedy;
  if (name == "epsilon_greedy") return NextStatePolicy::epsilon_greedy;
  throw ConfigError("api.next_state_policy = \"" + name + "\": must be \"greedy\" or \"epsilon_greedy\"");
}

void ApiBrmOptions::validate() const {
  require(iterations >= 1 && iterations <= 10000, "api.iterations", iterations, "an integer in [1, 10000]");
  require(C > 0.0 && std::isfinite(C), "svr.C", C, "> 0");
  require(epsilon >= 0.0 && std::isfinite(epsilon), "svr.epsilon", epsilon, ">= 0");
  require(next_state_epsilon >= 0.0 && next_state_epsilon <= 1.0, "api.next_state_epsilon", next_state_epsilon,
          "in [0, 1]");
  smo.validate();
}

ApiBrmResult offline_api_brm(const Dataset& data, const StateActionMap& map, const StateActionRbf& kernel,
                             double gamma, const ApiBrmOptions& options,
                             const std::function<void(const PolicyIterationRecord&)>& on_iteration) {
  options.validate();
  if (kernel.dim() != map.dim())
    throw ConfigError("kernel.weights: " + std::to_string(kernel.dim()) + " weights given but z = (phi(s), psi(a)) has " +
                      std::to_string(map.dim()) + " components");
  ApiBrmResult result;
  std::shared_ptr<const QFunction> previous = std::make_shared<ZeroQFunction>(map.num_actions());
  for (int k = 1; k <= options.iterations; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<Policy> next;
    if (options.next_state_policy == NextStatePolicy::greedy)
      next = std::make_unique<GreedyPolicy>(previous, map.num_actions());
    else
      next = std::make_unique<EpsilonGreedyPolicy>(previous, map.num_actions(), options.next_state_epsilon);
    BellmanSamples samples = build_bellman_samples(data, map, *next, gamma, options.formulation);
    const svr::Problem problem = samples.problem(options.C, options.epsilon, options.use_bias);
    BellmanKernel bk(kernel, std::move(samples.expansion));
    // Small problems: store the Gram matrix so that rows are read in place.
    const Index n = bk.size();
    std::unique_ptr<DenseKernelMatrix> dense;
    if (n * n * 8 <= static_cast<Index>(options.smo.cache_bytes)) dense = std::make_unique<DenseKernelMatrix>(bk.to_dense());
    const auto t1 = std::chrono::steady_clock::now();
    const svr::Solution sol = solve_smo(dense ? static_cast<const KernelMatrix&>(*dense) : bk, problem, options.smo);

    PolicyIterationRecord rec;
    rec.iteration = k;
    rec.transitions = static_cast<Index>(data.size());
    rec.samples = n;
    rec.points = bk.expansion().num_points();
    rec.svr = sol.info;
    rec.build_seconds = std::chrono::duration<double>(t1 - t0).count();
    rec.q = std::make_shared<KernelQFunction>(map, kernel, bk.expansion().points,
                                              bk.expansion().point_weights(sol.beta), sol.bias);
    previous = rec.q;
    result.q = rec.q;
    if (on_iteration) on_iteration(rec);
    result.iterations.push_back(std::move(rec));
  }
  return result;
}

}  // namespace apibrm
