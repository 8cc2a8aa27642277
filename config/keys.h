// One configuration key as the schema knows it: its name, type, default and meaning. The list of
// every key (config_keys()) is assembled in config/option_fields.cc from the field tables of the
// option structs, so that each default is written once, in its struct.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace apibrm {

using ConfigValue = std::variant<bool, double, std::string, std::vector<double>>;

enum class KeyType { boolean, number, integer, string, list };
std::string type_name(KeyType t);  // "a number", "an integer", ...

struct KeySpec {
  std::string key;  // "svr.C"
  KeyType type;
  ConfigValue fallback;
  std::string meaning;
};

// Every key of a config file, in the order of docs/REFERENCE.md (by section).
const std::vector<KeySpec>& config_keys();
// A default as TOML text ("1", "0.01", "true", "\"auto\"", "[10, 50, 200]").
std::string toml_text(const ConfigValue& v);

}  // namespace apibrm
