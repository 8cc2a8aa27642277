// app/exit_codes: every kind of exception through the command line's face, with the exit code
// and the line core/error.h promises (Python's face: tests/python/test_errors.py).
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "app/exit_codes.h"
#include "core/error.h"
#include "core/interrupt.h"

namespace apibrm::app {
namespace {

template <class E>
std::pair<int, std::string> reported(const E& e) {
  std::ostringstream err;
  const int code = report_error(std::make_exception_ptr(e), err);
  return {code, err.str()};
}

TEST(ExitCodes, EveryKindOfException) {
  EXPECT_EQ(reported(ConfigError("svr.C = -1: must be > 0")), std::make_pair(2, std::string("apibrm: svr.C = -1: must be > 0\n")));
  EXPECT_EQ(reported(ConfigError::option("max_lag", " = 0: must be >= 1")).second, "apibrm: --max-lag = 0: must be >= 1\n");
  EXPECT_EQ(reported(InputError("x.csv:3: not a number")).first, 2);
  EXPECT_EQ(reported(MissingFileError("x.csv: no such file")).first, 2);
  EXPECT_EQ(reported(std::filesystem::filesystem_error("mkdir", std::filesystem::path("/x"), std::make_error_code(std::errc::read_only_file_system))).first, 2);
  EXPECT_EQ(reported(NumericalError("step 5")), std::make_pair(1, std::string("apibrm: numerical failure: step 5\n")));
  EXPECT_EQ(reported(std::bad_alloc()), std::make_pair(1, std::string("apibrm: out of memory\n")));
  EXPECT_EQ(reported(Interrupted(15, "stopped")).first, 143);
  EXPECT_EQ(reported(std::logic_error("broken")), std::make_pair(1, std::string("apibrm: internal error: broken\n")));
  EXPECT_EQ(reported(std::runtime_error("other")).first, 1);
  EXPECT_EQ(reported(42).second, "apibrm: internal error: an exception of unknown type\n");
}

TEST(ExitCodes, UserErrorsAreNotLogicErrors) {
  // std::logic_error is reserved for our bugs: no user-input error may be caught as one.
  EXPECT_FALSE((std::is_base_of_v<std::logic_error, ConfigError>));
  EXPECT_FALSE((std::is_base_of_v<std::logic_error, InputError>));
  EXPECT_TRUE((std::is_base_of_v<UserError, MissingFileError>));
  EXPECT_EQ(ConfigError::option("max_lag", " = 0: must be >= 1").in_python(), "max_lag = 0: must be >= 1");
  EXPECT_EQ(ConfigError("svr.C = -1").in_python(), "svr.C = -1");
}

}  // namespace
}  // namespace apibrm::app
