// core/names.h: one parse and one name for every enumerated choice, one error wording, and the
// tables of the learner's choices round-trip (what to_string writes, parse reads back).
#include <gtest/gtest.h>

#include "core/names.h"
#include "core/rl/api_brm.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/online_api_brm.h"

namespace apibrm {
namespace {

enum class Colour { red, green, blue };
constexpr NameTable<Colour, 3> kColours{{{Colour::red, "red"}, {Colour::green, "green", "the second"}, {Colour::blue, "blue"}}};

std::string message(const std::string& text, const std::string& what) {
  try {
    parse_name(kColours, text, what);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Names, OneWordingForKeysAndFlags) {
  EXPECT_EQ(parse_name(kColours, "green", "x"), Colour::green);
  EXPECT_STREQ(name_of(kColours, Colour::blue), "blue");
  EXPECT_EQ(message("pink", "paint.colour"), "paint.colour = \"pink\": must be \"red\", \"green\" (the second) or \"blue\"");
  EXPECT_EQ(message("pink", "--colour"), "--colour pink: must be \"red\", \"green\" (the second) or \"blue\"");
  constexpr NameTable<Colour, 1> partial{{{Colour::red, "red"}}};
  EXPECT_THROW(name_of(partial, Colour::blue), std::logic_error);
}

TEST(Names, TheLearnersChoicesRoundTrip) {
  for (auto s : {PolicyEvaluationSolver::batch, PolicyEvaluationSolver::incremental, PolicyEvaluationSolver::primal,
                 PolicyEvaluationSolver::low_rank})
    EXPECT_EQ(parse_solver(to_string(s)), s);
  for (auto s : {OnlineSolver::exact, OnlineSolver::tolerance, OnlineSolver::low_rank}) EXPECT_EQ(parse_online_solver(to_string(s)), s);
  for (auto f : {Formulation::merged_sa, Formulation::per_transition}) EXPECT_EQ(parse_formulation(to_string(f)), f);
  for (auto b : {BiasCoefficient::absorbing, BiasCoefficient::thesis}) EXPECT_EQ(parse_bias_coefficient(to_string(b)), b);
  EXPECT_THROW(parse_bias_coefficient("both"), ConfigError);
}

}  // namespace
}  // namespace apibrm
