// The online loop of the online baselines, with the behaviour of online API-BRMε (Method-2,
// Algorithm 3's data side): episodes from the domain's initial states of at most
// online.episode_length steps, ε-greedy actions with ε = behaviour_epsilon (online_api_brm.h; the
// same online.explore_* keys), the greedy action of the learner's current Q on the acting state,
// and a policy period of online.policy_period steps at which the learner improves its policy and
// the caller is told (on_report). A learner sees every transition once, in order (observe).
// requires: options valid; a learner over the domain's actions.
// ensures:  the learner observes every transition once, in order; on_report after every policy
//           period and at the last step; returns the episodes started.
#pragma once

#include <functional>
#include <memory>

#include "core/mdp/domain.h"
#include "core/rl/online_api_brm.h"
#include "core/rl/q_function.h"

namespace apibrm {

class OnlineLearner {
 public:
  virtual ~OnlineLearner() = default;
  virtual void observe(const Transition& t, Rng& rng) = 0;   // after every step
  virtual void improve() {}                                   // at every policy period
  virtual std::shared_ptr<const QFunction> q() const = 0;     // the Q the behaviour is greedy on
};

struct OnlineLoopReport {
  long step = 0;  // transitions so far
  double exploration = 0.0;
  double wall_s = 0.0;
  std::shared_ptr<const QFunction> q;
};

// Returns the number of episodes started.
long run_online_loop(const Domain& domain, OnlineLearner& learner, const OnlineOptions& options, Rng& rng,
                     const std::function<void(const OnlineLoopReport&)>& on_report,
                     const std::function<void(const OnlineTransition&)>& on_transition = {});

}  // namespace apibrm
