// `apibrm config [CONFIG.toml] [--set KEY=VALUE] [--seed N]`: the resolved config that `apibrm run`
// would use (the defaults, then the file, then each --set), printed as JSON with its config_hash,
// the hash a run's manifest.json records. Nothing is run or written; `apibrm figures` compares the
// hash with a run's manifest to tell a stale run from a current one.
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "app/config_flags.h"
#include "core/rl/result_columns.h"

namespace apibrm::app {

namespace {

int print_config(const Args& args) {
  const Config config = config_of(args, true);
  const nlohmann::json out = {{"apibrm_version", APIBRM_VERSION}, {result_docs().config_hash.name, config.hash()}, {"config", config.to_json()}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

const RegisterCommand registered({
    "config",
    "print the resolved config (defaults, CONFIG.toml, --set) as JSON with its config_hash; runs nothing",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag()},
    "The config_hash is the one a run of the same config records in its manifest.json, so a run folder whose manifest "
    "has another hash (or another apibrm_version) was made from another config (or another apibrm).",
    print_config,
});

}  // namespace

}  // namespace apibrm::app
