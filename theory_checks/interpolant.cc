#include "theory_checks/interpolant.h"

#include <Eigen/Cholesky>

namespace apibrm::theory {

Matrix pair_gram(const Setup& setup, Index num_states, int num_actions) {
  const Index np = num_states * num_actions;
  Matrix K(np, np);
  for (Index s = 0; s < num_states; ++s)
    for (int a = 0; a < num_actions; ++a)
      for (Index t = 0; t < num_states; ++t)
        for (int b = 0; b < num_actions; ++b)
          K(s * num_actions + a, t * num_actions + b) = (*setup.kernel)((*setup.map)(setup.domain->state_of_index(s), a),
                                                                        (*setup.map)(setup.domain->state_of_index(t), b));
  return K;
}

double interpolant_norm2(const Setup& setup, const Matrix& q) {
  const Matrix K = pair_gram(setup, q.rows(), static_cast<int>(q.cols()));
  Vector qv(q.size());
  for (Index s = 0; s < q.rows(); ++s)
    for (Index a = 0; a < q.cols(); ++a) qv(s * q.cols() + a) = q(s, a);
  return qv.dot(K.ldlt().solve(qv));
}

}  // namespace apibrm::theory
