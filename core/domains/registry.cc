#include "core/domains/registry.h"

#include <functional>
#include <map>

#include "core/domains/bicycle/bicycle.h"
#include "core/domains/car_on_hill/car_on_hill.h"
#include "core/domains/cart_pole/cart_pole.h"
#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/inverted_pendulum/inverted_pendulum.h"
#include "core/error.h"

namespace apibrm {

namespace {
using Factory = std::function<std::unique_ptr<Domain>(const DomainParams&)>;

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {"chain_walk", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<ChainWalk>(ChainWalk::Options::from_params(p));
       }},
      {"inverted_pendulum", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<InvertedPendulum>(InvertedPendulum::Options::from_params(p));
       }},
      {"cart_pole", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<CartPole>(CartPole::Options::from_params(p));
       }},
      {"bicycle_balance", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<Bicycle>(Bicycle::Options::from_params(p, false));
       }},
      {"bicycle_ride", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<Bicycle>(Bicycle::Options::from_params(p, true));
       }},
      {"car_on_hill", [](const DomainParams& p) -> std::unique_ptr<Domain> {
         return std::make_unique<CarOnHill>(CarOnHill::Options::from_params(p));
       }},
  };
  return table;
}
}  // namespace

std::unique_ptr<Domain> make_domain(const std::string& name, const DomainParams& params) {
  auto it = factories().find(name);
  if (it == factories().end()) {
    std::string list;
    for (const auto& n : domain_names()) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError("domain.name = \"" + name + "\": unknown domain (known: " + list + ")");
  }
  return it->second(params);
}

std::vector<std::string> domain_names() {
  std::vector<std::string> names;
  for (const auto& [name, f] : factories()) names.push_back(name);
  return names;
}

}  // namespace apibrm
