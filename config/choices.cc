#include "config/choices.h"

#include "config/baseline_options.h"
#include "config/learner_options.h"
#include "config/option_fields.h"

namespace apibrm {

void check_choices(const Config& c) {
  (void)experiment_method(c);
  (void)parse_algorithm(c.string("experiment.algorithm"));
  // Reading the tables parses each choice; ranges are checked when a learner's options are built.
  ApiBrmOptions api;
  for (const auto& f : api_fields()) f.read(c, api);
  PolicyEvaluationSettings evaluation;
  for (const auto& f : evaluation_fields()) f.read(c, evaluation);
  OnlineOptions online;
  for (const auto& f : online_fields()) f.read(c, online);
}

}  // namespace apibrm
