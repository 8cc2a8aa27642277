#include "config/config.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <toml++/toml.h>

#include "core/error.h"
#include "core/limits.h"

namespace apibrm {

namespace {

// The schema: every key of config_keys() (option_fields.cc) by name.
const std::map<std::string, const KeySpec*>& schema() {
  static const std::map<std::string, const KeySpec*> s = [] {
    std::map<std::string, const KeySpec*> m;
    for (const KeySpec& k : config_keys()) m[k.key] = &k;
    return m;
  }();
  return s;
}

std::string known_keys() {
  std::string out;
  for (const auto& [k, spec] : schema()) out += (out.empty() ? "" : ", ") + k;
  return out + ", domain.<parameter>";
}

// TOML node → ConfigValue, or nullopt for tables and mixed arrays.
std::optional<ConfigValue> convert(const toml::node& node) {
  if (auto b = node.as_boolean()) return ConfigValue(b->get());
  if (auto i = node.as_integer()) return ConfigValue(static_cast<double>(i->get()));
  if (auto f = node.as_floating_point()) return ConfigValue(f->get());
  if (auto s = node.as_string()) return ConfigValue(s->get());
  if (auto a = node.as_array()) {
    std::vector<double> v;
    for (const toml::node& e : *a) {
      if (auto i = e.as_integer()) v.push_back(static_cast<double>(i->get()));
      else if (auto f = e.as_floating_point()) v.push_back(f->get());
      else return std::nullopt;
    }
    return ConfigValue(std::move(v));
  }
  return std::nullopt;
}

// experiment.name names the folder runs/NAME-seedN: one plain name that stays inside runs/.
void check_run_name(const std::string& name, const std::string& at) {
  const bool plain = !name.empty() && name.size() <= 200 && name.front() != '.' &&
                     name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-+=") == std::string::npos;
  if (!plain)
    throw ConfigError("experiment.name = \"" + name + "\"" + at +
                      ": must be a folder name of letters, digits and . _ - + = (not starting with '.', at most 200 characters)");
}

}  // namespace

Config Config::defaults() {
  Config c;
  for (const auto& [k, spec] : schema()) c.values_[k] = spec->fallback;
  return c;
}

void Config::assign(const std::string& key, ConfigValue value, const std::string& where) {
  const std::string at = where.empty() ? "" : " (" + where + ")";
  auto it = schema().find(key);
  if (it == schema().end()) {
    if (key.rfind("domain.", 0) == 0 && key.size() > 7 && key.find('.', 7) == std::string::npos) {
      values_[key] = std::move(value);  // checked by the domain's factory
      return;
    }
    throw ConfigError(key + ": unknown configuration key" + at + "; known keys: " + known_keys());
  }
  const KeyType t = it->second->type;
  const bool ok = (t == KeyType::boolean && std::holds_alternative<bool>(value)) ||
                  ((t == KeyType::number || t == KeyType::integer) && std::holds_alternative<double>(value)) ||
                  (t == KeyType::string && std::holds_alternative<std::string>(value)) ||
                  (t == KeyType::list && std::holds_alternative<std::vector<double>>(value));
  if (!ok) throw ConfigError(key + ": must be " + type_name(t) + at);
  if (t == KeyType::integer) {
    const double v = std::get<double>(value);
    if (v != std::floor(v)) throw ConfigError(key + ": must be an integer" + at);
    if (std::abs(v) > static_cast<double>(limits::kMaxInteger))
      throw ConfigError(key + ": must be at most 1e9 in magnitude" + at + " (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  }
  if (t == KeyType::number && !std::isfinite(std::get<double>(value)))
    throw ConfigError(key + ": must be a finite number" + at);
  if (key == "experiment.name") check_run_name(std::get<std::string>(value), at);
  values_[key] = std::move(value);
}

Config Config::from_file(const std::string& path) {
  require_file(path, "the config, a TOML file");
  Config c = defaults();
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    if (src.begin.line == 0) throw InputError(path + ": cannot read file: " + std::string(e.description()));
    throw InputError(path + ":" + std::to_string(src.begin.line) + ": TOML syntax error: " + std::string(e.description()));
  }
  for (auto&& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    const toml::table* table = section_node.as_table();
    if (!table) {
      throw ConfigError(section + ": top-level keys are not allowed (" + path + ":" +
                        std::to_string(section_node.source().begin.line) + "); put it in a [section]");
    }
    for (auto&& [key, node] : *table) {
      const std::string full = section + "." + std::string(key.str());
      const std::string where = path + ":" + std::to_string(node.source().begin.line);
      auto v = convert(node);
      if (!v) throw ConfigError(full + ": unsupported value (" + where + "); use a number, boolean, string or array of numbers");
      c.assign(full, std::move(*v), where);
    }
  }
  return c;
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  ConfigValue value = text;
  try {
    toml::table t = toml::parse("v = " + text);
    if (auto v = convert(*t.get("v"))) value = *v;
  } catch (const toml::parse_error&) {
    // Not a TOML value: a bare string such as --set api.formulation=per_transition.
  }
  assign(key, std::move(value), "--set");
}

namespace {
template <class T>
const T& get_typed(const std::map<std::string, ConfigValue>& m, const std::string& key) {
  auto it = m.find(key);
  if (it == m.end()) throw ConfigError(key + ": missing configuration key");
  if (const T* v = std::get_if<T>(&it->second)) return *v;
  throw ConfigError(key + ": has the wrong type");
}
}  // namespace

double Config::number(const std::string& key) const { return get_typed<double>(values_, key); }
long Config::integer(const std::string& key) const {
  const double v = get_typed<double>(values_, key);
  if (v != std::floor(v)) throw ConfigError(key + ": must be an integer");
  return static_cast<long>(v);
}
bool Config::boolean(const std::string& key) const { return get_typed<bool>(values_, key); }
const std::string& Config::string(const std::string& key) const { return get_typed<std::string>(values_, key); }
const std::vector<double>& Config::list(const std::string& key) const {
  return get_typed<std::vector<double>>(values_, key);
}

DomainParams Config::domain_params() const {
  DomainParams p;
  for (const auto& [key, value] : values_) {
    if (key.rfind("domain.", 0) != 0 || key == "domain.name") continue;
    const std::string name = key.substr(7);
    if (const bool* b = std::get_if<bool>(&value)) p[name] = *b ? 1.0 : 0.0;
    else if (const double* d = std::get_if<double>(&value)) p[name] = *d;
    else if (const std::string* s = std::get_if<std::string>(&value)) p[name] = *s;
    else p[name] = std::get<std::vector<double>>(value);
  }
  return p;
}

Config Config::from_json(const nlohmann::json& j, const std::string& where) {
  Config c = defaults();
  if (!j.is_object()) throw InputError(where + ": the config must be an object of sections");
  for (const auto& [section, keys] : j.items()) {
    if (!keys.is_object()) throw InputError(where + ": config section " + section + " must be an object");
    for (const auto& [key, v] : keys.items()) {
      ConfigValue value;
      if (v.is_boolean()) value = v.get<bool>();
      else if (v.is_number()) value = v.get<double>();
      else if (v.is_string()) value = v.get<std::string>();
      else if (v.is_array()) value = v.get<std::vector<double>>();
      else throw InputError(where + ": config key " + section + "." + key + " has an unsupported value");
      c.assign(section + "." + key, std::move(value), where);
    }
  }
  return c;
}

std::string Config::hash() const {
  std::uint64_t h = 1469598103934665603ULL;
  // [checkpoint] changes no result: a run with checkpoints is the same run as one without.
  nlohmann::json j = to_json();
  j.erase("checkpoint");
  // A key that only one choice of another key reads is left out unless that choice is made, so
  // that adding a solver's key leaves every other run's hash (and a sweep's resume) as it was.
  struct Conditional {
    const char *section, *name, *when_section, *when_name, *when_value;
  };
  // Rows with the same key: the key is kept when any of their choices is made.
  static constexpr Conditional kConditional[] = {{"svr", "delta", "api", "solver", "primal"},
                                                 {"svr", "delta", "online", "solver", "low_rank"},
                                                 {"online", "rank", "online", "solver", "low_rank"},
                                                 {"online", "rank_tolerance", "online", "solver", "low_rank"},
                                                 {"svr", "delta", "api", "solver", "low_rank"},
                                                 {"online", "rank", "api", "solver", "low_rank"},
                                                 {"online", "rank_tolerance", "api", "solver", "low_rank"},
                                                 {"kernel", "b", "kernel", "type", "periodic"},
                                                 {"kernel", "terms", "kernel", "type", "periodic"}};
  auto chosen = [&](const Conditional& c) {
    const auto when = j.find(c.when_section);
    return when != j.end() && when->contains(c.when_name) && (*when)[c.when_name] == c.when_value;
  };
  for (const Conditional& c : kConditional) {
    bool keep = false;
    for (const Conditional& d : kConditional)
      if (std::string_view(d.section) == c.section && std::string_view(d.name) == c.name) keep = keep || chosen(d);
    if (!keep && j.contains(c.section)) j[c.section].erase(c.name);
  }
  // A key added after runs were recorded counts only away from its default (the behaviour before it
  // existed), and only where the key it refines is left above.
  struct Added {
    const char *section, *name;
    nlohmann::json fallback;
    const char* refines;
  };
  static const Added kAdded[] = {{"online", "landmarks", "arrival", "rank"}, {"kernel", "type", "rbf", "sigma"},
                                 {"sampling", "next_state_draws", 1.0, "steps"}, {"sampling", "next_state", "sampled", "steps"}};
  for (const Added& a : kAdded)
    if (j.contains(a.section) && j[a.section].contains(a.name) &&
        (j[a.section][a.name] == a.fallback || !j[a.section].contains(a.refines)))
      j[a.section].erase(a.name);
  for (const unsigned char ch : j.dump()) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json Config::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : values_) {
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
    std::visit([&](const auto& v) { j[section][name] = v; }, value);
  }
  return j;
}

}  // namespace apibrm
