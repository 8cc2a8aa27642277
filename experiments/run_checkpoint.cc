#include "experiments/run_checkpoint.h"

#include <boost/crc.hpp>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/checkpoint.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "experiments/durable_io.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {

// The file: the magic line, the body's size (8 bytes), the body, and the CRC-32C of everything
// before it (4 bytes). The checksum is checked before any field of the body is read.
const std::string kMagic = "apibrm run checkpoint 2\n";

std::uint32_t crc32c(const char* data, size_t n) {
  boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;
  crc.process_bytes(data, n);
  return crc.checksum();
}

std::string sealed(const std::string& body) {
  std::string file = kMagic;
  const std::uint64_t size = body.size();
  file.append(reinterpret_cast<const char*>(&size), sizeof size);
  file.append(body);
  const std::uint32_t crc = crc32c(file.data(), file.size());
  file.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  return file;
}

// The body of a sealed file; InputError naming the file unless its size and checksum hold.
std::string unsealed(const std::string& file, const std::string& where) {
  if (file.compare(0, kMagic.size(), kMagic) != 0) throw InputError(where + ": not an apibrm run checkpoint (of this format)");
  std::uint64_t size = 0;
  if (file.size() < kMagic.size() + sizeof size + 4) throw InputError(where + ": damaged checkpoint (truncated)");
  std::memcpy(&size, file.data() + kMagic.size(), sizeof size);
  if (size != file.size() - kMagic.size() - sizeof size - 4) throw InputError(where + ": damaged checkpoint (truncated or extended)");
  std::uint32_t stored = 0;
  std::memcpy(&stored, file.data() + file.size() - 4, 4);
  if (crc32c(file.data(), file.size() - 4) != stored) throw InputError(where + ": damaged checkpoint (checksum mismatch)");
  return file.substr(kMagic.size() + sizeof size, static_cast<size_t>(size));
}

}  // namespace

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
  const nlohmann::json header = {{"apibrm_version", APIBRM_VERSION}, {"config", c.config}, {result_docs().config_hash.name, c.config_hash}, {result_docs().step.name, c.step}};
  a.put(header.dump());
  a.put(c.learner);
  a.put(c.recorder);
  const fs::path p = checkpoint_path(out);
  if (p.has_parent_path()) io::make_folder(p.parent_path(), true);
  write_file_atomic(p, sealed(a.bytes()));
}

RunCheckpoint read_checkpoint(const fs::path& out) {
  const fs::path p = checkpoint_path(out);
  if (!fs::exists(p)) throw MissingFileError(p.string() + ": no checkpoint (was the run started with checkpoint.every_steps or checkpoint.every_s?)");
  require_file(p.string(), "a run checkpoint");
  return parse_checkpoint(read_file(p), p.string());
}

RunCheckpoint parse_checkpoint(const std::string& file, const std::string& where) {
  const std::string bytes = unsealed(file, where);
  ArchiveReader a(bytes, where);
  const nlohmann::json header = nlohmann::json::parse(a.get_string(), nullptr, false);
  if (!header.is_object() || !header.contains("config")) throw InputError(where + ": damaged checkpoint header");
  if (header.value("apibrm_version", "") != APIBRM_VERSION)
    throw InputError(where + ": written by apibrm " + header.value("apibrm_version", "?") + ", this is " + APIBRM_VERSION);
  RunCheckpoint c;
  c.config = header["config"];
  c.config_hash = header.value(result_docs().config_hash.name, "");
  c.step = header.value(result_docs().step.name, 0L);
  c.learner = a.get_string();
  c.recorder = a.get_string();
  a.finish();
  return c;
}

CheckpointStatus checkpoint_status(const fs::path& out) {
  CheckpointStatus s;
  std::error_code ec;
  if (!fs::exists(checkpoint_path(out), ec)) return s;
  s.present = true;
  try {
    s.config_hash = read_checkpoint(out).config_hash;
  } catch (const InputError& e) {
    s.damage = e.what();
  }
  return s;
}

fs::path set_aside_checkpoint(const fs::path& out) {
  const fs::path from = checkpoint_path(out);
  const fs::path to = from.string() + ".damaged";
  io::rename_synced(from, to);
  return to;
}

void check_checkpoint_name(const fs::path& out) {
  const std::string name = checkpoint_path(out).filename().string();
  if (name.size() > NAME_MAX)
    throw ConfigError("--out " + out.filename().string().substr(0, 40) + "...: with checkpoints on, the folder's name may have at most " +
                      std::to_string(NAME_MAX - 11) + " bytes (its checkpoint file NAME.checkpoint must fit NAME_MAX)");
}

}  // namespace apibrm::experiments
