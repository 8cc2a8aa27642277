#include "tests/support/libsvm_peer.h"

#include <libsvm/svm.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace apibrm::testing {

namespace {
std::string g_log;
void capture(const char* s) { g_log += s; }

double parse_after(const std::string& log, const std::string& key) {
  const auto pos = log.rfind(key);
  if (pos == std::string::npos) return 0.0;
  return std::strtod(log.c_str() + pos + key.size(), nullptr);
}
}  // namespace

static_assert(sizeof(svm_node_copy) == sizeof(svm_node), "svm_node layout");

LibsvmPeer::LibsvmPeer(const Matrix& x, const Vector& y, int kernel_type)
    : kernel_type_(kernel_type), targets_(y.data(), y.data() + y.size()) {
  const int n = static_cast<int>(y.size());
  const int d = static_cast<int>(x.cols());
  rows_.resize(static_cast<size_t>(n));
  ptrs_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& r = rows_[static_cast<size_t>(i)];
    if (kernel_type == PRECOMPUTED) {
      r.push_back({0, static_cast<double>(i + 1)});
      for (int j = 0; j < n; ++j) r.push_back({j + 1, x(i, j)});
    } else {
      for (int j = 0; j < d; ++j) r.push_back({j + 1, x(i, j)});
    }
    r.push_back({-1, 0.0});
    ptrs_[static_cast<size_t>(i)] = r.data();
  }
}

LibsvmResult LibsvmPeer::train(double gamma, double C, double p, double eps, bool shrinking, double cache_mb) {
  const int n = static_cast<int>(targets_.size());
  svm_problem prob{};
  prob.l = n;
  prob.y = targets_.data();
  prob.x = reinterpret_cast<svm_node**>(ptrs_.data());
  svm_parameter param{};
  param.svm_type = EPSILON_SVR;
  param.kernel_type = kernel_type_;
  param.gamma = gamma;
  param.C = C;
  param.p = p;
  param.eps = eps;
  param.cache_size = cache_mb;
  param.shrinking = shrinking ? 1 : 0;
  param.probability = 0;
  if (const char* err = svm_check_parameter(&prob, &param)) throw std::runtime_error(err);
  g_log.clear();
  svm_set_print_string_function(&capture);
  svm_model* model = svm_train(&prob, &param);
  LibsvmResult out;
  out.beta = Vector::Zero(n);
  const int nsv = svm_get_nr_sv(model);
  std::vector<int> idx(static_cast<size_t>(nsv));
  svm_get_sv_indices(model, idx.data());
  for (int s = 0; s < nsv; ++s) out.beta(idx[static_cast<size_t>(s)] - 1) = model->sv_coef[0][s];
  out.bias = -model->rho[0];
  out.iterations = static_cast<long>(parse_after(g_log, "#iter = "));
  out.objective = parse_after(g_log, "obj = ");
  svm_free_and_destroy_model(&model);
  return out;
}

LibsvmResult run_libsvm(const Matrix& x, const Vector& y, int kernel_type, double gamma, double C, double p,
                        double eps, bool shrinking, double cache_mb) {
  LibsvmPeer peer(x, y, kernel_type);
  return peer.train(gamma, C, p, eps, shrinking, cache_mb);
}

}  // namespace apibrm::testing
