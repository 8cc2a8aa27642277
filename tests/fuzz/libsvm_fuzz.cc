// Fuzz target: the LIBSVM data reader of `apibrm svr` (core/svr/libsvm_format.h), with what the
// command does next: the dense features, and the precomputed kernel of -t 4 when the rows are square.
#include "core/svr/libsvm_format.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace apibrm;
  const std::string path = fuzz::write_input(data, size, "data.libsvm");
  return fuzz::refused_or_read([&] {
    const svr::LibsvmData d = svr::read_libsvm(path);
    if (static_cast<double>(d.rows.size()) * d.max_index < 1e6) (void)svr::dense_features(d);
    (void)svr::precomputed_kernel(d, path);
  });
}
