#include "app/flags.h"

#include "core/limits.h"

#include <cmath>
#include <cstdlib>

#include <boost/program_options.hpp>

#include "core/error.h"

namespace po = boost::program_options;

namespace apibrm::app {

namespace {
// Boost names options without the leading "--".
std::string bare(const std::string& flag) { return flag.substr(2); }

po::options_description describe(const std::vector<Flag>& flags) {
  po::options_description d;
  d.add_options()("help", po::bool_switch());
  for (const Flag& f : flags) {
    if (f.value.empty()) d.add_options()(bare(f.name).c_str(), po::bool_switch());
    else d.add_options()(bare(f.name).c_str(), po::value<std::vector<std::string>>()->composing());
  }
  d.add_options()("positional", po::value<std::vector<std::string>>()->composing());
  return d;
}
}  // namespace

Args::Args(const std::string& command, const std::vector<Flag>& flags, const std::string& positional,
           const std::vector<std::string>& args)
    : command_(command), flags_(flags), raw_(args) {
  const po::options_description d = describe(flags);
  po::positional_options_description p;
  p.add("positional", -1);
  // Long flags only, "--flag value" or "--flag=value", no abbreviations: "-1.5:1.5" is a value.
  const int style = po::command_line_style::allow_long | po::command_line_style::long_allow_adjacent |
                    po::command_line_style::long_allow_next;
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(d).positional(p).style(style).run(), vm);
  } catch (const po::error& e) {
    throw ConfigError(command + ": " + e.what() + " (see apibrm help " + command + ")");
  }
  help_ = vm["help"].as<bool>();
  for (const Flag& f : flags) {
    if (!vm.count(bare(f.name))) continue;
    if (f.value.empty()) {
      if (vm[bare(f.name)].as<bool>()) values_[f.name] = {};
    } else {
      values_[f.name] = vm[bare(f.name)].as<std::vector<std::string>>();
    }
  }
  const std::vector<std::string> words =
      vm.count("positional") ? vm["positional"].as<std::vector<std::string>>() : std::vector<std::string>{};
  for (const std::string& w : words) {
    if (!w.empty() && w[0] == '-')
      throw ConfigError(w + ": unknown option of 'apibrm " + command + "' (see apibrm help " + command + ")");
    if (positional.empty() || !positional_.empty())
      throw ConfigError(w + ": unexpected argument of 'apibrm " + command + "'");
    positional_ = w;
  }
}

const Flag& Args::spec(const std::string& flag) const {
  for (const Flag& f : flags_)
    if (f.name == flag) return f;
  throw std::logic_error("apibrm " + command_ + ": no flag " + flag + " in its table");
}

bool Args::on(const std::string& flag) const {
  spec(flag);
  return given(flag);
}

std::string Args::text(const std::string& flag) const {
  const Flag& f = spec(flag);
  auto it = values_.find(flag);
  return it == values_.end() || it->second.empty() ? f.fallback : it->second.back();
}

long Args::integer(const std::string& flag) const { return parse_integer(flag, text(flag)); }

double Args::number(const std::string& flag) const {
  const std::string t = text(flag);
  return t.empty() ? std::nan("") : parse_number(flag, t);
}

std::vector<std::string> Args::all(const std::string& flag) const {
  spec(flag);
  auto it = values_.find(flag);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

long parse_integer(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || v != std::floor(v) || !std::isfinite(v))
    throw ConfigError(flag + " " + text + ": must be an integer");
  if (std::abs(v) > static_cast<double>(limits::kMaxInteger))
    throw ConfigError(flag + " " + text + ": must be at most 1e9 in magnitude (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  return static_cast<long>(v);
}

double parse_number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw ConfigError(flag + " " + text + ": must be a finite number");
  return v;
}

}  // namespace apibrm::app
