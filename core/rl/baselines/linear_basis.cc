#include "core/rl/baselines/linear_basis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/text.h"

namespace apibrm {

namespace {

void check_variables(const std::vector<int>& variables, const char* what) {
  if (variables.empty()) throw ConfigError(std::string(what) + ": no state variable to read");
  for (int v : variables)
    if (v < 0) throw ConfigError(std::string(what) + ": state variable " + std::to_string(v) + " is negative");
}

double component(const State& s, int i) {
  if (i >= s.size()) throw InputError("linear basis: the state has " + std::to_string(s.size()) + " components, the basis reads component " + std::to_string(i));
  return s(i);
}

}  // namespace

PolynomialBasis::PolynomialBasis(std::vector<int> variables, int degree) : variables_(std::move(variables)), degree_(degree) {
  check_variables(variables_, "polynomial basis");
  require(degree_ >= 1 && degree_ <= 10, "lspi.degree", degree_, "in [1, 10]");
}

Vector PolynomialBasis::values(const State& s) const {
  Vector phi(size());
  phi(0) = 1.0;
  Index k = 1;
  for (int v : variables_) {
    const double x = component(s, v);
    double p = 1.0;
    for (int d = 1; d <= degree_; ++d) phi(k++) = p *= x;
  }
  return phi;
}

std::string PolynomialBasis::describe() const {
  return "polynomial of degree " + std::to_string(degree_) + " in " + std::to_string(variables_.size()) + " variable(s), " +
         std::to_string(size()) + " functions per action";
}

RbfGridBasis::RbfGridBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts,
                           const Vector& widths)
    : variables_(std::move(variables)), widths_(widths) {
  check_variables(variables_, "rbf grid basis");
  const Index d = static_cast<Index>(variables_.size());
  if (low.size() != d || high.size() != d || static_cast<Index>(counts.size()) != d || widths.size() != d)
    throw ConfigError("lspi.rbf_low, lspi.rbf_high, lspi.rbf_counts, lspi.rbf_widths: need one entry per variable of lspi.variables (" +
                      std::to_string(d) + ")");
  Index total = 1;
  for (Index i = 0; i < d; ++i) {
    require(counts[static_cast<size_t>(i)] >= 1 && counts[static_cast<size_t>(i)] <= 1000, "lspi.rbf_counts", counts[static_cast<size_t>(i)], "in [1, 1000]");
    require(high(i) >= low(i), "lspi.rbf_high", high(i), ">= lspi.rbf_low");
    require(widths(i) > 0 && std::isfinite(widths(i)), "lspi.rbf_widths", widths(i), "> 0");
    total *= counts[static_cast<size_t>(i)];
  }
  require(total <= 100000, "lspi.rbf_counts", static_cast<double>(total), "a grid of at most 1e5 centres");
  centres_.resize(total, d);
  for (Index c = 0; c < total; ++c) {
    Index rest = c;  // the last variable runs fastest
    for (Index i = d - 1; i >= 0; --i) {
      const int n = counts[static_cast<size_t>(i)];
      const Index j = rest % n;
      rest /= n;
      centres_(c, i) = n == 1 ? 0.5 * (low(i) + high(i)) : low(i) + (high(i) - low(i)) * static_cast<double>(j) / (n - 1);
    }
  }
}

Vector RbfGridBasis::values(const State& s) const {
  const Index d = static_cast<Index>(variables_.size());
  Vector x(d);
  for (Index i = 0; i < d; ++i) x(i) = component(s, variables_[static_cast<size_t>(i)]);
  Vector phi(size());
  phi(0) = 1.0;
  for (Index c = 0; c < centres_.rows(); ++c)
    phi(c + 1) = std::exp(-0.5 * ((x.transpose() - centres_.row(c)).array() / widths_.transpose().array()).square().sum());
  return phi;
}

std::string RbfGridBasis::describe() const {
  return "constant + " + std::to_string(centres_.rows()) + " Gaussian RBFs on a grid over " + std::to_string(variables_.size()) +
         " variable(s), " + std::to_string(size()) + " functions per action";
}

namespace {

// The checks of a uniform grid over `variables` (one low, high and count each, at least min_count
// points per variable, at most 1e7 in all); returns the number of grid points.
int uniform_grid_size(const std::vector<int>& variables, const Vector& low, const Vector& high, const std::vector<int>& counts,
                      int min_count, const char* what) {
  check_variables(variables, what);
  const Index d = static_cast<Index>(variables.size());
  if (low.size() != d || high.size() != d || static_cast<Index>(counts.size()) != d)
    throw ConfigError("lspi.rbf_low, lspi.rbf_high, lspi.rbf_counts: need one entry per variable of lspi.variables (" + std::to_string(d) + ")");
  long total = 1;
  for (Index i = 0; i < d; ++i) {
    require(counts[static_cast<size_t>(i)] >= min_count, "lspi.rbf_counts", counts[static_cast<size_t>(i)], ">= " + std::to_string(min_count));
    require(high(i) > low(i), "lspi.rbf_high", high(i), "> lspi.rbf_low");
    total *= counts[static_cast<size_t>(i)];
    require(total <= 10000000, "lspi.rbf_counts", static_cast<double>(total), "a grid of at most 1e7 points");
  }
  return static_cast<int>(total);
}

}  // namespace

GridIndicatorBasis::GridIndicatorBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts)
    : variables_(std::move(variables)), low_(low), high_(high), counts_(counts),
      cells_(uniform_grid_size(variables_, low, high, counts, 1, "grid basis")) {}

Index GridIndicatorBasis::cell(const State& s) const {
  Index c = 0;
  for (size_t i = 0; i < variables_.size(); ++i) {
    const int n = counts_[i];
    const double x = (component(s, variables_[i]) - low_(static_cast<Index>(i))) / (high_(static_cast<Index>(i)) - low_(static_cast<Index>(i)));
    const int j = std::clamp(static_cast<int>(std::floor(x * n)), 0, n - 1);
    c = c * n + j;
  }
  return c;
}

Vector GridIndicatorBasis::values(const State& s) const {
  Vector phi = Vector::Zero(cells_);
  phi(cell(s)) = 1.0;
  return phi;
}

std::string GridIndicatorBasis::describe() const {
  return "one-hot cell of a uniform grid over " + std::to_string(variables_.size()) + " variable(s), " + std::to_string(cells_) +
         " cells per action";
}

MultilinearGridBasis::MultilinearGridBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts)
    : variables_(std::move(variables)), low_(low), high_(high), counts_(counts),
      nodes_(uniform_grid_size(variables_, low, high, counts, 2, "bilinear basis")) {}

Vector MultilinearGridBasis::values(const State& s) const {
  // Per variable: the cell's lower node j and the weight t of the upper one; then the 2^d corners.
  const size_t d = variables_.size();
  std::vector<int> j(d);
  std::vector<double> t(d);
  for (size_t i = 0; i < d; ++i) {
    const int n = counts_[i];
    const double h = (high_(static_cast<Index>(i)) - low_(static_cast<Index>(i))) / (n - 1);
    const double x = std::clamp(component(s, variables_[i]), low_(static_cast<Index>(i)), high_(static_cast<Index>(i)));
    j[i] = std::min(n - 2, static_cast<int>(std::floor((x - low_(static_cast<Index>(i))) / h)));
    t[i] = (x - low_(static_cast<Index>(i))) / h - j[i];
  }
  Vector phi = Vector::Zero(nodes_);
  for (unsigned corner = 0; corner < (1u << d); ++corner) {
    Index node = 0;
    double w = 1.0;
    for (size_t i = 0; i < d; ++i) {
      const bool up = (corner >> i) & 1u;
      node = node * counts_[i] + j[i] + (up ? 1 : 0);
      w *= up ? t[i] : 1.0 - t[i];
    }
    phi(node) += w;
  }
  return phi;
}

std::string MultilinearGridBasis::describe() const {
  return "multilinear interpolation on a uniform grid over " + std::to_string(variables_.size()) + " variable(s), " +
         std::to_string(nodes_) + " nodes per action";
}

LinearBasis::LinearBasis(std::shared_ptr<const StateBasis> state_basis, int num_actions)
    : state_basis_(std::move(state_basis)), num_actions_(num_actions) {
  if (!state_basis_) throw ConfigError("linear basis: no state basis");
  require(num_actions_ >= 1, "actions", num_actions_, ">= 1");
}

Vector LinearBasis::features(const State& s, Action a) const {
  Vector phi = Vector::Zero(size());
  phi.segment(static_cast<Index>(a) * block(), block()) = state_basis_->values(s);
  return phi;
}

LinearQFunction::LinearQFunction(LinearBasis basis, Vector weights) : basis_(std::move(basis)), weights_(std::move(weights)) {
  if (weights_.size() != basis_.size())
    throw InputError("linear Q: " + std::to_string(weights_.size()) + " weights for " + std::to_string(basis_.size()) + " basis functions");
  for (Index k = 0; k < weights_.size(); ++k)
    if (!std::isfinite(weights_(k)))
      throw NumericalError("linear Q: the solve gave the weight w = " + fmt(weights_(k)) + " to basis function " + std::to_string(k + 1) +
                           " of " + std::to_string(weights_.size()));
}

Vector LinearQFunction::values(const State& s) const {
  const Vector phi = basis_.state_basis().values(s);
  const Index m = basis_.block();
  Vector q(basis_.num_actions());
  for (int a = 0; a < basis_.num_actions(); ++a) q(a) = weights_.segment(static_cast<Index>(a) * m, m).dot(phi);
  return q;
}

}  // namespace apibrm
