#include "core/svr/settings.h"

#include <cmath>

#include "core/error.h"
#include "core/names.h"

namespace apibrm::svr {

void ProblemSettings::validate() const {
  require(epsilon >= 0.0 && std::isfinite(epsilon), "svr.epsilon", epsilon, ">= 0 and finite");
}

void SmoSettings::validate() const {
  require(tolerance > 0.0 && std::isfinite(tolerance), "svr.tolerance", tolerance, "> 0");
  require(max_iterations >= 0, "svr.max_iterations", static_cast<double>(max_iterations), ">= 0");
  require(polish_after >= 0, "polish_after", static_cast<double>(polish_after), ">= 0");
  require(polish_every >= 1, "polish_every", static_cast<double>(polish_every), ">= 1");
}

void IncrementalSettings::validate() const {
  require(refactor_every >= 1, "svr.refactor_every", static_cast<double>(refactor_every), ">= 1");
  require(kkt_tolerance > 0.0, "svr.kkt_tolerance", kkt_tolerance, "> 0");
  require(max_path_steps >= 0, "max_path_steps", static_cast<double>(max_path_steps), ">= 0");
}

void DecompositionSettings::validate() const {
  require(tolerance > 0.0 && std::isfinite(tolerance), "online.tolerance", tolerance, "> 0");
  require(max_working >= 2, "online.max_working", static_cast<double>(max_working), ">= 2");
  require(max_rounds >= 1, "online.max_rounds", static_cast<double>(max_rounds), ">= 1");
}

void PrimalSettings::validate(double epsilon) const {
  const double d = delta_for(epsilon);
  require(d > epsilon && !std::isnan(d), "svr.delta", d, "> svr.epsilon (may be inf)");
  require(tolerance > 0.0 && std::isfinite(tolerance), "svr.tolerance", tolerance, "> 0");
  require(max_iterations >= 1, "svr.max_iterations", static_cast<double>(max_iterations), ">= 1");
}

namespace {
constexpr NameTable<LandmarkRule, 2> kLandmarkRules{{{LandmarkRule::arrival, "arrival"}, {LandmarkRule::reselect, "reselect"}}};
}  // namespace

LandmarkRule parse_landmark_rule(const std::string& name) { return parse_name(kLandmarkRules, name, "online.landmarks"); }

std::string to_string(LandmarkRule r) { return name_of(kLandmarkRules, r); }

void LowRankSettings::validate(double epsilon) const {
  require(rank >= 1 && rank <= 100000, "online.rank", static_cast<double>(rank), "in [1, 100000]");
  require(pivot_tolerance > 0.0 && pivot_tolerance < 1.0, "online.rank_tolerance", pivot_tolerance, "in (0, 1)");
  primal.validate(epsilon);
}

}  // namespace apibrm::svr
