// experiments/run_folder: paths normalised before use, a replaced folder old or complete new, a
// folder that is not an output folder never replaced, temporary names that fit NAME_MAX, stale
// temporaries of dead processes removed (the faults of every operation: tests/experiments/fault_test.py).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {
namespace {

namespace fs = std::filesystem;

TEST(OutputPath, DropsTrailingSeparatorsAndResolvesDots) {
  EXPECT_EQ(output_path("--out", "good/"), fs::path("good"));
  EXPECT_EQ(output_path("--out", "runs//x///"), fs::path("runs/x"));
  EXPECT_EQ(output_path("--out", "./a/../b"), fs::path("b"));
  EXPECT_EQ(output_path("--out", "/tmp/x/"), fs::path("/tmp/x"));
}

TEST(OutputPath, RefusesWhatNamesNoNewFolder) {
  for (const char* bad : {"", ".", "./", "..", "a/..", "/", "//"}) EXPECT_THROW(output_path("--out", bad), ConfigError) << bad;
  EXPECT_THROW(output_path("--out", std::string(256, 'n')), ConfigError);
  EXPECT_NO_THROW(output_path("--out", std::string(255, 'n')));
  std::string deep;
  while (deep.size() < 4096) deep += "a/";
  EXPECT_THROW(output_path("--out", deep), ConfigError);
}

TEST(HiddenTemp, FitsNameMaxForEveryLegalName) {
  const fs::path t = hidden_temp(fs::path("runs") / std::string(255, 'n'), "checkpoint.tmp");
  EXPECT_LE(t.filename().string().size(), 255u);
  EXPECT_EQ(t.parent_path(), fs::path("runs"));
  EXPECT_EQ(t.filename().string().rfind(".nnn", 0), 0u);
}

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("run_folder_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void make(const fs::path& target, const std::string& text, bool overwrite) {
    RunFolder f(target, overwrite);
    f.write("manifest.json", text);
    f.write("sub/a.csv", text);
    f.commit();
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

TEST_F(RunFolderTest, ReplacesAnOutputFolderWholeAndLeavesNothingBeside) {
  make(dir_ / "run", "old", false);
  EXPECT_THROW(make(dir_ / "run", "new", false), InputError);
  EXPECT_EQ(read_file(dir_ / "run" / "manifest.json"), "old");
  make(dir_ / "run", "new", true);
  EXPECT_EQ(read_file(dir_ / "run" / "manifest.json"), "new");
  EXPECT_EQ(read_file(dir_ / "run" / "sub" / "a.csv"), "new");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(RunFolderTest, NeverReplacesWhatIsNotAnOutputFolder) {
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "notes.txt") << "mine";
  EXPECT_THROW(RunFolder(dir_ / "mine", true), InputError);
  std::ofstream(dir_ / "file") << "file";
  EXPECT_THROW(RunFolder(dir_ / "file", true), InputError);
  EXPECT_EQ(read_file(dir_ / "mine" / "notes.txt"), "mine");
  fs::create_directories(dir_ / "empty");
  EXPECT_NO_THROW(make(dir_ / "empty", "x", true));  // an empty folder may be filled
}

TEST_F(RunFolderTest, AnUncommittedFolderLeavesTheTargetUntouched) {
  make(dir_ / "run", "old", false);
  {
    RunFolder f(dir_ / "run", true);
    f.write("manifest.json", "new");
  }  // destroyed before commit: a failed run
  EXPECT_EQ(read_file(dir_ / "run" / "manifest.json"), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"run"});
}

TEST_F(RunFolderTest, RemovesTheStaleTemporariesOfDeadProcessesOnly) {
  // pid 999999999 is above pid_max: no process has it.
  fs::create_directories(dir_ / ".run.tmp-999999999");
  std::ofstream(dir_ / ".run.checkpoint.tmp-999999999") << "x";
  const std::string mine = ".run.checkpoint.tmp-" + std::to_string(::getpid());  // a live process' (this one)
  std::ofstream(dir_ / mine) << "x";
  std::ofstream(dir_ / ".other.tmp-999999999") << "x";
  remove_stale_temps(dir_ / "run");
  EXPECT_EQ(entries(), (std::vector<std::string>{".other.tmp-999999999", mine}));
}

TEST(WriteFileAtomic, ReplacesTheFileWhole) {
  const fs::path p = fs::temp_directory_path() / ("write_file_atomic_" + std::to_string(::getpid()));
  write_file_atomic(p, "one");
  write_file_atomic(p, "two");
  EXPECT_EQ(read_file(p), "two");
  fs::remove(p);
  EXPECT_THROW(write_file_atomic(fs::path("/nonexistent-folder/x"), "x"), InputError);
}

}  // namespace
}  // namespace apibrm::experiments
