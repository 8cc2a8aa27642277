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
// names the file, line and column of a bad cell.
Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns);

}  // namespace apibrm::app
