#include "theory_checks/capacity_grams.h"

#include <memory>

#include "core/kernels/bellman_kernel.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/policy.h"

namespace apibrm::theory {

CapacityGrams capacity_grams(const Setup& setup, const Dataset& data) {
  const Index n = static_cast<Index>(data.size());
  const int na = setup.domain->num_actions();
  CapacityGrams g{Matrix(n, n), Matrix()};
  Matrix z(n, setup.map->dim());
  for (Index t = 0; t < n; ++t)
    z.row(t) = (*setup.map)(data[static_cast<size_t>(t)].state, data[static_cast<size_t>(t)].action).transpose();
  for (Index t = 0; t < n; ++t) setup.kernel->row(z.row(t).transpose(), z, g.base.col(t));  // symmetric: column t = row t
  const GreedyPolicy pi0(std::make_shared<ZeroQFunction>(na), na);
  BellmanSamples samples = build_bellman_samples(data, *setup.map, pi0, setup.domain->discount(), Formulation::per_transition);
  g.bellman = BellmanKernel(*setup.kernel, std::move(samples.expansion)).to_dense();
  return g;
}

}  // namespace apibrm::theory
