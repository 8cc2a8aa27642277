#include "core/mdp/domain.h"

#include <stdexcept>

namespace apibrm {

std::vector<std::string> Domain::action_names() const {
  std::vector<std::string> names;
  for (int a = 0; a < num_actions(); ++a) names.push_back(std::to_string(a));
  return names;
}

State Domain::state_of_index(Index) const {
  throw std::logic_error(name() + " is not a finite domain");
}

Index Domain::tabular_index(const State&) const {
  throw std::logic_error(name() + " is not a finite domain");
}

}  // namespace apibrm
