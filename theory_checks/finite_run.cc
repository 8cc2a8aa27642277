#include "theory_checks/finite_run.h"

#include "config/learner_options.h"
#include "core/rl/api_brm.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"
#include "core/error.h"

namespace apibrm::theory {

FiniteRun chain_run(const Config& base, int K, const std::string& solver) {
  Config c = base;
  c.set("api.iterations=" + std::to_string(K));
  c.set("api.solver=\"" + solver + "\"");
  return finite_run(c);
}

FiniteRun finite_run(const Config& c) {
  Setup setup = make_setup(c);
  if (!setup.domain->tabular())
    throw ConfigError("domain.name = \"" + setup.domain->name() + "\": this check needs a finite domain (exact quantities)");
  TabularMdp mdp = *setup.domain->tabular();
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  Dataset data = collect_episodes(*setup.domain, behaviour, static_cast<int>(c.integer("sampling.episodes")),
                                  static_cast<int>(c.integer("sampling.steps")), rng);
  const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), api_options(c, true));
  const Index ns = mdp.num_states();
  const int na = mdp.num_actions();
  FiniteRun run{std::move(setup), std::move(mdp), std::move(data), {}, {}, {}, Vector::Zero(ns * na)};
  Matrix previous = Matrix::Zero(ns, na);
  for (const PolicyIterationRecord& rec : res.iterations) {
    run.pi.push_back(TabularMdp::to_stochastic(TabularMdp::greedy(previous), na));
    previous = tabulate(*rec.q, *run.setup.domain, ns);
    run.q.push_back(previous);
    run.status.push_back(rec.svr.status);
  }
  for (const Transition& t : run.data) run.nu(run.setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
  run.nu /= run.nu.sum();
  return run;
}

}  // namespace apibrm::theory
