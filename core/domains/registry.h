// Domains by registry name: configs and the CLI pick a domain with a string (the specs of
// domain_spec.h; unknown names and parameters are ConfigErrors).
//   requires: nothing (any name, any parameters).
//   ensures:  make_domain returns a domain built with every given parameter, or throws ConfigError
//             naming the unknown name or domain.<parameter>; domain_names() in spec order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

// Throws ConfigError for an unknown name or parameter.
std::unique_ptr<Domain> make_domain(const std::string& name, const DomainParams& params = {});
std::vector<std::string> domain_names();

}  // namespace apibrm
