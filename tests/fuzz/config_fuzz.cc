// Fuzz target: the TOML config loader with `--set` (config/config.h), then what every command does
// with a config it read (app/config_flags.h config_of: the choices; make_setup: domain and kernel;
// the learners' and the baselines' option tables). Input: a TOML file, then optionally a line "%%"
// and one `--set` assignment per line.
#include <string>

#include "config/baseline_options.h"
#include "config/choices.h"
#include "config/config.h"
#include "config/evaluation_settings.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using namespace apibrm;

void read_config(const std::string& text) {
  const size_t split = text.find("\n%%\n");
  const std::string toml = text.substr(0, split);
  const std::string path = fuzz::write_input(reinterpret_cast<const std::uint8_t*>(toml.data()), toml.size(), "config.toml");
  Config c = Config::from_file(path);
  if (split != std::string::npos) {
    size_t at = split + 4;
    while (at <= text.size()) {
      const size_t end = std::min(text.find('\n', at), text.size());
      if (end > at) c.set(text.substr(at, end - at));
      at = end + 1;
    }
  }
  check_choices(c);
  const Setup setup = make_setup(c);
  const bool finite = setup.domain->tabular().has_value();
  (void)api_options(c, finite);
  (void)online_options(c, finite);
  (void)continuous_settings(c, *setup.domain);
  const Algorithm a = algorithm_of(c);
  (void)lspi_settings(c, a);
  (void)linear_basis(c, *setup.domain);
  (void)fqi_settings(c, setup.domain->state_dim() + 1);
  (void)q_learning_settings(c);
  (void)c.hash();
  (void)Config::from_json(c.to_json(), "to_json");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::refused_or_read([&] { read_config(std::string(reinterpret_cast<const char*>(data), size)); });
}
