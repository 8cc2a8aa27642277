// LQR (theory_checks/lqr.h): the Riccati iteration solves the scalar algebraic Riccati equation
// in closed form (P = (a² + √(a⁴ + 4))/2 for b = q = r = 1) and the discounted one to its fixed
// point; on a linear domain the linearisation recovers A and the centred input columns exactly,
// and the lookahead controller regulates it to 0.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "theory_checks/lqr.h"

namespace apibrm::theory {
namespace {

// x′ = A x + b·u(a), u ∈ {−1, 0, +1}, never terminal: a double integrator with step 0.1.
class LinearToy final : public Domain {
 public:
  std::string name() const override { return "linear_toy"; }
  int state_dim() const override { return 2; }
  int num_actions() const override { return 3; }
  double discount() const override { return 0.95; }
  std::vector<std::string> state_names() const override { return {"p", "v"}; }
  State initial_state(Rng&) const override { return State::Zero(2); }
  StepResult transition(const State& s, Action a, Rng&) const override {
    StepResult r;
    r.next_state = A() * s + b() * static_cast<double>(a - 1);
    r.reward = 0;
    return r;
  }
  static Matrix A() { return (Matrix(2, 2) << 1, 0.1, 0, 1).finished(); }
  static Vector b() { return (Vector(2) << 0.005, 0.1).finished(); }
};

TEST(Lqr, ScalarRiccatiHasItsClosedForm) {
  const double a = 1.1;
  const Matrix A = Matrix::Constant(1, 1, a), B = Matrix::Constant(1, 1, 1), Q = Matrix::Identity(1, 1);
  const RiccatiResult r = discounted_riccati(A, B, Q, Q, 1.0);
  EXPECT_NEAR(r.P(0, 0), (a * a + std::sqrt(a * a * a * a + 4)) / 2, 1e-10);
  // Discounted: the fixed point of P = q + γa²P − γ²a²P²/(r + γP).
  const double g = 0.9;
  const double p = discounted_riccati(A, B, Q, Q, g).P(0, 0);
  EXPECT_NEAR(p, 1 + g * a * a * p - g * g * a * a * p * p / (1 + g * p), 1e-10);
  EXPECT_THROW(discounted_riccati(A, B, Q, Q, 0.0), ConfigError);
}

TEST(Lqr, LinearisationOfALinearDomainIsExact) {
  const LinearToy toy;
  const Linearisation lin = linearise(toy, State::Zero(2), {0, 1});
  EXPECT_LT((lin.A - LinearToy::A()).cwiseAbs().maxCoeff(), 1e-8);
  // Columns x′(a) − mean_b x′(b) = b·(a − 1).
  for (int a = 0; a < 3; ++a) EXPECT_LT((lin.B.col(a) - LinearToy::b() * (a - 1)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Lqr, LookaheadRegulatesTheDoubleIntegrator) {
  auto toy = std::make_shared<LinearToy>();
  Linearisation lin = linearise(*toy, State::Zero(2), {0, 1});
  const RiccatiResult ric = discounted_riccati(lin.A, lin.B, Matrix::Identity(2, 2), 0.01 * Matrix::Identity(3, 3), 1.0);
  const LqrLookahead ctrl(toy, lin, ric.P);
  State s(2);
  s << 1.0, 0.0;
  Rng rng(1);
  for (int k = 0; k < 400; ++k) {
    Index a;
    ctrl.values(s).maxCoeff(&a);
    s = toy->step(s, static_cast<Action>(a), rng).next_state;
  }
  EXPECT_LT(s.cwiseAbs().maxCoeff(), 0.05);  // bang inputs of 0.1 per step: a limit cycle near 0
}

}  // namespace
}  // namespace apibrm::theory
