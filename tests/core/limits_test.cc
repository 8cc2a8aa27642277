// The stated size limits (core/limits.h, docs/REFERENCE.md "Errors, limits and fuzzing"): a size claimed by a file, a config key or
// a flag beyond them is refused with an error naming it, before anything of that size is allocated.
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/config.h"
#include "core/checkpoint.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/svr/libsvm_format.h"

namespace apibrm {
namespace {

constexpr std::int64_t k2To40 = std::int64_t{1} << 40;

std::string write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("apibrm-limits-" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(Limits, CheckpointClaimingTwoToTheFortyRowsIsRefused) {
  ArchiveWriter w;
  w.put(k2To40);                // rows
  w.put(std::int64_t{3});       // cols
  w.put(1.0);                   // one double where 3·2⁴⁰ are claimed
  const std::string bytes = w.bytes();
  ArchiveReader r(bytes, "run.checkpoint");
  EXPECT_THROW(r.get_matrix(), InputError);
  ArchiveWriter v;
  v.put(static_cast<std::uint64_t>(k2To40));
  const std::string vb = v.bytes();
  ArchiveReader rv(vb, "run.checkpoint");
  EXPECT_THROW(rv.get_vector<double>(), InputError);
}

TEST(Limits, LibsvmFeatureIndexOfTwoToTheFortyIsRefused) {
  const std::string path = write("index.txt", "1 1:0.5\n2 1099511627776:1\n");
  try {
    svr::read_libsvm(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: invalid feature index '1099511627776'"), std::string::npos) << e.what();
  }
}

TEST(Limits, DenseFeaturesBeyondTheLimitAreRefusedBeforeAllocating) {
  svr::LibsvmData d;
  d.rows.resize(2000);
  d.max_index = static_cast<int>(limits::kMaxDimension);  // 2·10⁹ entries, 16 GB
  EXPECT_THROW(svr::dense_features(d), InputError);
}

TEST(Limits, PrecomputedKernelChecksEveryLineBeforeAllocating) {
  svr::LibsvmData d;
  d.rows.assign(200000, {{0, 1.0}});  // 200 000 lines claim a 4·10¹⁰-entry kernel but hold none
  EXPECT_THROW(svr::precomputed_kernel(d, "k.txt"), InputError);
}

TEST(Limits, IntegerConfigKeyBeyondTheLimitNamesTheKey) {
  Config c = Config::defaults();
  try {
    c.set("sampling.episodes=1099511627776");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sampling.episodes: must be at most 1e9", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(c.set("sampling.episodes=1000000000"));
}

}  // namespace
}  // namespace apibrm
