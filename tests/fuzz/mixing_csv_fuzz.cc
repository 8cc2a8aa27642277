// Fuzz target: the path CSV reader of `apibrm check mixing --input` (app/check_common.h), with every
// column and with a named one.
#include "app/check_common.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace apibrm;
  const std::string path = fuzz::write_input(data, size, "path.csv");
  fuzz::refused_or_read([&] { (void)app::read_path_csv(path, {}); });
  return fuzz::refused_or_read([&] { (void)app::read_path_csv(path, {"x"}); });
}
