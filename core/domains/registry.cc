#include "core/domains/registry.h"

#include <algorithm>

#include "core/domains/domain_spec.h"
#include "core/domains/domain_table.h"  // generated from core/CMakeLists.txt: APIBRM_DOMAIN_SPECS
#include "core/error.h"

namespace apibrm {

const std::vector<DomainSpec>& domain_specs() {
  static const std::vector<DomainSpec> table = [] {
    std::vector<DomainSpec> t = generated_domain_specs();
    std::sort(t.begin(), t.end(), [](const DomainSpec& a, const DomainSpec& b) { return a.name < b.name; });
    return t;
  }();
  return table;
}

const DomainSpec& domain_spec(const std::string& name) {
  for (const DomainSpec& s : domain_specs())
    if (s.name == name) return s;
  std::string list;
  for (const auto& n : domain_names()) list += (list.empty() ? "" : ", ") + n;
  throw ConfigError("domain.name = \"" + name + "\": unknown domain (known: " + list + ")");
}

std::unique_ptr<Domain> make_domain(const std::string& name, const DomainParams& params) {
  const DomainSpec& spec = domain_spec(name);
  std::vector<std::string> known;
  for (const ParameterSpec& p : spec.parameters) known.push_back(p.name);
  reject_unknown(params, known, name);
  return spec.factory(params);
}

std::vector<std::string> domain_names() {
  std::vector<std::string> names;
  for (const DomainSpec& s : domain_specs()) names.push_back(s.name);
  return names;
}

}  // namespace apibrm
