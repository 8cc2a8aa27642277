// A solver's Q̂ over the points that carry weight (solver_q_function.h).
#include "core/rl/solver_q_function.h"

#include <vector>

namespace apibrm {

std::shared_ptr<const KernelQFunction> kernel_q_of(const svr::OnlineSvr& solver, const BellmanSampleStore& store,
                                                   const StateActionMap& map) {
  Matrix own;
  Vector alpha;
  const bool has_own = solver.expansion(own, alpha);
  if (!has_own) alpha = store.point_weights(solver.ids(), solver.betas());
  const Matrix& from = has_own ? own : store.points();
  std::vector<Index> keep;
  for (Index u = 0; u < alpha.size(); ++u)
    if (alpha(u) != 0.0) keep.push_back(u);
  Matrix points(static_cast<Index>(keep.size()), map.dim());
  Vector weights(static_cast<Index>(keep.size()));
  for (size_t k = 0; k < keep.size(); ++k) {
    points.row(static_cast<Index>(k)) = from.row(keep[k]);
    weights(static_cast<Index>(k)) = alpha(keep[k]);
  }
  return std::make_shared<KernelQFunction>(map, store.base(), std::move(points), std::move(weights), solver.bias());
}

}  // namespace apibrm
