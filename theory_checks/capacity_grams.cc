#include "theory_checks/capacity_grams.h"

#include <memory>

#include "core/kernels/bellman_kernel.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/policy.h"

namespace apibrm::theory {

namespace {

// The base kernel over the data's state-action points z_t (rows of z).
class PointGram final : public KernelMatrix {
 public:
  PointGram(BaseKernel kernel, Matrix z) : kernel_(std::move(kernel)), z_(std::move(z)) {}
  Index size() const override { return z_.rows(); }
  double diagonal(Index i) const override { return kernel_(z_.row(i).transpose(), z_.row(i).transpose()); }
  void compute_row(Index i, double* out) const override { kernel_.row(z_.row(i).transpose(), z_, Eigen::Map<Vector>(out, z_.rows())); }

 private:
  BaseKernel kernel_;
  Matrix z_;
};

Matrix points_of(const Setup& setup, const Dataset& data) {
  Matrix z(static_cast<Index>(data.size()), setup.map->dim());
  for (Index t = 0; t < z.rows(); ++t)
    z.row(t) = (*setup.map)(data[static_cast<size_t>(t)].state, data[static_cast<size_t>(t)].action).transpose();
  return z;
}

std::unique_ptr<BellmanKernel> bellman_of(const Setup& setup, const Dataset& data) {
  const int na = setup.domain->num_actions();
  const GreedyPolicy pi0(std::make_shared<ZeroQFunction>(na), na);
  BellmanSamples samples = build_bellman_samples(data, *setup.map, pi0, setup.domain->discount(), Formulation::per_transition);
  return std::make_unique<BellmanKernel>(*setup.kernel, std::move(samples.expansion));
}

}  // namespace

CapacityGrams capacity_grams(const Setup& setup, const Dataset& data) {
  const CapacityKernels k = capacity_kernels(setup, data);
  return {k.base->to_dense(), k.bellman->to_dense()};
}

CapacityKernels capacity_kernels(const Setup& setup, const Dataset& data) {
  return {std::make_unique<PointGram>(*setup.kernel, points_of(setup, data)), bellman_of(setup, data)};
}

}  // namespace apibrm::theory
