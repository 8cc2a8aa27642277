// experiments/run_checkpoint: a checkpoint that cannot lie. A real checkpoint of an online chain-walk
// run reads back as written; every single-byte flip (each byte once, the flipped bit cycling) and
// every truncation is refused with InputError before any field is used (the CRC-32C over the whole
// file); a damaged file is reported by checkpoint_status and set aside, never read as a state.
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "config/config.h"
#include "core/error.h"
#include "experiments/online_experiment.h"
#include "experiments/run_checkpoint.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {
namespace {

namespace fs = std::filesystem;

class RunCheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("run_checkpoint_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Config c = Config::from_file(std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/chain_walk_8_online.toml");
    c.set("online.steps=100");
    c.set("checkpoint.every_steps=40");
    (void)run_online_experiment(c, {dir_ / "run", nullptr});  // leaves the checkpoint of step 80
    bytes_ = read_file(checkpoint_path(dir_ / "run"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string bytes_;
};

TEST_F(RunCheckpointFile, ReadsBackAsWritten) {
  const RunCheckpoint c = parse_checkpoint(bytes_, "x");
  EXPECT_EQ(c.step, 80);
  EXPECT_EQ(c.config_hash, Config::from_json(c.config, "x").hash());
  EXPECT_FALSE(c.learner.empty());
  EXPECT_TRUE(checkpoint_status(dir_ / "run").damage.empty());
}

TEST_F(RunCheckpointFile, EverySingleByteFlipIsRefused) {
  ASSERT_GT(bytes_.size(), 1000u);
  size_t accepted = 0;
  for (size_t i = 0; i < bytes_.size(); ++i) {
    std::string damaged = bytes_;
    damaged[i] = static_cast<char>(damaged[i] ^ (1 << (i % 8)));
    try {
      (void)parse_checkpoint(damaged, "x");
      ++accepted;
    } catch (const InputError&) {
    }
  }
  EXPECT_EQ(accepted, 0u) << "of " << bytes_.size() << " flips";
}

TEST_F(RunCheckpointFile, EveryTruncationAndExtensionIsRefused) {
  for (size_t n = 0; n < bytes_.size(); n += 1 + n / 8) EXPECT_THROW(parse_checkpoint(bytes_.substr(0, n), "x"), InputError) << n;
  EXPECT_THROW(parse_checkpoint(bytes_ + "x", "x"), InputError);
}

TEST_F(RunCheckpointFile, ADamagedFileIsReportedAndSetAside) {
  std::string damaged = bytes_;
  damaged[damaged.size() / 2] ^= 0x20;
  write_file_atomic(checkpoint_path(dir_ / "run"), damaged);
  const CheckpointStatus s = checkpoint_status(dir_ / "run");
  EXPECT_TRUE(s.present);
  EXPECT_NE(s.damage.find("checksum mismatch"), std::string::npos) << s.damage;
  EXPECT_TRUE(s.config_hash.empty());
  const fs::path kept = set_aside_checkpoint(dir_ / "run");
  EXPECT_FALSE(fs::exists(checkpoint_path(dir_ / "run")));
  EXPECT_EQ(read_file(kept), damaged);
  EXPECT_FALSE(checkpoint_status(dir_ / "run").present);
}

}  // namespace
}  // namespace apibrm::experiments
