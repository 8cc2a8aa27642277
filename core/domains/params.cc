#include "core/domains/params.h"

#include <algorithm>

#include "core/error.h"

namespace apibrm {

namespace {
template <class T>
const T* typed(const DomainParams& p, const std::string& key, const char* type_name) {
  auto it = p.find(key);
  if (it == p.end()) return nullptr;
  if (const T* v = std::get_if<T>(&it->second)) return v;
  throw ConfigError("domain." + key + ": must be " + type_name);
}
}  // namespace

double param_number(const DomainParams& p, const std::string& key, double fallback) {
  const double* v = typed<double>(p, key, "a number");
  return v ? *v : fallback;
}

std::string param_string(const DomainParams& p, const std::string& key, const std::string& fallback) {
  const std::string* v = typed<std::string>(p, key, "a string");
  return v ? *v : fallback;
}

std::vector<double> param_list(const DomainParams& p, const std::string& key, const std::vector<double>& fallback) {
  const std::vector<double>* v = typed<std::vector<double>>(p, key, "an array of numbers");
  return v ? *v : fallback;
}

bool param_flag(const DomainParams& p, const std::string& key, bool fallback) {
  const double v = param_number(p, key, fallback ? 1.0 : 0.0);
  require(v == 0 || v == 1, "domain." + key, v, "0 or 1");
  return v == 1;
}

void reject_unknown(const DomainParams& p, const std::vector<std::string>& known, const std::string& domain) {
  for (const auto& [key, value] : p) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw ConfigError("domain." + key + ": unknown parameter of " + domain + " (known: " + list + ")");
    }
  }
}

}  // namespace apibrm
