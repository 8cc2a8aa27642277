// A run's checkpoint file, OUT.checkpoint beside its output folder OUT (docs/REFERENCE.md,
// "Checkpoints"): the resolved config, the learner's whole state (core/rl/online_api_brm.h) and
// the outputs recorded so far, written atomically every checkpoint.every_steps transitions or
// checkpoint.every_s seconds. `apibrm run --resume OUT` continues from it and writes the files the
// uninterrupted run writes (timings aside); the file is removed once OUT is committed.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"

namespace apibrm::experiments {

struct RunCheckpoint {
  nlohmann::json config;   // the resolved config (Config::to_json)
  std::string config_hash;
  long step = 0;           // transitions done
  std::string learner;     // online_api_brm's state
  std::string recorder;    // the run's outputs so far
};

// When to checkpoint (checkpoint.every_steps, checkpoint.every_s), validated; ConfigError names the key.
struct CheckpointSettings {
  long every_steps = 0;
  double every_s = 0.0;
  bool on() const { return every_steps > 0 || every_s > 0; }
};
CheckpointSettings checkpoint_settings(const Config& c);

std::filesystem::path checkpoint_path(const std::filesystem::path& out);  // OUT.checkpoint
void write_checkpoint(const std::filesystem::path& out, const RunCheckpoint& c);
// InputError naming the file when it is missing, truncated or of another format.
RunCheckpoint read_checkpoint(const std::filesystem::path& out);
// The config_hash of OUT.checkpoint, or "" when there is none or it cannot be read.
std::string checkpoint_config_hash(const std::filesystem::path& out);

// What an online run is given: where to write checkpoints, and one to resume from.
struct RunControl {
  std::filesystem::path out;             // the run's output folder ("" : no checkpoints)
  const RunCheckpoint* resume = nullptr;
};

}  // namespace apibrm::experiments
