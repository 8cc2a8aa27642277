#include "app/command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/kernels/feature_kernel.h"
#include "core/svr/libsvm_format.h"
#include "core/svr/primal_newton.h"
#include "core/svr/smo.h"
#include "experiments/run_folder.h"

namespace apibrm::app {

using experiments::write_file_atomic;

namespace {
double number_arg(const std::vector<std::string>& a, size_t& i, const std::string& flag) {
  if (i + 1 >= a.size()) throw ConfigError(flag + ": missing value");
  const std::string& v = a[++i];
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x)) throw ConfigError(flag + " " + v + ": not a number");
  return x;
}

// Δ of --delta: a number > ε, or inf (the quadratic-insensitive loss).
double delta_arg(const std::vector<std::string>& a, size_t& i) {
  if (i + 1 < a.size() && (a[i + 1] == "inf" || a[i + 1] == "Inf")) {
    ++i;
    return std::numeric_limits<double>::infinity();
  }
  return number_arg(a, i, "--delta");
}

// LIBSVM's flags, with its defaults, and the primal solver's (--primal, --delta).
struct SvrFlags {
  std::string file, model_path;
  int svm_type = 3, kernel_type = 2;
  double C = 1.0, eps_tube = 0.1, gamma = -1.0, tol = -1.0, cache_mb = 100.0;  // tol < 0: the solver's default
  bool shrinking = true, primal = false;
  std::optional<double> delta;
};

SvrFlags parse_svr_flags(const std::vector<std::string>& args) {
  SvrFlags f;
  auto& [file, model_path, svm_type, kernel_type, C, eps_tube, gamma, tol, cache_mb, shrinking, primal, delta] = f;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-s") svm_type = static_cast<int>(number_arg(args, i, a));
    else if (a == "-t") kernel_type = static_cast<int>(number_arg(args, i, a));
    else if (a == "-c") C = number_arg(args, i, a);
    else if (a == "-p") eps_tube = number_arg(args, i, a);
    else if (a == "-g") gamma = number_arg(args, i, a);
    else if (a == "-e") tol = number_arg(args, i, a);
    else if (a == "-m") cache_mb = number_arg(args, i, a);
    else if (a == "-h") {
      const double h = number_arg(args, i, a);
      if (h != 0 && h != 1) throw ConfigError("-h " + args[i] + ": must be 0 or 1");
      shrinking = h == 1;
    } else if (a == "--primal") {
      primal = true;
    } else if (a == "--delta") {
      delta = delta_arg(args, i);
    } else if (a == "--model") {
      if (i + 1 >= args.size()) throw ConfigError("--model: missing file name");
      model_path = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      throw ConfigError(a + ": unknown option (known: -s 3, -t 0|2|4, -c, -p, -g, -e, -h, -m, --primal, --delta, --model; see apibrm help svr)");
    } else if (file.empty()) {
      file = a;
    } else {
      throw ConfigError(a + ": only one data file is accepted");
    }
  }
  if (file.empty()) throw ConfigError("svr: missing data file (usage: apibrm svr FILE [-s 3] [-t 0|2|4] [-c C] [-p eps] [-g gamma] [-e tol] [-h 0|1] [--model OUT])");
  if (svm_type != 3) throw ConfigError("-s " + std::to_string(svm_type) + ": only 3 (epsilon-SVR) is supported");
  if (kernel_type != 0 && kernel_type != 2 && kernel_type != 4)
    throw ConfigError("-t " + std::to_string(kernel_type) + ": must be 0 (linear), 2 (RBF) or 4 (precomputed)");
  require(C > 0, "-c", C, "> 0");
  require(eps_tube >= 0, "-p", eps_tube, ">= 0");
  if (tol != -1.0) require(tol > 0, "-e", tol, "> 0");
  if (delta && !primal) throw ConfigError("--delta: only with --primal (the dual solver has no Delta)");
  if (delta) require_option(*delta > eps_tube, "delta", *delta, "> -p (epsilon), or inf");
  require(cache_mb > 0, "-m", cache_mb, "> 0");
  if (model_path.empty()) model_path = std::filesystem::path(file).filename().string() + ".model";
  return f;
}

svr::Solution solve(const KernelMatrix& kernel, const svr::Problem& problem, const SvrFlags& f) {
  const auto cache = static_cast<std::size_t>(f.cache_mb * 1024 * 1024);
  if (f.primal) {
    svr::PrimalSettings opt;
    opt.delta = f.delta;
    if (f.tol > 0) opt.tolerance = f.tol;
    opt.cache_bytes = cache;
    return svr::solve_primal_newton(kernel, problem, opt);
  }
  svr::SmoSettings opt;
  if (f.tol > 0) opt.tolerance = f.tol;
  opt.shrinking = f.shrinking;
  opt.cache_bytes = cache;
  opt.float_rows = true;  // LIBSVM's choice for computed rows: twice the rows in the same -m
  return svr::solve_smo(kernel, problem, opt);
}

int svr_command(const Args& parsed) {
  SvrFlags f = parse_svr_flags(parsed.raw());
  const std::string& file = f.file;
  const int kernel_type = f.kernel_type;
  const double C = f.C;
  double& gamma = f.gamma;
  const svr::LibsvmData data = svr::read_libsvm(file);
  const Index n = data.target.size();
  if (gamma < 0) gamma = data.max_index > 0 ? 1.0 / data.max_index : 1.0;  // LIBSVM: 1/num_features
  require(gamma > 0, "-g", gamma, "> 0");
  std::unique_ptr<KernelMatrix> kernel;
  if (kernel_type == 4)
    kernel = std::make_unique<DenseKernelMatrix>(svr::precomputed_kernel(data, file));
  else
    kernel = std::make_unique<FeatureKernelMatrix>(svr::dense_features(data),
                                                   kernel_type == 0 ? FeatureKernelMatrix::Type::linear : FeatureKernelMatrix::Type::rbf,
                                                   gamma);
  const svr::Problem problem = svr::Problem::uniform(data.target, C, f.eps_tube, true);
  const svr::Solution sol = solve(*kernel, problem, f);

  svr::LibsvmModel model;
  model.kernel_type = kernel_type == 0 ? "linear" : kernel_type == 2 ? "rbf" : "precomputed";
  model.gamma = gamma;
  model.rho = -sol.bias;
  long n_bsv = 0;
  for (Index t = 0; t < n; ++t) {
    if (sol.beta(t) == 0.0) continue;
    model.coef.push_back(sol.beta(t));
    if (kernel_type == 4)
      model.sv.push_back({{0, static_cast<double>(t + 1)}});
    else
      model.sv.push_back(data.rows[static_cast<size_t>(t)]);
    if (sol.sets[static_cast<size_t>(t)] == svr::SvSet::error) ++n_bsv;
  }
  write_file_atomic(f.model_path, svr::format_model(model));

  std::printf("optimization finished, #iter = %ld\n", sol.info.iterations);
  std::printf("nu = %f\n", sol.beta.cwiseAbs().sum() / (C * static_cast<double>(n)));
  std::printf("obj = %f, rho = %f\n", sol.info.objective, -sol.bias);
  std::printf("nSV = %zu, nBSV = %ld\n", model.coef.size(), n_bsv);
  std::printf("kkt_violation = %.3g, dual_gap = %.3g, status = %s, solve_s = %.4f\n", sol.info.kkt_violation,
              sol.info.dual_gap, svr::to_string(sol.info.status).c_str(), sol.info.solve_seconds);
  if (f.primal) {
    const svr::EpsDeltaLoss loss = svr::primal_loss(problem, svr::PrimalSettings{f.delta});
    std::printf("primal: delta = %g, loss scale 2(delta - epsilon) = %g, newton_steps = %ld (dual_gap: of the smoothed problem)\n",
                loss.delta, loss.scale(), sol.info.iterations);
  }
  std::printf("model written to %s\n", f.model_path.c_str());
  return sol.info.status == svr::Status::numerical_failure ? 1 : 0;
}

}  // namespace

const RegisterCommand registered({
    "svr",
    "epsilon-SVR on a LIBSVM data file, with LIBSVM's flags (svm-train -s 3); writes a model svm-predict reads",
    "FILE",
    {{"-s", "3", "3", "SVM type: only 3 (epsilon-SVR)"},
     {"-t", "TYPE", "2", "kernel: 0 linear, 2 RBF exp(-gamma |u - v|^2), 4 precomputed (LIBSVM's 0:i format)"},
     {"-c", "C", "1", "the box bound C"},
     {"-p", "EPS", "0.1", "the width epsilon of the insensitive tube"},
     {"-g", "GAMMA", "1/#features", "the RBF's gamma"},
     {"-e", "TOL", "0.001", "stopping tolerance on the maximal violating pair (--primal: on the gradient, default 1e-9)"},
     {"-h", "0|1", "1", "shrinking (LIBSVM's -h: here it is not help)"},
     {"-m", "MB", "100", "kernel row cache in MB"},
     {"--primal", "", "", "solve the primal by finite Newton with the loss l_{eps,Delta}/(2(Delta - eps)) (thesis §3.13)"},
     {"--delta", "D", "eps + 0.001", "Delta of the primal's loss: > eps; inf for the quadratic-insensitive loss"},
     {"--model", "OUT", "FILE.model", "the model file, in the working folder by default"}},
    "Prints LIBSVM's summary (#iter, nu, obj, rho, nSV, nBSV), then the largest KKT violation and the dual gap. "
    "With --primal, #iter counts Newton steps, obj is the dual objective at the primal's beta (comparable with SMO's), "
    "nBSV counts samples on the loss' linear part, and as Delta -> eps the model approaches SMO's. "
    "Its help is 'apibrm help svr' only: -h is LIBSVM's shrinking flag.",
    svr_command,
    true,
});

}  // namespace apibrm::app
