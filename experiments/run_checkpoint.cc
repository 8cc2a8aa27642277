#include "experiments/run_checkpoint.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/checkpoint.h"
#include "core/error.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {
const char* const kMagic = "apibrm run checkpoint 1";
}

CheckpointSettings checkpoint_settings(const Config& c) {
  CheckpointSettings s;
  s.every_steps = c.integer("checkpoint.every_steps");
  s.every_s = c.number("checkpoint.every_s");
  require(s.every_steps >= 0, "checkpoint.every_steps", static_cast<double>(s.every_steps), ">= 0 (0: never)");
  require(s.every_s >= 0 && std::isfinite(s.every_s), "checkpoint.every_s", s.every_s, ">= 0 seconds (0: never)");
  return s;
}

fs::path checkpoint_path(const fs::path& out) {
  fs::path p = out;
  if (!p.has_filename()) p = p.parent_path();  // "runs/x/" names the folder runs/x
  return p.string() + ".checkpoint";
}

void write_checkpoint(const fs::path& out, const RunCheckpoint& c) {
  ArchiveWriter a;
  a.put(std::string(kMagic));
  const nlohmann::json header = {{"apibrm_version", APIBRM_VERSION}, {"config", c.config}, {"config_hash", c.config_hash}, {"step", c.step}};
  a.put(header.dump());
  a.put(c.learner);
  a.put(c.recorder);
  const fs::path p = checkpoint_path(out);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  write_file_atomic(p, a.bytes());
}

RunCheckpoint read_checkpoint(const fs::path& out) {
  const fs::path p = checkpoint_path(out);
  if (!fs::exists(p)) throw InputError(p.string() + ": no checkpoint (was the run started with checkpoint.every_steps or checkpoint.every_s?)");
  const std::string bytes = read_file(p);
  ArchiveReader a(bytes, p.string());
  if (a.get_string() != kMagic) throw InputError(p.string() + ": not an apibrm run checkpoint");
  const nlohmann::json header = nlohmann::json::parse(a.get_string(), nullptr, false);
  if (!header.is_object() || !header.contains("config")) throw InputError(p.string() + ": damaged checkpoint header");
  if (header.value("apibrm_version", "") != APIBRM_VERSION)
    throw InputError(p.string() + ": written by apibrm " + header.value("apibrm_version", "?") + ", this is " + APIBRM_VERSION);
  RunCheckpoint c;
  c.config = header["config"];
  c.config_hash = header.value("config_hash", "");
  c.step = header.value("step", 0L);
  c.learner = a.get_string();
  c.recorder = a.get_string();
  a.finish();
  return c;
}

std::string checkpoint_config_hash(const fs::path& out) {
  try {
    return read_checkpoint(out).config_hash;
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace apibrm::experiments
