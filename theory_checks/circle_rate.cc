#include "theory_checks/circle_rate.h"

#include <algorithm>
#include <cmath>

namespace apibrm::theory {

std::optional<CircleReference> circle_reference(const Setup& setup) {
  const auto* circle = dynamic_cast<const Circle*>(setup.domain.get());
  const StateActionPeriodic* k = setup.kernel->periodic();
  if (circle == nullptr || k == nullptr) return std::nullopt;
  const int na = circle->num_actions();
  Vector pi0 = Vector::Zero(na);
  pi0(0) = 1.0;
  CircleReference r;
  r.truth = std::make_shared<const CircleTruth>(*circle, pi0, Vector::Constant(na, 1.0 / na));
  r.q_pi0 = r.truth->q_pi();
  r.frequencies = std::max<long>(circle->options().reward_terms, 2048);
  int N = 4096;
  while (N <= 2 * r.frequencies) N *= 2;
  r.grid = std::make_shared<const CircleGrid>(*circle, N);
  r.q_star = r.grid->q_star();
  r.rho = circle_initial_weights(*circle, N);
  r.alpha = 1.0 / k->periodic().b();
  r.h_norm2 = rkhs_norm2(r.q_pi0, k->periodic().b());
  return r;
}

CircleMeasure circle_measure(const CircleReference& ref, const Setup& setup, const ApiBrmResult& res) {
  const Vector& nu = ref.truth->behaviour();
  CircleMeasure m;
  const CircleFunction q1 = fourier_of(*res.iterations.front().q, *setup.map, ref.frequencies);
  m.residual = std::sqrt(distance2(q1, ref.truth->bellman_image(q1), nu));
  m.q_error = std::sqrt(distance2(q1, ref.q_pi0, nu));
  const int N = ref.grid->points();
  const Matrix qk = on_grid(fourier_of(*res.q, *setup.map, ref.frequencies), N);
  m.loss = ref.grid->loss(ref.q_star, ref.rho, greedy_on_grid(qk));
  return m;
}

}  // namespace apibrm::theory
