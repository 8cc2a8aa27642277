// `apibrm simulate DOMAIN --state x,y,... --actions i,j,... [--seed N] [--set param=value]...`
// Runs the domain's generative model from the given state through the given action sequence and
// prints the trajectory as CSV on stdout: a header row, then one row per step
// (step, the state variables before the step, action, reward, terminal), and a last row with the
// final state (action and reward empty). Stops early at a terminal transition. Every domain
// parameter, the noise amplitude included, can be set with --set name=value (or domain.name=value).
#pragma once

#include <string>
#include <vector>

namespace apibrm::experiments {

int simulate_command(const std::vector<std::string>& args);

}  // namespace apibrm::experiments
