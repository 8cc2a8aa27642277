// The plan of `apibrm sweep` (docs/REFERENCE.md, "apibrm sweep"): the grid, its cells, the runs and
// the selections.
//   --grid KEY=V1,V2,...   one axis; the values are TOML texts split at top-level commas (a value
//                          with a comma is quoted or bracketed: 'k="a,b"', 'k=[1,2],[3,4]').
//                          Several axes make a cartesian product, the first axis varying slowest.
//   cell                   one assignment of every axis; its folder name is "KEY=V+KEY=V".
//   run                    a cell × seed in a phase: screening (the --seeds, with --screen-set) or
//                          confirmation (the --confirm-seeds of a selected cell, without it). Its
//                          `apibrm run` arguments are CONFIG, then --set (the sweep's), the cell's
//                          keys, the screening sets, and --seed; cells share seeds (common random
//                          numbers).
//   selection              --select METRIC[:max|:min][/TIE[:max|:min]...][,METRIC<BOUND ...]: the
//                          cell with the best screening mean of METRIC (equal means: the best
//                          TIE, then the first cell in grid order) among the cells whose every
//                          screening run finished and whose constraint means hold.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config.h"

namespace apibrm::experiments {

struct GridAxis {
  std::string key;
  std::vector<std::string> values;  // TOML texts as given ("0.5", "\"absorbing\"")
};

// "svr.C=1,10,100" → {svr.C, {1, 10, 100}}; ConfigError naming --grid for an empty key or value.
GridAxis parse_grid(const std::string& text);

struct Cell {
  std::vector<std::pair<std::string, std::string>> assignment;  // (key, TOML text), in axis order
  std::string name;                                             // folder name, unique in the grid
  std::vector<std::string> sets() const;                        // "key=value" for Config::set
};

// The cartesian product, first axis slowest; ConfigError when a key appears on two axes or a
// value twice on one.
std::vector<Cell> grid_cells(const std::vector<GridAxis>& axes);

enum class Phase { screen, confirm };
const char* to_string(Phase p);

struct RunSpec {
  Phase phase = Phase::screen;
  size_t cell = 0;           // index into the cells
  long seed = 0;
  std::string folder;        // relative to the sweep's --out: "screen/CELL/seed-S"
  std::vector<std::string> sets;  // every --set of its apibrm run, in order
  std::string config_hash;   // of the resolved config: what its manifest.json records
};

struct SweepRequest {
  std::string config_path;                 // "" for the defaults
  std::vector<std::string> base_sets;      // --set
  std::vector<std::string> screen_sets;    // --screen-set: screening runs only
  std::vector<Cell> cells;
  std::vector<long> seeds, confirm_seeds;
};

// The resolved config of `apibrm run CONFIG --set ... --seed S`.
Config resolved_config(const std::string& config_path, const std::vector<std::string>& sets, long seed);
// Resolves and validates (domain, kernel, learner options) one run's config: ConfigError names the key.
Config checked_config(const std::string& config_path, const std::vector<std::string>& sets, long seed);

RunSpec make_run(const SweepRequest& q, Phase phase, size_t cell, long seed);
// Every cell × seed of the screening, cells in grid order, seeds in the given order.
std::vector<RunSpec> screening_runs(const SweepRequest& q);

struct Constraint {
  std::string metric;
  bool below = true;       // metric < bound (or <=) when below, > (>=) otherwise
  bool inclusive = false;
  double bound = 0.0;
  bool holds(double value) const;
  std::string text() const;  // "support_fraction_last<0.05"
};

struct Selection {
  std::string spec;        // as given
  std::string metric;
  bool maximize = true;
  std::vector<std::pair<std::string, bool>> ties;  // (metric, maximize) deciding equal means, in order
  std::vector<Constraint> constraints;
};

// "survived_fraction", "score:max", "trajectory_goal/score", "loss:min,support_fraction_last<0.05";
// ConfigError naming --select.
Selection parse_selection(const std::string& spec);

}  // namespace apibrm::experiments
