// Test/bench helper: run Debian's LIBSVM (libsvm-dev) ε-SVR on a dense feature matrix (RBF) or on
// a precomputed kernel matrix, and return its dual solution β (in sample order) and b = −rho.
#pragma once

#include <string>

#include "core/types.h"

namespace apibrm::testing {

struct LibsvmResult {
  Vector beta;
  double bias = 0.0;
  long iterations = 0;   // parsed from LIBSVM's "#iter = " line
  double objective = 0;  // parsed from LIBSVM's "obj = " line
};

// kernel_type: 2 (RBF with gamma on x) or 4 (precomputed: x is the n × n kernel matrix).
LibsvmResult run_libsvm(const Matrix& x, const Vector& y, int kernel_type, double gamma, double C, double p,
                        double eps, bool shrinking = true, double cache_mb = 100.0);

}  // namespace apibrm::testing
