// An independent check of a solution of the dual (3.52) against the KKT conditions (3.56)-(3.64).
// It recomputes f = K̃β from the kernel and returns, in units of b (residual divided by c_t):
//   the largest violation of (3.64) with the given b, the largest violation with the best b for β
//   (the max-violating-pair gap, LIBSVM's stopping quantity), and the constraint violations.
//   requires: beta of p.size() entries, the kernel of the same size; c_t ≠ 0, C_t > 0.
//   ensures:  every report field ≥ 0 (objective aside); margin has p.size() entries; a solution
//             at the optimum has dual_gap, equality and box 0 to rounding.
#pragma once

#include <limits>
#include <vector>

#include "core/kernels/kernel_matrix.h"
#include "core/svr/problem.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

struct KktReport {
  double max_violation = 0.0;  // with the given b
  double dual_gap = 0.0;       // m(β) − M(β) ≥ 0 is the violation for the best b (0 when optimal)
  double equality = 0.0;       // |Σ c_t β_t| (0 without bias)
  double box = 0.0;            // max_t (|β_t| − C_t)_+
  double objective = 0.0;
};

// The max-violating-pair gap m(β) − M(β) of (3.64), in units of b, gathered one sample at a time:
// sample t with target r_t, (K̃β)_t = f_t, bias coefficient c_t, box C_t and multiplier β_t.
// gap() is 0 at an optimum and the violation for the best b otherwise (check_kkt's dual_gap, the
// incremental solver's Info::dual_gap).
class PairGap {
 public:
  void add(double r, double f, double c, double C, double beta, double epsilon);
  double gap() const { return m_up_ > m_low_ ? m_up_ - m_low_ : 0.0; }

 private:
  double m_up_ = -std::numeric_limits<double>::infinity();  // max over I_up of the b a variable asks for
  double m_low_ = std::numeric_limits<double>::infinity();  // min over I_low
};

// Margin function h_t = (K̃β)_t + c_t b − r_t (thesis eq. 3.62).
Vector margin(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta, double b);
double objective(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta);
// Classification into E / S / R with a relative tolerance on the bounds.
std::vector<SvSet> classify(const Problem& p, const Eigen::Ref<const Vector>& beta, double rel_tol = 1e-12);
KktReport check_kkt(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta, double b);

}  // namespace apibrm::svr
