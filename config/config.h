// Run configuration: a TOML file of [section] tables, flattened to "section.key" values and
// checked against the schema of known keys, types and defaults (config_keys() of keys.h; the
// thesis' chain-walk set-up of §5.5 when nothing is given). Keys under [domain] other than `name` are the domain's parameters
// and are checked by the domain itself. Every error is a ConfigError naming the key (or the file
// and line for TOML syntax errors).
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/keys.h"
#include "core/domains/params.h"

namespace apibrm {


class Config {
 public:
  // The schema's defaults: `apibrm run` with no config file.
  static Config defaults();
  // Defaults overridden by a TOML file; unknown keys and wrong types are errors.
  static Config from_file(const std::string& path);
  // `--set key=value`: value in TOML syntax (4, 0.5, true, "text", [1, 2]); a bare word is a string.
  void set(const std::string& assignment);

  double number(const std::string& key) const;
  long integer(const std::string& key) const;  // checks the value is integral
  bool boolean(const std::string& key) const;
  const std::string& string(const std::string& key) const;
  const std::vector<double>& list(const std::string& key) const;
  bool has(const std::string& key) const { return values_.count(key) > 0; }

  DomainParams domain_params() const;
  nlohmann::json to_json() const;  // {"section": {"key": value}}
  // The inverse of to_json (a saved model's config); unknown keys and wrong types are ConfigErrors.
  static Config from_json(const nlohmann::json& j, const std::string& where);
  // FNV-1a 64 of to_json().dump() without the [checkpoint] section (it changes no result), as 16
  // hex digits: the same resolved config, the same hash.
  std::string hash() const;

 private:
  void assign(const std::string& key, ConfigValue value, const std::string& where);
  std::map<std::string, ConfigValue> values_;
};

}  // namespace apibrm
