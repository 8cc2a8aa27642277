// The field tables of the learners' option structs: each config key bound to its member, with the
// member's default (read from a default-constructed struct) and its meaning. api_options() and
// online_options() read a config through them; config_keys() (keys.h) lists them as the schema.
#pragma once

#include <functional>
#include <vector>

#include "config/config.h"
#include "core/rl/api_brm.h"
#include "core/rl/baselines/fitted_q.h"
#include "core/rl/baselines/lspi.h"
#include "core/rl/baselines/q_learning.h"
#include "core/rl/online_api_brm.h"

namespace apibrm {

template <class S>
struct Field {
  KeySpec spec;
  std::function<void(const Config&, S&)> read;  // config → member, with the key's range check
};

const std::vector<Field<ApiBrmOptions>>& api_fields();                   // api.*, the batch solver's svr.*
const std::vector<Field<PolicyEvaluationSettings>>& evaluation_fields(); // svr.C, svr.epsilon, svr.bias, svr.refactor_every
const std::vector<Field<OnlineOptions>>& online_fields();                // online.*
const std::vector<Field<LspiSettings>>& lspi_fields();                   // lspi.lambda, lspi.iterations, lspi.tolerance
const std::vector<Field<FqiSettings>>& fqi_fields();                     // fqi.iterations, fqi.trees, fqi.k, fqi.n_min
const std::vector<Field<QLearningSettings>>& q_learning_fields();        // q_learning.*

}  // namespace apibrm
