// Fitted Q iteration with extremely randomised trees (Ernst, Geurts & Wehenkel 2005, thesis ref.
// [26]): Q_0 = 0 and, for k = 1..N, Q_k is the ensemble fitted to the inputs (s_t, a_t) with
// targets y_t = r_t + γ(1 − d_t) max_a Q_{k−1}(s'_t, a) (a terminal transition has no next-state
// term). The inputs are the raw state's variables and the action index. Iteration k's trees draw
// from streams derived from (seed, k); the targets are computed in parallel into their own slots,
// so Q_N does not depend on the thread count.
// requires: a non-empty data set with actions in [0, num_actions); γ in [0, 1); settings valid.
// ensures:  settings.iterations records in order; Q_N independent of the thread count.
#pragma once

#include <memory>
#include <vector>

#include "core/mdp/transition.h"
#include "core/rl/baselines/extra_trees.h"
#include "core/rl/q_function.h"

namespace apibrm {

struct FqiSettings {
  int iterations = 50;  // N (Ernst et al.'s car on the hill)
  ExtraTreesSettings trees;
  void validate(int inputs) const;  // ConfigError naming fqi.iterations and the trees' keys
};

// Q(s, a) = the ensemble at (s, a).
class TreeQFunction final : public QFunction {
 public:
  TreeQFunction(ExtraTrees trees, int num_actions);
  Vector values(const State& s) const override;
  const ExtraTrees& trees() const { return trees_; }

 private:
  ExtraTrees trees_;
  int num_actions_;
};

struct FqiIteration {
  int iteration = 0;
  double max_change = 0.0;  // max_t |Q_k(s_t, a_t) − Q_{k−1}(s_t, a_t)| over the data
  long nodes = 0;           // of Q_k's ensemble
};

struct FqiResult {
  std::shared_ptr<const TreeQFunction> q;  // Q_N
  std::vector<FqiIteration> iterations;
};

FqiResult fitted_q_iteration(const Dataset& data, int num_actions, double gamma, const FqiSettings& settings, std::uint64_t seed);

}  // namespace apibrm
