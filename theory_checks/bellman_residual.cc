#include "theory_checks/bellman_residual.h"

#include <cmath>
#include <stdexcept>

namespace apibrm::theory {

ResidualNorms bellman_residual(const TabularMdp& mdp, const Matrix& q, const TabularPolicy& pi, const Matrix& nu) {
  const Matrix br = q - mdp.bellman(q, pi);
  Matrix w = nu.size() == 0 ? Matrix::Constant(q.rows(), q.cols(), 1.0 / static_cast<double>(q.size())) : nu;
  if (w.rows() != q.rows() || w.cols() != q.cols()) throw std::invalid_argument("bellman_residual: nu must be N x |A|");
  w /= w.sum();
  ResidualNorms out;
  out.sup = br.cwiseAbs().maxCoeff();
  out.l1 = (w.array() * br.array().abs()).sum();
  out.l2 = std::sqrt((w.array() * br.array().square()).sum());
  return out;
}

}  // namespace apibrm::theory
