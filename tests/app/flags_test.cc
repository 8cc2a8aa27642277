// The one flag parser (app/flags.h): defaults come from the table, values in both spellings,
// repeatable flags keep every value in order, values may start with '-', and unknown flags,
// missing values, stray words and bad numbers are ConfigErrors that name them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/flags.h"
#include "core/error.h"

namespace apibrm::app {
namespace {

const std::vector<Flag> kFlags = {{"--n-min", "N", "100", "smallest n"},
                                  {"--alpha", "A", "", "exponent"},
                                  {"--box", "LO:HI", "", "a box"},
                                  {"--set", "KEY=VALUE", "", "override", true},
                                  {"--overwrite", "", "", "replace"}};

std::string error_of(const std::vector<std::string>& args, const std::string& positional = "[CONFIG]") {
  try {
    Args a("check x", kFlags, positional, args);
    a.integer("--n-min");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Flags, DefaultsAndValues) {
  const Args none("check x", kFlags, "[CONFIG]", {});
  EXPECT_EQ(none.integer("--n-min"), 100);
  EXPECT_TRUE(std::isnan(none.number("--alpha")));
  EXPECT_FALSE(none.on("--overwrite"));
  EXPECT_FALSE(none.given("--n-min"));
  const Args a("check x", kFlags, "[CONFIG]",
               {"cfg.toml", "--n-min", "40", "--alpha=0.25", "--box", "-1.5:1.5,-12:12", "--set", "a=1", "--set=b=2", "--overwrite"});
  EXPECT_EQ(a.positional(), "cfg.toml");
  EXPECT_EQ(a.integer("--n-min"), 40);
  EXPECT_EQ(a.number("--alpha"), 0.25);
  EXPECT_EQ(a.text("--box"), "-1.5:1.5,-12:12");
  EXPECT_EQ(a.all("--set"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(a.on("--overwrite"));
  EXPECT_TRUE(Args("check x", kFlags, "", {"--help"}).help());
}

TEST(Flags, ErrorsNameWhatIsWrong) {
  EXPECT_NE(error_of({"--colour"}).find("--colour"), std::string::npos);
  EXPECT_NE(error_of({"--n-min"}).find("n-min"), std::string::npos);  // missing value
  EXPECT_NE(error_of({"--n-min", "1.5"}).find("--n-min 1.5: must be an integer"), std::string::npos);
  EXPECT_NE(error_of({"a.toml", "b.toml"}).find("b.toml: unexpected argument"), std::string::npos);
  EXPECT_NE(error_of({"extra"}, "").find("extra: unexpected argument"), std::string::npos);
  EXPECT_NE(error_of({"-h"}).find("-h: unknown option"), std::string::npos);
  EXPECT_NE(error_of({"--n-mi", "3"}).find("--n-mi"), std::string::npos);  // no abbreviations
  EXPECT_EQ(error_of({"--n-min", "7"}), "");
}

TEST(Flags, StrictNumbers) {
  EXPECT_EQ(parse_integer("--n", "12"), 12);
  EXPECT_THROW(parse_integer("--n", "12x"), ConfigError);
  EXPECT_THROW(parse_number("--x", "nan"), ConfigError);
  EXPECT_EQ(parse_number("--x", "-2.5e-3"), -2.5e-3);
}

}  // namespace
}  // namespace apibrm::app
