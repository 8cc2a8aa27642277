// The corpus replay driver: a fuzz target built without libFuzzer (the release and asan presets),
// run by ctest over its committed corpus (tests/fuzz/corpus/TARGET/), so that every target keeps
// compiling and every input that once crashed stays a regression test — under ASan + UBSan in the
// asan preset. Usage: TARGET_replay FILE_OR_FOLDER ...; exit 0 when every input was handled.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace {

void replay(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  long inputs = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p)) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) replay(f), ++inputs;
    } else {
      replay(p), ++inputs;
    }
  }
  std::cout << argv[0] << ": " << inputs << " inputs replayed\n";
  return inputs > 0 ? 0 : 1;
}
