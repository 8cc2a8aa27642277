// Fuzz targets: the three model readers of experiments/saved_q.h. Built three times with
// APIBRM_MODEL_FILE the file name (model.json, linear_model.json, fqi_model.json), each with its own
// corpus; read_saved_q dispatches on the file's "format". fqi_model.json's trees are re-grown from
// the transitions.csv beside it: the target keeps the seed corpus' small data set there.
#include "experiments/model_file.h"
#include "experiments/saved_q.h"
#include "tests/fuzz/fuzz_input.h"

#ifndef APIBRM_MODEL_FILE
#error "APIBRM_MODEL_FILE: the model file's name"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
#ifdef APIBRM_FQI_DATA
  std::filesystem::copy_file(APIBRM_FQI_DATA, apibrm::fuzz::folder() / "transitions.csv",
                             std::filesystem::copy_options::overwrite_existing);
#endif
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace apibrm;
  const std::string path = fuzz::write_input(data, size, APIBRM_MODEL_FILE);
  fuzz::refused_or_read([&] { (void)experiments::read_saved_q(path); });
  return fuzz::refused_or_read([&] { (void)experiments::read_model(path); });
}
