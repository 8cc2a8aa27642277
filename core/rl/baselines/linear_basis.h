// Linear architectures for the parametric baselines (thesis §2.8, lines 2386-2402; Lagoudakis &
// Parr 2003, §5): Q(s, a) = φ(s, a)ᵀ w with φ(s, a) = e_a ⊗ φ_S(s), one block of the same m state
// functions per action, so r = |A| m weights.
//   PolynomialBasis  φ_S(s) = (1, s_i, s_i², ..., s_i^d for each read variable i): the chain walk's
//                    1, s, s² (Lagoudakis & Parr's 4- and 8-state chains; s the state number).
//   GridIndicatorBasis  the one-hot cell of a uniform grid (a tabular discretisation).
//   MultilinearGridBasis  bilinear (multilinear) interpolation on a uniform grid.
//   RbfGridBasis     φ_S(s) = (1, exp(−½ Σ_i ((s_i − μ_i) / w_i)²) for each centre μ of a grid):
//                    the pendulum's constant + 3 × 3 grid on {−π/4, 0, π/4} × {−1, 0, 1} with
//                    w = σ = 1 (thesis lines 8107-8112), and the grids of the other domains.
// Both read the raw state a policy acts on (Domain::acting_state), components `variables`.
//   LinearQFunction  the QFunction of a basis and a weight vector; greedy ties to the lowest action.
// requires: variables index the domain's raw state; degree ≥ 1; RBF widths > 0, one centre grid
//           per variable; states of the domain's state_dim().
// ensures:  values(s) has size() entries; LinearQFunction(s) = (w_a ᵀ φ_S(s))_a, greedy ties to the
//           lowest action; describe() is one line that identifies the basis.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/rl/q_function.h"

namespace apibrm {

class StateBasis {
 public:
  virtual ~StateBasis() = default;
  virtual int size() const = 0;                       // m
  virtual Vector values(const State& s) const = 0;    // φ_S(s), m entries
  virtual std::string describe() const = 0;           // one line for summaries and model files
};

class PolynomialBasis final : public StateBasis {
 public:
  PolynomialBasis(std::vector<int> variables, int degree);
  int size() const override { return 1 + static_cast<int>(variables_.size()) * degree_; }
  Vector values(const State& s) const override;
  std::string describe() const override;
  int degree() const { return degree_; }
  const std::vector<int>& variables() const { return variables_; }

 private:
  std::vector<int> variables_;
  int degree_;
};

class RbfGridBasis final : public StateBasis {
 public:
  // A full grid: counts[i] equidistant centres from low[i] to high[i] (one centre at the midpoint
  // when counts[i] = 1) on variable variables[i], widths w_i.
  RbfGridBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts,
               const Vector& widths);
  int size() const override { return 1 + static_cast<int>(centres_.rows()); }
  Vector values(const State& s) const override;
  std::string describe() const override;
  const Matrix& centres() const { return centres_; }  // one row per centre
  const Vector& widths() const { return widths_; }
  const std::vector<int>& variables() const { return variables_; }

 private:
  std::vector<int> variables_;
  Matrix centres_;
  Vector widths_;
};

// The one-hot vector of the cell of a uniform grid (counts[i] cells from low[i] to high[i] on
// variable variables[i]; a state outside the box takes the nearest cell): a linear architecture
// that is a tabular one on that discretisation (Q-learning on a uniform grid).
class GridIndicatorBasis final : public StateBasis {
 public:
  GridIndicatorBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts);
  int size() const override { return cells_; }
  Vector values(const State& s) const override;
  std::string describe() const override;
  Index cell(const State& s) const;

 private:
  std::vector<int> variables_;
  Vector low_, high_;
  std::vector<int> counts_;
  int cells_ = 1;
};

// Multilinear interpolation on a uniform grid (Buşoniu et al. 2010's car: bilinear on 13 × 13,
// thesis line 8423): one function per grid node, φ_j(s) = Π_i max(0, 1 − |x_i − c_ij| / h_i), the
// state clamped to the box. The functions sum to 1 everywhere, and a linear combination
// reproduces any function that is multilinear on each cell from its node values.
class MultilinearGridBasis final : public StateBasis {
 public:
  MultilinearGridBasis(std::vector<int> variables, const Vector& low, const Vector& high, const std::vector<int>& counts);
  int size() const override { return nodes_; }
  Vector values(const State& s) const override;
  std::string describe() const override;

 private:
  std::vector<int> variables_;
  Vector low_, high_;
  std::vector<int> counts_;
  int nodes_ = 1;
};

// φ(s, a) = e_a ⊗ φ_S(s).
class LinearBasis {
 public:
  LinearBasis(std::shared_ptr<const StateBasis> state_basis, int num_actions);
  int size() const { return state_basis_->size() * num_actions_; }  // r = |A| m
  int block() const { return state_basis_->size(); }               // m
  int num_actions() const { return num_actions_; }
  Vector features(const State& s, Action a) const;  // the full r-vector (tests, dlib's peer)
  const StateBasis& state_basis() const { return *state_basis_; }

 private:
  std::shared_ptr<const StateBasis> state_basis_;
  int num_actions_;
};

class LinearQFunction final : public QFunction {
 public:
  LinearQFunction(LinearBasis basis, Vector weights);
  Vector values(const State& s) const override;  // Q(s, a) = w_aᵀ φ_S(s), w_a the a-th block
  const Vector& weights() const { return weights_; }
  const LinearBasis& basis() const { return basis_; }

 private:
  LinearBasis basis_;
  Vector weights_;
};

}  // namespace apibrm
