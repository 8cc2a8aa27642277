// LIBSVM's text formats (Chang & Lin, LIBSVM README), so that `apibrm svr` is a drop-in for
// `svm-train -s 3` and its models load in `svm-predict`.
//   Data: one sample per line, "<target> <index>:<value> ..." with increasing 1-based indices.
//   Precomputed kernel (-t 4): "<target> 0:<serial> 1:K(x,x_1) ... n:K(x,x_n)".
//   Model: header (svm_type epsilon_svr, kernel_type, gamma, nr_class 2, total_sv, rho), "SV",
//          one line per support vector "<coef> <index>:<value> ..." (precomputed: "<coef> 0:<serial>").
//   requires: a readable path; the data of a -t 4 file square (n columns on n lines).
//   ensures:  read_libsvm returns every line's target and row, or throws InputError naming the
//             path and line (a size beyond core/limits.h included); format_model reads back in
//             svm-predict (17 significant digits).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/types.h"

namespace apibrm::svr {

struct LibsvmData {
  Vector target;
  std::vector<std::vector<std::pair<int, double>>> rows;  // sparse rows, indices as in the file
  int max_index = 0;
};

// Throws InputError("<path>:<line>: <what>") on a malformed line, or "<path>: cannot open" .
LibsvmData read_libsvm(const std::string& path);
// Dense n × max_index matrix of the features (index k goes to column k − 1).
Matrix dense_features(const LibsvmData& data);
// For -t 4: the n × n training kernel, checking "0:<serial>" and n columns on every line.
Matrix precomputed_kernel(const LibsvmData& data, const std::string& path);

struct LibsvmModel {
  std::string kernel_type;  // "linear", "rbf", "precomputed"
  double gamma = 0.0;
  double rho = 0.0;         // = −b
  std::vector<double> coef; // β_t of the support vectors, in sample order
  std::vector<std::vector<std::pair<int, double>>> sv;  // their sparse rows (precomputed: {(0, serial)})
};

std::string format_model(const LibsvmModel& model);

}  // namespace apibrm::svr
