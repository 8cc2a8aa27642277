#include "config/learner_options.h"

#include "config/option_fields.h"
#include "config/setup.h"
#include "core/names.h"
#include "core/error.h"

namespace apibrm {

namespace {
constexpr NameTable<Method, 3> kMethods{{{Method::offline, "offline", "Method-1"}, {Method::online, "online", "Method-2"}, {Method::growth, "growth", "Method-3"}}};
}  // namespace

Method parse_method(const std::string& name) { return parse_name(kMethods, name, "experiment.method"); }

std::string to_string(Method m) { return name_of(kMethods, m); }

Method experiment_method(const Config& c) { return parse_method(c.string("experiment.method")); }

// The low-rank solver's keys, read for online.solver and api.solver alike: online.rank and
// online.rank_tolerance, and Δ from svr.delta (an api field, the offline primal's; 0: ε + 10⁻³).
namespace {
void read_low_rank(const Config& c, svr::LowRankSettings& s) {
  s.rank = c.integer("online.rank");
  s.pivot_tolerance = c.number("online.rank_tolerance");
  s.landmarks = svr::parse_landmark_rule(c.string("online.landmarks"));
  if (const double d = c.number("svr.delta"); d != 0.0) s.primal.delta = d;
}
}  // namespace

ApiBrmOptions api_options(const Config& c, bool finite) {
  ApiBrmOptions o;
  for (const auto& f : api_fields()) f.read(c, o);
  for (const auto& f : evaluation_fields()) f.read(c, o.evaluation);
  read_low_rank(c, o.low_rank);
  o.evaluation.formulation = formulation_of(c, finite);
  o.validate();
  return o;
}

OnlineOptions online_options(const Config& c, bool finite) {
  OnlineOptions o;
  o.method = experiment_method(c) == Method::growth ? OnlineMethod::growth : OnlineMethod::online;
  for (const auto& f : online_fields()) f.read(c, o);
  for (const auto& f : evaluation_fields()) f.read(c, o.evaluation);
  read_low_rank(c, o.low_rank);
  o.evaluation.formulation = formulation_of(c, finite);
  if (o.evaluation.readings.next_term != NextStateTerm::sampled)
    throw ConfigError("sampling.next_state = \"expectation\": offline API-BRM only (experiment.method = offline, api.iterations = 1)");
  o.validate();
  return o;
}

}  // namespace apibrm
