#include "app/check_common.h"

#include <algorithm>
#include <cmath>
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

namespace {

// The header of a path CSV, and the index of each named column (InputError naming a missing one).
std::vector<std::string> read_header(const std::string& file, std::ifstream& in) {
  require_file(file, "a CSV of the path");
  if (!in) throw InputError(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file (needs a header row and one row per time step)");
  std::vector<std::string> header = split(line, ',');
  if (static_cast<long>(header.size()) > limits::kMaxDimension) throw InputError(file + ":1: more than 1e6 columns (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  return header;
}

size_t column_index(const std::string& file, const std::vector<std::string>& header, const std::string& name, const std::string& flag) {
  size_t c = 0;
  while (c < header.size() && header[c] != name) ++c;
  if (c == header.size()) throw InputError(file + ": no column '" + name + "' in the header" + (flag.empty() ? "" : " (" + flag + ")"));
  return c;
}

// The rows' cells of the picked columns, each a finite number.
Matrix read_rows(const std::string& file, std::ifstream& in, const std::vector<std::string>& header, const std::vector<size_t>& pick) {
  std::vector<std::vector<double>> rows;
  long lineno = 1;
  std::string line;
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

}  // namespace

Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns) {
  std::ifstream in(file);
  const std::vector<std::string> header = read_header(file, in);
  std::vector<size_t> pick;
  for (size_t c = 0; c < header.size(); ++c)
    if (columns.empty()) pick.push_back(c);
  for (const std::string& name : columns) pick.push_back(column_index(file, header, name, ""));
  return read_rows(file, in, header, pick);
}

SamplePath read_sample_path(const std::string& file, const std::vector<std::string>& columns, const std::string& episode_column) {
  std::ifstream in(file);
  const std::vector<std::string> header = read_header(file, in);
  SamplePath p;
  const std::string& episode = result_docs().episode.name;
  const bool has_default = std::find(header.begin(), header.end(), episode) != header.end();
  p.episode_column = episode_column == "none" ? "" : !episode_column.empty() ? episode_column : has_default ? episode : "";
  const bool has_draw = std::find(header.begin(), header.end(), result_docs().draw.name) != header.end();
  std::vector<size_t> pick;
  for (size_t c = 0; c < header.size(); ++c)
    if (columns.empty() && header[c] != p.episode_column && header[c] != episode && header[c] != result_docs().draw.name) pick.push_back(c);
  for (const std::string& name : columns) pick.push_back(column_index(file, header, name, "--columns"));
  if (pick.empty()) throw InputError(file + ": no column to estimate from (--columns)");
  const Index values = static_cast<Index>(pick.size());
  if (!p.episode_column.empty()) pick.push_back(column_index(file, header, p.episode_column, "--episode-column"));
  if (has_draw) pick.push_back(column_index(file, header, result_docs().draw.name, ""));
  const Matrix all = read_rows(file, in, header, pick);
  std::vector<Index> keep;  // the draw-0 rows: a further next state of the generative model is no step of the path
  for (Index t = 0; t < all.rows(); ++t)
    if (!has_draw || all(t, all.cols() - 1) == 0.0) keep.push_back(t);
  p.skipped_draws = all.rows() - static_cast<Index>(keep.size());
  p.values.resize(static_cast<Index>(keep.size()), values);
  for (size_t i = 0; i < keep.size(); ++i) {
    p.values.row(static_cast<Index>(i)) = all.row(keep[i]).head(values);
    if (!p.episode_column.empty()) p.episode.push_back(std::lround(all(keep[i], values)));
  }
  if (std::all_of(p.episode.begin(), p.episode.end(), [](long e) { return e == -1; }) && !p.episode.empty()) {
    p.episode.clear();  // every label −1: a file whose episodes are not known
    p.unknown_episodes = true;
  }
  return p;
}

}  // namespace apibrm::app
