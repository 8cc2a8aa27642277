#include "experiments/saved_q.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "config/baseline_options.h"
#include "config/choices.h"
#include "core/error.h"
#include "core/rl/baselines/fitted_q.h"
#include "core/rl/baselines/linear_basis.h"
#include "core/rl/result_columns.h"
#include "experiments/baseline_tables.h"
#include "experiments/model_file.h"
#include "experiments/run_results.h"
#include "experiments/transitions_csv.h"

namespace apibrm::experiments {

namespace {

nlohmann::json parse(const std::string& path) {
  require_file(path, "the model");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the model");
  try {
    nlohmann::json m = nlohmann::json::parse(in);
    if (m.is_object()) return m;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not a JSON model (" + std::string(e.what()) + ")");
  }
  throw InputError(path + ": not a JSON model (not an object)");
}

// The config, setup and run fields every format records; the config hash is checked.
SavedQ common(const std::string& path, const nlohmann::json& m) {
  if (m.value("format_version", 0) != kModelFormatVersion)
    throw InputError(path + ": model format version " + std::to_string(m.value("format_version", 0)) + ", this apibrm reads " +
                     std::to_string(kModelFormatVersion));
  SavedQ s{Config::from_json(m.at("config"), path), {}, nullptr, m.value(result_fields().algorithm.name, std::string()), m.value(result_docs().seed.name, 0L),
           m.value("evaluation_point", 0L)};
  check_choices(s.config);
  if (s.config.hash() != m.value(result_docs().config_hash.name, std::string()))
    throw InputError(path + ": the config hash does not match its config (edited or corrupt)");
  if (m.value("domain", std::string()) != s.config.string("domain.name"))
    throw InputError(path + ": the model's domain is not its config's domain.name");
  s.setup = make_setup(s.config);
  return s;
}

SavedQ linear(const std::string& path, const nlohmann::json& m) {
  SavedQ s = common(path, m);
  LinearBasis basis = linear_basis(s.config, *s.setup.domain);
  if (basis.state_basis().describe() != m.value("basis", std::string()))
    throw InputError(path + ": the basis of its config is " + basis.state_basis().describe() + ", the file records " + m.value("basis", std::string()));
  const auto w = m.at("weights").get<std::vector<double>>();
  for (double x : w)
    if (!std::isfinite(x)) throw InputError(path + ": weights hold a value that is not a finite number");
  if (static_cast<Index>(w.size()) != basis.size())
    throw InputError(path + ": " + std::to_string(w.size()) + " weights for a basis of " + std::to_string(basis.size()));
  s.q = std::make_shared<LinearQFunction>(std::move(basis), Eigen::Map<const Vector>(w.data(), static_cast<Index>(w.size())));
  return s;
}

SavedQ trees(const std::string& path, const nlohmann::json& m) {
  SavedQ s = common(path, m);
  const std::filesystem::path data_path = std::filesystem::path(path).parent_path() / "transitions.csv";
  if (!std::filesystem::exists(data_path))
    throw InputError(path + ": its trees are re-grown from " + data_path.string() + ", which does not exist");
  const Domain& domain = *s.setup.domain;
  const Dataset data = read_transitions_csv(data_path.string(), domain);
  const FqiSettings settings = fqi_settings(s.config, domain.state_dim() + 1);
  const FqiResult r = fitted_q_iteration(data, domain.num_actions(), domain.discount(), settings, static_cast<std::uint64_t>(s.seed));
  const std::string& nodes = fqi_nodes_doc().name;
  if (r.q->trees().num_nodes() != m.value(nodes, -1L))
    throw InputError(path + ": the trees re-grown from " + data_path.string() + " have " + std::to_string(r.q->trees().num_nodes()) +
                     " nodes, the file records " + std::to_string(m.value(nodes, -1L)) + " (other data?)");
  s.q = r.q;
  return s;
}

SavedQ saved_q(const std::string& path) {
  const nlohmann::json m = parse(path);
  const std::string format = m.value("format", std::string());
  if (format == "apibrm-model") {
    SavedModel k = read_model(path);
    return {std::move(k.config), std::move(k.setup), k.q, "api_brm", k.seed, k.evaluation_point};
  }
  if (format == "apibrm-linear-model") return linear(path, m);
  if (format == "apibrm-fqi-model") return trees(path, m);
  throw InputError(path + ": not an apibrm model (format \"" + format + "\"; model.json, linear_model.json or fqi_model.json)");
}

}  // namespace

SavedQ read_saved_q(const std::string& path) {
  try {
    return saved_q(path);
  } catch (const nlohmann::json::exception& e) {  // a missing field or one of the wrong type
    throw InputError(path + ": not a model this apibrm wrote (" + std::string(e.what()) + ")");
  }
}

}  // namespace apibrm::experiments
