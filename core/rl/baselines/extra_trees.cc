#include "core/rl/baselines/extra_trees.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm {

void ExtraTreesSettings::validate(int inputs) const {
  require(trees >= 1 && trees <= 100000, "fqi.trees", trees, "in [1, 1e5]");
  require(k >= 0 && k <= inputs, "fqi.k", k, "in [0, " + std::to_string(inputs) + "] (0: every input)");
  require(n_min >= 2, "fqi.n_min", n_min, ">= 2");
}

namespace {

// One tree grown over the sample indices idx (reordered in place), depth first.
class TreeGrower {
 public:
  TreeGrower(const Matrix& X, const Vector& y, const ExtraTreesSettings& s, std::uint64_t seed)
      : X_(X), y_(y), k_(s.k == 0 ? static_cast<int>(X.cols()) : s.k), n_min_(s.n_min), rng_(seed) {}

  std::vector<ExtraTrees::Node> grow() {
    std::vector<Index> idx(static_cast<size_t>(X_.rows()));
    std::iota(idx.begin(), idx.end(), Index{0});
    split(idx, 0, idx.size());
    return std::move(nodes_);
  }

 private:
  int leaf(const std::vector<Index>& idx, size_t lo, size_t hi) {
    double sum = 0;
    for (size_t i = lo; i < hi; ++i) sum += y_(idx[i]);
    nodes_.push_back({-1, 0.0, -1, -1, sum / static_cast<double>(hi - lo)});
    return static_cast<int>(nodes_.size() - 1);
  }

  // The inputs not constant over idx[lo, hi), with their ranges.
  void ranges(const std::vector<Index>& idx, size_t lo, size_t hi, std::vector<int>& open, std::vector<double>& mins,
              std::vector<double>& maxs) const {
    for (Index j = 0; j < X_.cols(); ++j) {
      double mn = X_(idx[lo], j), mx = mn;
      for (size_t i = lo + 1; i < hi; ++i) {
        const double v = X_(idx[i], j);
        mn = std::min(mn, v);
        mx = std::max(mx, v);
      }
      if (mx > mn) {
        open.push_back(static_cast<int>(j));
        mins.push_back(mn);
        maxs.push_back(mx);
      }
    }
  }

  // Σ² / n of the left and right parts of a cut (larger is a larger variance reduction).
  double score(const std::vector<Index>& idx, size_t lo, size_t hi, int input, double cut) const {
    double sl = 0, sr = 0;
    long nl = 0;
    for (size_t i = lo; i < hi; ++i) {
      if (X_(idx[i], input) < cut) sl += y_(idx[i]), ++nl;
      else sr += y_(idx[i]);
    }
    const long nr = static_cast<long>(hi - lo) - nl;
    if (nl == 0 || nr == 0) return -1e300;
    return sl * sl / static_cast<double>(nl) + sr * sr / static_cast<double>(nr);
  }

  int split(std::vector<Index>& idx, size_t lo, size_t hi) {
    bool constant_y = true;
    for (size_t i = lo + 1; i < hi && constant_y; ++i) constant_y = y_(idx[i]) == y_(idx[lo]);
    std::vector<int> open;
    std::vector<double> mins, maxs;
    if (hi - lo >= static_cast<size_t>(n_min_) && !constant_y) ranges(idx, lo, hi, open, mins, maxs);
    if (open.empty()) return leaf(idx, lo, hi);
    // K of the open inputs, without replacement (a partial Fisher-Yates shuffle of their positions).
    std::vector<size_t> pos(open.size());
    std::iota(pos.begin(), pos.end(), size_t{0});
    const size_t draws = std::min(pos.size(), static_cast<size_t>(k_));
    int best_input = -1;
    double best_cut = 0, best = -1e301;
    for (size_t d = 0; d < draws; ++d) {
      std::uniform_int_distribution<size_t> pick(d, pos.size() - 1);
      std::swap(pos[d], pos[pick(rng_)]);
      const size_t p = pos[d];
      std::uniform_real_distribution<double> u(mins[p], maxs[p]);
      double cut = u(rng_);
      if (cut <= mins[p]) cut = std::nextafter(mins[p], maxs[p]);  // both sides non-empty
      const double sc = score(idx, lo, hi, open[p], cut);
      if (sc > best) best = sc, best_input = open[p], best_cut = cut;
    }
    const auto mid = std::partition(idx.begin() + static_cast<long>(lo), idx.begin() + static_cast<long>(hi),
                                    [&](Index i) { return X_(i, best_input) < best_cut; });
    const size_t m = static_cast<size_t>(mid - idx.begin());
    const int self = static_cast<int>(nodes_.size());
    nodes_.push_back({best_input, best_cut, -1, -1, 0.0});
    const int l = split(idx, lo, m);
    const int r = split(idx, m, hi);
    nodes_[static_cast<size_t>(self)].left = l;
    nodes_[static_cast<size_t>(self)].right = r;
    return self;
  }

  const Matrix& X_;
  const Vector& y_;
  int k_, n_min_;
  Rng rng_;
  std::vector<ExtraTrees::Node> nodes_;
};

}  // namespace

ExtraTrees ExtraTrees::fit(const Matrix& X, const Vector& y, const ExtraTreesSettings& settings, std::uint64_t seed) {
  if (X.rows() == 0 || X.cols() == 0) throw InputError("extra trees: no samples or no inputs");
  if (X.rows() != y.size()) throw InputError("extra trees: " + std::to_string(X.rows()) + " inputs for " + std::to_string(y.size()) + " outputs");
  if (!X.allFinite() || !y.allFinite()) throw InputError("extra trees: a NaN or infinite input or output");
  settings.validate(static_cast<int>(X.cols()));
  std::vector<std::vector<Node>> trees(static_cast<size_t>(settings.trees));
  parallel_for(settings.trees, [&](long m) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(m)};
    std::uint64_t tree_seed = 0;
    std::vector<std::uint32_t> out(2);
    seq.generate(out.begin(), out.end());
    tree_seed = (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
    trees[static_cast<size_t>(m)] = TreeGrower(X, y, settings, tree_seed).grow();
  });
  ExtraTrees e;
  e.inputs_ = X.cols();
  for (const std::vector<Node>& t : trees) {
    const int offset = static_cast<int>(e.nodes_.size());
    e.roots_.push_back(offset + static_cast<int>(0));
    for (Node n : t) {
      if (n.input >= 0) n.left += offset, n.right += offset;
      e.nodes_.push_back(n);
    }
  }
  return e;
}

double ExtraTrees::predict(const Eigen::Ref<const Vector>& x) const {
  if (x.size() != inputs_) throw InputError("extra trees: " + std::to_string(x.size()) + " inputs, the trees have " + std::to_string(inputs_));
  double sum = 0;
  for (int root : roots_) {
    const Node* n = &nodes_[static_cast<size_t>(root)];
    while (n->input >= 0) n = &nodes_[static_cast<size_t>(x(n->input) < n->cut ? n->left : n->right)];
    sum += n->value;
  }
  return sum / static_cast<double>(roots_.size());
}

}  // namespace apibrm
