// Test/bench helper: run Debian's LIBSVM (libsvm-dev) ε-SVR on a dense feature matrix (RBF) or on
// a precomputed kernel matrix, and return its dual solution β (in sample order) and b = −rho.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace apibrm::testing {

// Layout-identical to LIBSVM's svm_node (int index; double value), so svm.h stays out of this header.
struct svm_node_copy {
  int index;
  double value;
};

struct LibsvmResult {
  Vector beta;
  double bias = 0.0;
  long iterations = 0;   // parsed from LIBSVM's "#iter = " line
  double objective = 0;  // parsed from LIBSVM's "obj = " line
};

// The LIBSVM problem (svm_node rows) built once, so that train() times svm_train alone.
class LibsvmPeer {
 public:
  // kernel_type: 2 (RBF on the rows of x) or 4 (precomputed: x is the n × n kernel matrix).
  LibsvmPeer(const Matrix& x, const Vector& y, int kernel_type);
  LibsvmResult train(double gamma, double C, double p, double eps, bool shrinking = true, double cache_mb = 100.0);

 private:
  int kernel_type_;
  std::vector<std::vector<svm_node_copy>> rows_;
  std::vector<void*> ptrs_;
  std::vector<double> targets_;
};

// kernel_type: 2 (RBF with gamma on x) or 4 (precomputed: x is the n × n kernel matrix).
LibsvmResult run_libsvm(const Matrix& x, const Vector& y, int kernel_type, double gamma, double C, double p,
                        double eps, bool shrinking = true, double cache_mb = 100.0);

}  // namespace apibrm::testing
