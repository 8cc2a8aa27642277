// Fuzz target: transitions.csv (experiments/transitions_csv.h), read as the data set of a run
// (sampling.transitions = PATH) of a finite and of a continuous domain.
#include "config/config.h"
#include "config/setup.h"
#include "experiments/transitions_csv.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const apibrm::Setup& setup(const char* domain) {
  static std::map<std::string, apibrm::Setup> setups;
  auto it = setups.find(domain);
  if (it == setups.end()) {
    apibrm::Config c = apibrm::Config::defaults();
    c.set(std::string("domain.name=") + domain);
    it = setups.emplace(domain, apibrm::make_setup(c)).first;
  }
  return it->second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace apibrm;
  const std::string path = fuzz::write_input(data, size, "transitions.csv");
  fuzz::refused_or_read([&] { (void)experiments::read_transitions_csv(path, *setup("chain_walk").domain); });
  return fuzz::refused_or_read([&] { (void)experiments::read_transitions_csv(path, *setup("pendulum").domain); });
}
