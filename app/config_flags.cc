#include "app/config_flags.h"

#include "config/choices.h"

namespace apibrm::app {

Flag config_set_flag() {
  return {"--set", "KEY=VALUE", "", "override a config key, in TOML syntax (svr.C=10, 'output.snapshot_times=[1,5]')", true};
}
Flag seed_flag() { return {"--seed", "N", "", "the seed (same as --set experiment.seed=N; default: experiment.seed)"}; }
Flag out_flag(const std::string& default_folder) {
  return {"--out", "DIR", default_folder, "the output folder (it must not exist, unless --overwrite)"};
}
Flag overwrite_flag() { return {"--overwrite", "", "", "replace an existing output folder"}; }
Flag threads_flag() {
  return {"--threads", "N", "0", "threads for the parallel parts (evaluation episodes, the checks' runs and bootstrap replicates, the exact solver's products); 0: every core. The output files are the same for every N"};
}

Config config_of(const Args& args, bool with_seed) {
  Config config = args.positional().empty() ? Config::defaults() : Config::from_file(args.positional());
  for (const std::string& s : args.all("--set")) config.set(s);
  if (with_seed && args.given("--seed")) config.set("experiment.seed=" + args.text("--seed"));
  check_choices(config);
  return config;
}

}  // namespace apibrm::app
