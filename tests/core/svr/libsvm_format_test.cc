// LIBSVM file formats: malformed lines are reported with file and line; a model we write loads in
// LIBSVM (svm_load_model) and its predictions equal ours (RBF and precomputed kernels).
#include <gtest/gtest.h>
#include <libsvm/svm.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <random>

#include "core/error.h"
#include "core/kernels/feature_kernel.h"
#include "core/svr/libsvm_format.h"
#include "core/svr/smo.h"

namespace apibrm {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("apibrm_fmt_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& text) {
  const fs::path p = write_temp("bad.txt", text);
  try {
    svr::read_libsvm(p.string());
  } catch (const InputError& e) {
    fs::remove(p);
    return e.what();
  }
  fs::remove(p);
  return "";
}

TEST(LibsvmFormat, MalformedLinesNameTheLine) {
  EXPECT_NE(error_of("1 1:0.5\n2 1:x\n").find(":2: invalid feature value"), std::string::npos);
  EXPECT_NE(error_of("1 1:0.5\nabc 1:1\n").find(":2: invalid target"), std::string::npos);
  EXPECT_NE(error_of("1 2:0.5 1:0.3\n").find(":1: feature indices must be increasing"), std::string::npos);
  EXPECT_NE(error_of("1 1:0.5\n\n").find(":2: empty line"), std::string::npos);
  EXPECT_NE(error_of("1 0.5\n").find(":1: expected <index>:<value>"), std::string::npos);
  EXPECT_NE(error_of("").find("no samples"), std::string::npos);
  EXPECT_THROW(svr::read_libsvm("/nonexistent/file.txt"), InputError);
}

TEST(LibsvmFormat, PrecomputedKernelIsChecked) {
  const fs::path p = write_temp("pre.txt", "1 0:1 1:1 2:0.5\n2 0:2 1:0.5 2:1\n");
  const svr::LibsvmData d = svr::read_libsvm(p.string());
  const Matrix k = svr::precomputed_kernel(d, p.string());
  EXPECT_EQ(k(0, 1), 0.5);
  fs::remove(p);
  const fs::path q = write_temp("pre_bad.txt", "1 0:1 1:1 2:0.5\n2 0:2 1:0.5\n");
  const svr::LibsvmData e = svr::read_libsvm(q.string());
  EXPECT_THROW(svr::precomputed_kernel(e, q.string()), InputError);
  fs::remove(q);
}

TEST(LibsvmFormat, ModelLoadsInLibsvmAndPredictsTheSame) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 60, dim = 2;
  std::string text;
  for (int i = 0; i < n; ++i) {
    const double a = normal(rng), b = normal(rng);
    text += std::to_string(std::sin(a) + b) + " 1:" + std::to_string(a) + " 2:" + std::to_string(b) + "\n";
  }
  const fs::path data_path = write_temp("train.txt", text);
  const svr::LibsvmData data = svr::read_libsvm(data_path.string());
  const FeatureKernelMatrix k(svr::dense_features(data), FeatureKernelMatrix::Type::rbf, 0.5);
  svr::SmoSettings o;
  o.tolerance = 1e-6;
  const svr::Solution sol = svr::solve_smo(k, svr::Problem::uniform(data.target, 3.0, 0.1), o);
  svr::LibsvmModel m;
  m.kernel_type = "rbf";
  m.gamma = 0.5;
  m.rho = -sol.bias;
  for (int t = 0; t < n; ++t)
    if (sol.beta(t) != 0.0) {
      m.coef.push_back(sol.beta(t));
      m.sv.push_back(data.rows[static_cast<size_t>(t)]);
    }
  const fs::path model_path = write_temp("m.model", svr::format_model(m));
  svm_model* model = svm_load_model(model_path.c_str());
  ASSERT_NE(model, nullptr);
  const Matrix x = svr::dense_features(data);
  for (int i = 0; i < n; ++i) {
    svm_node nodes[dim + 1] = {{1, x(i, 0)}, {2, x(i, 1)}, {-1, 0.0}};
    const double theirs = svm_predict(model, nodes);
    const double ours = k.against(x.row(i).transpose()).dot(sol.beta) + sol.bias;
    EXPECT_NEAR(theirs, ours, 1e-6);  // SV features are written with %.8g, as LIBSVM does
  }
  svm_free_and_destroy_model(&model);
  fs::remove(model_path);
  fs::remove(data_path);
}

}  // namespace
}  // namespace apibrm
