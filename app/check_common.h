// Pieces the `apibrm check` commands share: the manifest head, the output folder, a numeric CSV.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/flags.h"
#include "config/config.h"
#include "core/types.h"

namespace apibrm::app {

// {"apibrm_version", "command": "check NAME"}, and "config" when a config is given.
nlohmann::json check_manifest(const std::string& name, const Config* config = nullptr);

// Writes `files` and manifest.json (its "files" set to their names) atomically into --out, or into
// the first free runs/<default_name>. Returns "DIR/ (name, ..., manifest.json)".
std::string write_check_folder(const Args& args, const std::string& default_name,
                               const std::vector<std::pair<std::string, std::string>>& files, nlohmann::json manifest);

// Tries --out before a check computes (check rate can take hours): the RunFolder that would write
// it is made and dropped, so an existing, unwritable or misnamed folder fails first.
void probe_check_folder(const Args& args);

// A numeric CSV with a header row; `columns` selects by name (all columns when empty). InputError
// names the file, line and column of a bad cell (episode labels too: they must be numbers).
Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns);

// A sample path for check mixing: the values of `columns` (default: every column but the episode and
// draw columns), their rows' episode labels, from episode_column ("" : the column `episode` when the
// header has it; "none": no episodes; else that column, InputError naming --episode-column when
// missing). A file with a `draw` column (transitions.csv) gives its draw-0 rows only: the further
// next states of sampling.next_state_draws are not steps of the path. Labels all −1 (a
// transitions.csv read from a file without episodes) are no episodes (unknown_episodes).
struct SamplePath {
  Matrix values;
  std::vector<long> episode;  // one per row of values, or empty
  std::string episode_column;
  long skipped_draws = 0;
  bool unknown_episodes = false;
};
SamplePath read_sample_path(const std::string& file, const std::vector<std::string>& columns, const std::string& episode_column);

}  // namespace apibrm::app
