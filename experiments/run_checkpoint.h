// A run's checkpoint file, OUT.checkpoint beside its output folder OUT (docs/REFERENCE.md,
// "Checkpoints"): the resolved config, the learner's whole state (core/rl/online_api_brm.h) and
// the outputs recorded so far, sealed with a CRC-32C, written atomically every checkpoint.every_steps transitions or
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
// InputError naming the file when it is missing, truncated, damaged (its CRC-32C does not hold)
// or of another format; nothing of the body is read before its checksum is checked.
RunCheckpoint read_checkpoint(const std::filesystem::path& out);
// The same from the file's bytes (where: the name in the errors).
RunCheckpoint parse_checkpoint(const std::string& file, const std::string& where);
// What OUT.checkpoint holds: nothing (present false), a checkpoint whose checksum holds (its
// config_hash), or a damaged one (damage: why, naming the file).
struct CheckpointStatus {
  bool present = false;
  std::string config_hash;
  std::string damage;
};
CheckpointStatus checkpoint_status(const std::filesystem::path& out);
// Moves a damaged OUT.checkpoint aside to OUT.checkpoint.damaged (kept for inspection); returns that path.
std::filesystem::path set_aside_checkpoint(const std::filesystem::path& out);
// ConfigError when OUT.checkpoint's name would not fit NAME_MAX (checked before a checkpointed run starts).
void check_checkpoint_name(const std::filesystem::path& out);

// What an online run is given: where to write checkpoints, and one to resume from.
struct RunControl {
  std::filesystem::path out;             // the run's output folder ("" : no checkpoints)
  const RunCheckpoint* resume = nullptr;
};

}  // namespace apibrm::experiments
