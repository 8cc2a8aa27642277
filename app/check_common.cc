#include "app/check_common.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/limits.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/run_folder.h"

namespace apibrm::app {

nlohmann::json check_manifest(const std::string& name, const Config* config) {
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check " + name;
  if (config) {
    manifest["config"] = config->to_json();
    manifest[result_docs().config_hash.name] = config->hash();
  }
  return manifest;
}

std::string write_check_folder(const Args& args, const std::string& default_name,
                               const std::vector<std::pair<std::string, std::string>>& files, nlohmann::json manifest) {
  const std::string out = args.given("--out") ? args.text("--out") : "";
  const std::filesystem::path target =
      out.empty() ? experiments::RunFolder::first_free(std::filesystem::path("runs") / default_name) : experiments::output_path("--out", out);
  nlohmann::json names = nlohmann::json::array();
  std::string listing;
  for (const auto& [name, content] : files) {
    names.push_back(name);
    listing += name + ", ";
  }
  manifest["files"] = names;
  experiments::RunFolder folder(target, args.on("--overwrite"));
  for (const auto& [name, content] : files) folder.write(name, content);
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  return target.string() + "/ (" + listing + "manifest.json)";
}

void probe_check_folder(const Args& args) {
  if (!args.given("--out")) return;
  const experiments::RunFolder probe(experiments::output_path("--out", args.text("--out")), args.on("--overwrite"));
}

Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns) {
  require_file(file, "a CSV of the path");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file (needs a header row and one row per time step)");
  const std::vector<std::string> header = split(line, ',');
  if (static_cast<long>(header.size()) > limits::kMaxDimension) throw InputError(file + ":1: more than 1e6 columns (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  std::vector<size_t> pick;
  if (columns.empty()) {
    for (size_t c = 0; c < header.size(); ++c) pick.push_back(c);
  } else {
    for (const std::string& name : columns) {
      size_t c = 0;
      while (c < header.size() && header[c] != name) ++c;
      if (c == header.size()) throw InputError(file + ": no column '" + name + "' in the header");
      pick.push_back(c);
    }
  }
  std::vector<std::vector<double>> rows;
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (static_cast<long>(rows.size()) >= limits::kMaxSamples)
      throw InputError(file + ":" + std::to_string(lineno) + ": more than 1e8 rows (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
    const std::vector<std::string> cells = split(line, ',');
    std::vector<double> row;
    for (size_t c : pick) {
      if (c >= cells.size()) throw InputError(file + ":" + std::to_string(lineno) + ": has " + std::to_string(cells.size()) + " columns, the header " + std::to_string(header.size()));
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size() || !std::isfinite(v))
        throw InputError(file + ":" + std::to_string(lineno) + ": column '" + header[c] + "' = '" + cells[c] + "' is not a finite number");
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(file + ": no data rows");
  Matrix m(static_cast<Index>(rows.size()), static_cast<Index>(pick.size()));
  for (size_t t = 0; t < rows.size(); ++t)
    for (size_t c = 0; c < pick.size(); ++c) m(static_cast<Index>(t), static_cast<Index>(c)) = rows[t][c];
  return m;
}

}  // namespace apibrm::app
