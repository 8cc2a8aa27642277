// Extremely randomised trees for regression (Geurts, Ernst & Wehenkel 2006, Algorithm 1; the
// regressor of fitted Q iteration in Ernst, Geurts & Wehenkel 2005, thesis ref. [26]).
// A node of fewer than n_min samples, with every input constant, or with a constant output is a
// leaf (the mean output). Otherwise K inputs are drawn without replacement among those not
// constant in the node; each gets one cut-point drawn uniformly in (min, max) of that input in the
// node; the split kept is the one of largest variance reduction; a sample goes left when its
// input is below the cut-point. M trees, each on the whole sample (no bootstrap); the prediction
// is the mean of the trees'. Defaults are Ernst et al.'s: M = 50, n_min = 2, K = every input.
// Tree m draws from its own stream (seed, m), and the trees are grown in parallel: the ensemble
// does not depend on the thread count.
// requires: X n × inputs with n ≥ 1, y of n entries, all finite; settings valid for `inputs`;
//           x of inputs() entries.
// ensures:  the same ensemble (and predict bits) for the same seed whatever the thread count;
//           predict(x) is the mean of the trees' leaf means, within [min y, max y].
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace apibrm {

struct ExtraTreesSettings {
  int trees = 50;  // M
  int k = 0;       // K, candidate inputs per split (0: every input)
  int n_min = 2;   // the smallest node that is split
  void validate(int inputs) const;  // ConfigError naming fqi.trees, fqi.k, fqi.n_min
};

class ExtraTrees {
 public:
  // X: one row per sample; y: the outputs. Throws InputError on empty, mismatched or non-finite data.
  static ExtraTrees fit(const Matrix& X, const Vector& y, const ExtraTreesSettings& settings, std::uint64_t seed);
  double predict(const Eigen::Ref<const Vector>& x) const;
  Index inputs() const { return inputs_; }
  long num_nodes() const { return static_cast<long>(nodes_.size()); }
  int num_trees() const { return static_cast<int>(roots_.size()); }

  struct Node {
    int input = -1;          // −1: a leaf
    double cut = 0.0;        // go left when x[input] < cut
    int left = -1, right = -1;
    double value = 0.0;      // a leaf's mean output
  };
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& roots() const { return roots_; }

 private:
  Index inputs_ = 0;
  std::vector<Node> nodes_;  // every tree's nodes, tree after tree
  std::vector<int> roots_;
};

}  // namespace apibrm
