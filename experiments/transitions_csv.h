// transitions.csv: the data set D_n of an offline run, one row per transition (the state variables,
// action, reward, the next-state variables as next_<name>, terminal, and the transition's place on the
// behaviour's path: episode and draw, core/mdp/transition.h), numbers written with 17 significant
// digits so that reading the file back (sampling.transitions = PATH) gives the same doubles and
// therefore the same run. Files written before the episode and draw columns are read too (episode −1).
#pragma once

#include <string>

#include "core/mdp/domain.h"
#include "core/mdp/transition.h"
#include "core/table.h"

namespace apibrm::experiments {

// The table of a domain with these state names (REFERENCE: kStateNames).
Table<Transition> transitions_table(const std::vector<std::string>& state_names);
std::string transitions_csv(const Domain& domain, const Dataset& data);

// InputError naming the file and line: a header that is not the domain's (with or without the
// episode and draw columns), a cell that is not a finite number, an action out of range, a terminal
// flag other than 0/1, an episode below −1 or a draw below 0 or not an integer, no rows.
Dataset read_transitions_csv(const std::string& path, const Domain& domain);

}  // namespace apibrm::experiments
