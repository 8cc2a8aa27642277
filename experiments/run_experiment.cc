#include "experiments/run_experiment.h"

#include "config/baseline_options.h"
#include "config/learner_options.h"
#include "experiments/baseline_experiment.h"
#include "experiments/baseline_online_experiment.h"
#include "experiments/offline_experiment.h"
#include "experiments/online_experiment.h"

namespace apibrm::experiments {

RunOutput run_experiment(const Config& config, const RunControl& control) {
  const Method method = experiment_method(config);
  if (algorithm_of(config) != Algorithm::api_brm)
    return method == Method::offline ? run_baseline_experiment(config) : run_baseline_online_experiment(config);
  return method == Method::offline ? run_offline_experiment(config) : run_online_experiment(config, control);
}

}  // namespace apibrm::experiments
