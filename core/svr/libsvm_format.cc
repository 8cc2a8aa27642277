#include "core/svr/libsvm_format.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"

namespace apibrm::svr {

namespace {
[[noreturn]] void bad(const std::string& path, long line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

double parse_double(const std::string& tok, const std::string& path, long line, const char* what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (tok.empty() || end != tok.c_str() + tok.size() || errno == ERANGE || !std::isfinite(v))
    bad(path, line, std::string("invalid ") + what + " '" + tok + "'");
  return v;
}
}  // namespace

LibsvmData read_libsvm(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  LibsvmData data;
  std::vector<double> targets;
  std::string text;
  long line_no = 0;
  while (std::getline(in, text)) {
    if (++line_no > limits::kMaxSamples) bad(path, line_no, "more than 1e8 samples (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream ls(text);
    std::string tok;
    if (!(ls >> tok)) bad(path, line_no, "empty line");
    targets.push_back(parse_double(tok, path, line_no, "target"));
    std::vector<std::pair<int, double>> row;
    int last = -1;
    while (ls >> tok) {
      const auto colon = tok.find(':');
      if (colon == std::string::npos || colon == 0) bad(path, line_no, "expected <index>:<value>, got '" + tok + "'");
      const std::string idx_s = tok.substr(0, colon);
      char* end = nullptr;
      errno = 0;
      const long idx = std::strtol(idx_s.c_str(), &end, 10);
      if (end != idx_s.c_str() + idx_s.size() || errno == ERANGE || idx < 0 || idx > limits::kMaxDimension)
        bad(path, line_no, "invalid feature index '" + idx_s + "' (0 to 1e6, docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
      if (idx <= last) bad(path, line_no, "feature indices must be increasing ('" + tok + "')");
      last = static_cast<int>(idx);
      row.emplace_back(static_cast<int>(idx), parse_double(tok.substr(colon + 1), path, line_no, "feature value"));
      data.max_index = std::max(data.max_index, static_cast<int>(idx));
    }
    data.rows.push_back(std::move(row));
  }
  if (targets.empty()) throw InputError(path + ": no samples (empty file)");
  data.target = Eigen::Map<Vector>(targets.data(), static_cast<Index>(targets.size()));
  return data;
}

Matrix dense_features(const LibsvmData& data) {
  if (static_cast<double>(data.rows.size()) * data.max_index > static_cast<double>(limits::kMaxDenseEntries))
    throw InputError("LIBSVM data: " + std::to_string(data.rows.size()) + " samples of " + std::to_string(data.max_index) +
                     " features exceed 1e9 dense entries (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  Matrix x = Matrix::Zero(static_cast<Index>(data.rows.size()), data.max_index);
  for (size_t i = 0; i < data.rows.size(); ++i)
    for (const auto& [k, v] : data.rows[i])
      if (k >= 1) x(static_cast<Index>(i), k - 1) = v;
  return x;
}

Matrix precomputed_kernel(const LibsvmData& data, const std::string& path) {
  const Index n = static_cast<Index>(data.rows.size());
  for (Index i = 0; i < n; ++i) {  // every line's shape first: the n × n matrix is as large as the file
    const auto& row = data.rows[static_cast<size_t>(i)];
    const long line = static_cast<long>(i) + 1;
    if (row.empty() || row[0].first != 0) bad(path, line, "precomputed kernel needs '0:<serial>' first");
    if (row[0].second != static_cast<double>(i + 1))
      bad(path, line, "precomputed kernel serial must be " + std::to_string(i + 1) + " on this line");
    if (static_cast<Index>(row.size()) != n + 1)
      bad(path, line, "precomputed kernel needs " + std::to_string(n) + " kernel values, got " +
                          std::to_string(row.size() - 1));
  }
  Matrix k(n, n);
  for (Index i = 0; i < n; ++i) {
    const auto& row = data.rows[static_cast<size_t>(i)];
    const long line = static_cast<long>(i) + 1;
    for (Index j = 0; j < n; ++j) {
      if (row[static_cast<size_t>(j + 1)].first != j + 1) bad(path, line, "precomputed kernel columns must be 1..n");
      k(i, j) = row[static_cast<size_t>(j + 1)].second;
    }
  }
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < i; ++j)
      if (std::abs(k(i, j) - k(j, i)) > 1e-12 * std::max({1.0, std::abs(k(i, j)), std::abs(k(j, i))}))
        throw InputError(path + ": precomputed kernel matrix is not symmetric (entries " + std::to_string(i + 1) + "," +
                         std::to_string(j + 1) + ")");
  return k;
}

std::string format_model(const LibsvmModel& model) {
  std::string out;
  char buf[64];
  auto g17 = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  out += "svm_type epsilon_svr\n";
  out += "kernel_type " + model.kernel_type + "\n";
  if (model.kernel_type == "rbf") out += "gamma " + g17(model.gamma) + "\n";
  out += "nr_class 2\n";
  out += "total_sv " + std::to_string(model.coef.size()) + "\n";
  out += "rho " + g17(model.rho) + "\n";
  out += "SV\n";
  for (size_t s = 0; s < model.coef.size(); ++s) {
    out += g17(model.coef[s]) + " ";
    for (const auto& [k, v] : model.sv[s]) {
      if (model.kernel_type == "precomputed") {
        out += "0:" + std::to_string(static_cast<long>(v)) + " ";
      } else {
        std::snprintf(buf, sizeof buf, "%d:%.8g ", k, v);
        out += buf;
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace apibrm::svr
