#include "config/evaluation_settings.h"

#include <algorithm>
#include <cmath>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/text.h"

namespace apibrm {

// A grid from three config lists, or the domain default when the first list is empty.
namespace {
std::vector<State> grid_of(const Config& c, const std::string& prefix, const std::string& low, const std::string& high,
                           const std::string& counts, const GridDefaults& fallback, int dim) {
  const bool given = !c.list(prefix + low).empty();
  for (const std::string& other : {high, counts})
    if (!given && !c.list(prefix + other).empty())
      throw ConfigError(prefix + other + ": given without " + prefix + low + " (set " + low + ", " + high + " and " + counts +
                        " together, or none for the domain's grid)");
  const auto& lo = given ? c.list(prefix + low) : fallback.low;
  const auto& hi = given ? c.list(prefix + high) : fallback.high;
  const auto& n = given ? c.list(prefix + counts) : fallback.counts;
  if (static_cast<int>(lo.size()) != dim || hi.size() != lo.size() || n.size() != lo.size())
    throw ConfigError(prefix + low + ", " + high + ", " + counts + ": need one entry each per state variable (" +
                      std::to_string(dim) + ")");
  double nodes = 1.0;
  for (const double k : n) {
    require(k >= 1 && k == std::floor(k), prefix + counts, k, "integers >= 1");
    nodes *= k;
  }
  if (nodes > static_cast<double>(limits::kMaxGridNodes))
    throw ConfigError(prefix + counts + ": a grid of " + fmt(nodes) + " points, more than 1e7 (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  return state_grid(lo, hi, n);
}


}  // namespace

ContinuousSettings continuous_settings(const Config& c, const Domain& domain) {
  const DomainSpec& spec = domain_spec(c.string("domain.name"));
  if (!spec.outputs)
    throw ConfigError("domain.name = \"" + spec.name + "\": no evaluation defaults; set evaluation.grid_low, grid_high, grid_counts");
  const OutputDefaults& d = *spec.outputs;
  ContinuousSettings s;
  s.eval.initial_states = grid_of(c, "evaluation.", "grid_low", "grid_high", "grid_counts", d.evaluation, domain.state_dim());
  const long runs = c.integer("evaluation.runs"), cap = c.integer("evaluation.max_steps");
  require(runs >= 0, "evaluation.runs", static_cast<double>(runs), ">= 0 (0: the domain default)");
  require(cap >= 0, "evaluation.max_steps", static_cast<double>(cap), ">= 0 (0: the domain default)");
  s.eval.runs_per_state = runs > 0 ? runs : d.runs;
  const double episodes = static_cast<double>(s.eval.runs_per_state) * static_cast<double>(s.eval.initial_states.size());
  if (episodes > static_cast<double>(limits::kMaxEpisodes))
    throw ConfigError("evaluation.runs = " + std::to_string(s.eval.runs_per_state) + ": " + fmt(episodes) +
                      " evaluation episodes (runs x grid points), more than 1e7 (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  s.eval.max_steps = cap > 0 ? cap : d.max_steps;
  s.eval.validate();
  s.slice = grid_of(c, "output.", "slice_low", "slice_high", "slice_counts", d.slice, domain.state_dim());
  s.snapshots = c.list("output.snapshot_times");
  for (double t : s.snapshots) require(t > 0 && std::isfinite(t), "output.snapshot_times", t, "> 0 seconds");
  std::sort(s.snapshots.begin(), s.snapshots.end());
  const auto& start = c.list("output.trajectory_start").empty() ? d.trajectory_start : c.list("output.trajectory_start");
  if (static_cast<int>(start.size()) != domain.state_dim())
    throw ConfigError("output.trajectory_start: needs one entry per state variable (" + std::to_string(domain.state_dim()) + ")");
  s.trajectory_start = Eigen::Map<const Vector>(start.data(), static_cast<Index>(start.size()));
  if (!s.trajectory_start.allFinite()) throw ConfigError("output.trajectory_start: entries must be finite");
  const long steps = c.integer("output.trajectory_steps");
  require(steps >= 0, "output.trajectory_steps", static_cast<double>(steps), ">= 0 (0: the domain default)");
  s.trajectory_steps = steps > 0 ? steps : d.trajectory_steps;
  return s;
}
}  // namespace apibrm
