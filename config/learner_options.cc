#include "config/learner_options.h"

#include "config/option_fields.h"
#include "config/setup.h"
#include "core/error.h"

namespace apibrm {

const std::string& experiment_method(const Config& c) {
  const std::string& method = c.string("experiment.method");
  if (method != "offline" && method != "online" && method != "growth")
    throw ConfigError("experiment.method = \"" + method +
                      "\": must be \"offline\" (Method-1), \"online\" (Method-2) or \"growth\" (Method-3)");
  return method;
}

ApiBrmOptions api_options(const Config& c, bool finite) {
  ApiBrmOptions o;
  for (const auto& f : api_fields()) f.read(c, o);
  for (const auto& f : evaluation_fields()) f.read(c, o.evaluation);
  // api.solver = low_rank reads the online learner's landmark keys and the primal's Δ.
  o.low_rank.rank = c.integer("online.rank");
  o.low_rank.pivot_tolerance = c.number("online.rank_tolerance");
  if (const double d = c.number("svr.delta"); d != 0.0) o.low_rank.primal.delta = d;
  o.evaluation.formulation = formulation_of(c, finite);
  o.validate();
  return o;
}

OnlineOptions online_options(const Config& c, bool finite) {
  OnlineOptions o;
  o.method = c.string("experiment.method") == "growth" ? OnlineMethod::growth : OnlineMethod::online;
  for (const auto& f : online_fields()) f.read(c, o);
  for (const auto& f : evaluation_fields()) f.read(c, o.evaluation);
  // svr.delta is an api field (the offline primal's); the low-rank solver reads the same Δ.
  if (const double d = c.number("svr.delta"); d != 0.0) o.low_rank.primal.delta = d;
  o.evaluation.formulation = formulation_of(c, finite);
  o.validate();
  return o;
}

}  // namespace apibrm
