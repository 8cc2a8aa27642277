// The project's vocabulary (docs/ARCHITECTURE.md): the numeric types every module speaks.
// double throughout; Eigen at boundaries (inputs as Eigen::Ref, owning types in results).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace apibrm {

using Index = Eigen::Index;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using State = Eigen::VectorXd;  // raw state of a domain (chain walk: the state number 1..N)
using Action = int;             // index into the domain's action list, 0-based
using Rng = std::mt19937_64;    // every stochastic function takes one of these by reference

}  // namespace apibrm
