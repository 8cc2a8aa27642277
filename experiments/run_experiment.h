// One experiment from a resolved config, as `apibrm run` makes it: experiment.algorithm picks the
// learner (API-BRMε or a baseline) and experiment.method the data regime (Method-1 offline,
// Method-2 online, Method-3 growth; thesis §5.4). Nothing is written: the caller writes the files
// (RunFolder) or reads them (the Python module's apibrm.run).
#pragma once

#include "config/config.h"
#include "experiments/run_checkpoint.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

// ConfigError naming the key for a config no learner runs; control.out is where an online run's
// checkpoints go ("" : none), control.resume the checkpoint it continues from.
RunOutput run_experiment(const Config& config, const RunControl& control = {});

}  // namespace apibrm::experiments
