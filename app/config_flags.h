// The flags every config-driven command shares (run and the checks): CONFIG.toml, --set, --seed,
// --out, --overwrite, --threads, and the Config they make.
#pragma once

#include <string>

#include "app/flags.h"
#include "config/config.h"

namespace apibrm::app {

Flag config_set_flag();                          // --set KEY=VALUE (repeatable)
Flag seed_flag();                                // --seed N: experiment.seed
Flag out_flag(const std::string& default_folder);
Flag overwrite_flag();
Flag threads_flag();                             // --threads N: read by dispatch (app/main.cc)

// The defaults, overridden by the positional CONFIG.toml, then by each --set in order (and --seed
// when the command has it). ConfigError / InputError name the key or the file and line.
Config config_of(const Args& args, bool with_seed = false);

}  // namespace apibrm::app
