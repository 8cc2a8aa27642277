#include "core/rl/baselines/fitted_q.h"

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm {

void FqiSettings::validate(int inputs) const {
  require(iterations >= 1 && iterations <= 10000, "fqi.iterations", iterations, "in [1, 10000]");
  trees.validate(inputs);
}

TreeQFunction::TreeQFunction(ExtraTrees trees, int num_actions) : trees_(std::move(trees)), num_actions_(num_actions) {}

Vector TreeQFunction::values(const State& s) const {
  Vector x(s.size() + 1), q(num_actions_);
  x.head(s.size()) = s;
  for (int a = 0; a < num_actions_; ++a) {
    x(s.size()) = a;
    q(a) = trees_.predict(x);
  }
  return q;
}

FqiResult fitted_q_iteration(const Dataset& data, int num_actions, double gamma, const FqiSettings& settings, std::uint64_t seed) {
  if (data.empty()) throw InputError("fitted Q iteration: the data set is empty");
  const Index n = static_cast<Index>(data.size()), d = data.front().state.size();
  settings.validate(static_cast<int>(d + 1));
  Matrix X(n, d + 1);
  for (Index t = 0; t < n; ++t) {
    const Transition& tr = data[static_cast<size_t>(t)];
    if (tr.state.size() != d || tr.next_state.size() != d) throw InputError("fitted Q iteration: transition " + std::to_string(t) + " has another state size");
    if (tr.action < 0 || tr.action >= num_actions) throw InputError("fitted Q iteration: action " + std::to_string(tr.action) + " out of range");
    X.row(t).head(d) = tr.state.transpose();
    X(t, d) = tr.action;
  }
  FqiResult res;
  Vector q_prev = Vector::Zero(n);  // Q_{k−1} at the data's inputs
  std::shared_ptr<const TreeQFunction> q;
  for (int k = 1; k <= settings.iterations; ++k) {
    Vector y(n);
    parallel_for(n, [&](long t) {
      const Transition& tr = data[static_cast<size_t>(t)];
      y(t) = tr.reward + (tr.terminal || !q ? 0.0 : gamma * q->values(tr.next_state).maxCoeff());
    });
    q = std::make_shared<TreeQFunction>(ExtraTrees::fit(X, y, settings.trees, seed * 1000003ULL + static_cast<std::uint64_t>(k)), num_actions);
    Vector q_now(n);
    parallel_for(n, [&](long t) { q_now(t) = q->trees().predict(X.row(t).transpose()); });
    res.iterations.push_back({k, (q_now - q_prev).cwiseAbs().maxCoeff(), q->trees().num_nodes()});
    q_prev = q_now;
  }
  res.q = q;
  return res;
}

}  // namespace apibrm
