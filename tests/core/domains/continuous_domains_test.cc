// Inverted pendulum, cart-pole, car on the hill: one step computed by hand from each domain's
// equations (one Euler sub-step, noise 0), terminal conditions and rewards, saturations, the
// integrators against each other, and the shared domain check run on every registered domain
// (random rollouts stay finite, terminal states absorb, same seed same trajectory).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/domains/bicycle/bicycle.h"
#include "core/domains/car_on_hill/car_on_hill.h"
#include "core/domains/cart_pole/cart_pole.h"
#include "core/domains/inverted_pendulum/inverted_pendulum.h"
#include "core/domains/registry.h"
#include "core/error.h"

namespace apibrm {
namespace {

State vec(std::initializer_list<double> v) {
  State s(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) s(i++) = x;
  return s;
}

TEST(InvertedPendulum, OneEulerSubStepByHand) {
  // dt = substep = 0.001: exactly one Euler step of eq. (5.1) with u = +50 N.
  const auto d = make_domain("inverted_pendulum", {{"noise", 0.0}, {"dt", 0.001}});
  Rng rng(1);
  const double th = 0.3, thd = -0.7, u = 50.0;
  const double g = 9.8, m = 2.0, M = 8.0, l = 0.5, a = 1.0 / (m + M);
  const double acc = (g * std::sin(th) - a * m * l * thd * thd * std::sin(2 * th) / 2 - a * std::cos(th) * u) /
                     (4 * l / 3 - a * m * l * std::cos(th) * std::cos(th));
  const StepResult r = d->step(vec({th, thd}), 2, rng);
  EXPECT_NEAR(r.next_state(0), th + 0.001 * thd, 1e-15);
  EXPECT_NEAR(r.next_state(1), thd + 0.001 * acc, 1e-13);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_FALSE(r.terminal);
}

TEST(InvertedPendulum, UprightRestIsAnEquilibriumAndFallingIsTerminal) {
  const auto d = make_domain("inverted_pendulum", {{"noise", 0.0}});
  Rng rng(1);
  const StepResult rest = d->step(vec({0.0, 0.0}), 1, rng);
  EXPECT_EQ(rest.next_state(0), 0.0);
  EXPECT_EQ(rest.next_state(1), 0.0);
  const StepResult fall = d->step(vec({1.55, 2.0}), 1, rng);
  EXPECT_TRUE(fall.terminal);
  EXPECT_EQ(fall.reward, -1.0);
  const StepResult again = d->step(fall.next_state, 0, rng);  // absorbing
  EXPECT_TRUE(again.terminal);
  EXPECT_EQ(again.reward, 0.0);
  EXPECT_EQ(again.next_state, fall.next_state);
  // θ̇ saturates at 4π.
  const StepResult fast = d->step(vec({0.5, 4 * std::numbers::pi}), 0, rng);
  EXPECT_LE(std::abs(fast.next_state(1)), 4 * std::numbers::pi);
}

TEST(CartPole, OneEulerSubStepByHand) {
  const auto d = make_domain("cart_pole", {{"noise", 0.0}, {"dt", 0.001}, {"mu_c", 0.01}, {"mu_p", 0.002}});
  Rng rng(1);
  const double th = 0.05, thd = 0.2, x = 0.3, xd = -0.4, F = -10.0;
  const double g = 9.8, mp = 0.1, mc = 1.0, l = 0.5, muc = 0.01, mup = 0.002, mt = mp + mc, sgn = -1.0;
  const double tmp = (-F - mp * l * thd * thd * std::sin(th) + muc * sgn) / mt;
  const double tha = (g * std::sin(th) + std::cos(th) * tmp - mup * thd / (mp * l)) /
                     (l * (4.0 / 3.0 - mp * std::cos(th) * std::cos(th) / mt));
  const double xa = (F + mp * l * (thd * thd * std::sin(th) - tha * std::cos(th)) - muc * sgn) / mt;
  const StepResult r = d->step(vec({th, thd, x, xd}), 0, rng);
  EXPECT_NEAR(r.next_state(0), th + 0.001 * thd, 1e-15);
  EXPECT_NEAR(r.next_state(1), thd + 0.001 * tha, 1e-13);
  EXPECT_NEAR(r.next_state(2), x + 0.001 * xd, 1e-15);
  EXPECT_NEAR(r.next_state(3), xd + 0.001 * xa, 1e-13);
}

TEST(CartPole, MirrorSymmetryAndTerminals) {
  const auto d = make_domain("cart_pole", {{"noise", 0.0}});
  Rng rng(1);
  const StepResult a = d->step(vec({0.04, 0.1, 0.2, 0.3}), 1, rng);
  const StepResult b = d->step(vec({-0.04, -0.1, -0.2, -0.3}), 0, rng);
  EXPECT_LT((a.next_state + b.next_state).cwiseAbs().maxCoeff(), 1e-14);
  const StepResult off_track = d->step(vec({0.0, 0.0, 2.395, 1.0}), 1, rng);
  EXPECT_TRUE(off_track.terminal);
  EXPECT_EQ(off_track.reward, -1.0);
  const StepResult tipped = d->step(vec({0.2, 1.0, 0.0, 0.0}), 1, rng);
  EXPECT_TRUE(tipped.terminal);
  // ẋ saturates at 1.
  EXPECT_LE(std::abs(d->step(vec({0.0, 0.0, 0.0, 1.0}), 1, rng).next_state(3)), 1.0);
}

TEST(CarOnHill, HillShapeAndOneSubStepByHand) {
  EXPECT_EQ(CarOnHill::hill(0.0), 0.0);
  EXPECT_NEAR(CarOnHill::hill_d1(-1e-12), 1.0, 1e-11);  // H' continuous at 0: 1 from both sides
  EXPECT_EQ(CarOnHill::hill_d1(0.0), 1.0);
  EXPECT_NEAR(CarOnHill::hill(-0.5), -0.25, 1e-15);
  EXPECT_NEAR(CarOnHill::hill(0.5), 0.5 / std::sqrt(2.25), 1e-15);
  const double h = 1e-6;  // derivatives against central differences
  for (double p : {-0.7, -0.2, 0.3, 0.8}) {
    EXPECT_NEAR(CarOnHill::hill_d1(p), (CarOnHill::hill(p + h) - CarOnHill::hill(p - h)) / (2 * h), 1e-8);
    EXPECT_NEAR(CarOnHill::hill_d2(p), (CarOnHill::hill_d1(p + h) - CarOnHill::hill_d1(p - h)) / (2 * h), 1e-6);
  }
  const auto d = make_domain("car_on_hill", {{"dt", 0.001}});
  Rng rng(1);
  const double p = 0.4, v = 1.2, u = 4.0;
  const double h1 = 1.0 / std::pow(1 + 5 * p * p, 1.5), h2 = -15 * p / std::pow(1 + 5 * p * p, 2.5);
  const double acc = u / (1 + h1 * h1) - 9.81 * h1 / (1 + h1 * h1) - v * v * h1 * h2 / (1 + h1 * h1);
  const StepResult r = d->step(vec({p, v}), 1, rng);
  EXPECT_NEAR(r.next_state(0), p + 0.001 * v, 1e-15);
  EXPECT_NEAR(r.next_state(1), v + 0.001 * acc, 1e-13);
}

TEST(CarOnHill, GoalAndFailureRewards) {
  const auto d = make_domain("car_on_hill");
  Rng rng(1);
  const StepResult top = d->step(vec({0.98, 1.0}), 1, rng);
  EXPECT_TRUE(top.terminal);
  EXPECT_TRUE(top.goal);
  EXPECT_EQ(top.reward, 1.0);
  const StepResult left = d->step(vec({-0.98, -1.0}), 0, rng);
  EXPECT_TRUE(left.terminal);
  EXPECT_FALSE(left.goal);
  EXPECT_EQ(left.reward, -1.0);
  EXPECT_EQ(d->acting_state(vec({0.3, 0.1})), vec({0.3, 0.1}));  // no substitution outside the bicycle
  EXPECT_EQ(d->initial_state(rng), vec({-0.5, 0.0}));
  // Full throttle from the bottom does not reach the top (Ernst et al.: the car must swing back).
  State s = d->initial_state(rng);
  bool reached = false;
  for (int k = 0; k < 100; ++k) {
    const StepResult st = d->step(s, 1, rng);
    if (st.terminal) {
      reached = st.reward > 0;
      break;
    }
    s = st.next_state;
  }
  EXPECT_FALSE(reached);
}

TEST(Bicycle, OneEulerSubStepByHand) {
  // dt = substep = 0.001, noise 0, action 8: T = +2, d = +0.02.
  const auto d = make_domain("bicycle_balance", {{"noise", 0.0}, {"dt", 0.001}});
  Rng rng(1);
  const double w = 0.05, wd = -0.1, th = 0.2, thd = 0.3, psi = 0.1;
  const double c = 0.66, dcm = 0.30, h = 0.94, l = 1.11, Mc = 15, Md = 1.7, Mp = 60, r = 0.34, v = 10 / 3.6, g = 9.82;
  const double M = Mc + Mp, Ibc = 13.0 / 3 * Mc * h * h + Mp * (h + dcm) * (h + dcm), Idc = Md * r * r,
               Idv = 1.5 * Md * r * r, Idl = 0.5 * Md * r * r, sd = v / r;
  const double phi = w + std::atan(0.02 / h);
  const double rf = l / std::abs(std::sin(th)), rb = l / std::abs(std::tan(th));
  const double rcm = std::sqrt((l - c) * (l - c) + l * l / (std::tan(th) * std::tan(th)));
  const double wacc = (M * h * g * std::sin(phi) - std::cos(phi) * (Idc * sd * thd + v * v * (Md * r * (1 / rf + 1 / rb) + M * h / rcm))) / Ibc;
  const double tacc = (2.0 - Idv * sd * wd) / Idl;
  const StepResult s1 = d->step(vec({w, wd, th, thd, psi, 3.0, 4.0}), 8, rng);
  EXPECT_NEAR(s1.next_state(0), w + 0.001 * wd, 1e-15);
  EXPECT_NEAR(s1.next_state(1), wd + 0.001 * wacc, 1e-13);
  EXPECT_NEAR(s1.next_state(2), th + 0.001 * thd, 1e-15);
  EXPECT_NEAR(s1.next_state(3), thd + 0.001 * tacc, 1e-12);
  EXPECT_NEAR(s1.next_state(4), psi + 0.001 * v / rb, 1e-15);
  EXPECT_NEAR(s1.next_state(5), 3.0 + 0.001 * v * std::cos(psi), 1e-15);
  EXPECT_NEAR(s1.next_state(6), 4.0 + 0.001 * v * std::sin(psi), 1e-15);
  EXPECT_EQ(Bicycle::torque(0), -2.0);
  EXPECT_EQ(Bicycle::displacement(0), -0.02);
  EXPECT_EQ(Bicycle::torque(8), 2.0);
  EXPECT_EQ(Bicycle::displacement(4), 0.0);
}

TEST(Bicycle, HandlebarStopFallAndRidingReward) {
  Rng rng(1);
  const auto bal = make_domain("bicycle_balance", {{"noise", 0.0}});
  const double stop = 80.0 * std::numbers::pi / 180.0;
  const StepResult clipped = bal->step(vec({0.0, 0.0, stop - 1e-4, 5.0, 0.0, 0.0, 0.0}), 8, rng);
  EXPECT_EQ(clipped.next_state(2), stop);
  // θ̇ is zeroed at the clip; the remaining Euler sub-steps of the 0.01 s step may restart it.
  EXPECT_LT(std::abs(clipped.next_state(3)), 0.05);
  const StepResult fall = bal->step(vec({0.205, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0}), 4, rng);  // π/15 ≈ 0.2094
  EXPECT_TRUE(fall.terminal);
  EXPECT_EQ(fall.reward, -1.0);
  // Features hide the back wheel's position; a riding policy acts on ψ_goal instead of ψ.
  const Bicycle ride(Bicycle::Options::from_params({{"noise", 0.0}}, true));
  const State s = vec({0.0, 0.0, 0.1, 0.0, 0.5, 1000.0, -1000.0});
  EXPECT_EQ(bal->features(s).size(), 5);
  EXPECT_NEAR(ride.features(s)(4), 0.5, 1e-15);
  EXPECT_NEAR(ride.acting_state(s)(4), 0.5 - std::numbers::pi / 2, 1e-12);  // goal due north of the wheel
  // Steering right (θ < 0) turns ψ down towards 0: positive shaping reward δ(ψ_t) − δ(ψ_{t+1}).
  const StepResult toward = ride.step(vec({0.0, 0.0, -0.3, 0.0, 0.5, 0.0, 0.0}), 4, rng);
  EXPECT_GT(toward.reward, 0.0);
  const StepResult away = ride.step(vec({0.0, 0.0, 0.3, 0.0, 0.5, 0.0, 0.0}), 4, rng);
  EXPECT_LT(away.reward, 0.0);
  const StepResult arrive = ride.step(vec({0.0, 0.0, 0.0, 0.0, 0.0, 989.98, 0.0}), 4, rng);
  EXPECT_TRUE(arrive.terminal);  // 2.8 cm on, within 10 m of (1000, 0)
  EXPECT_TRUE(arrive.goal);
  EXPECT_FALSE(fall.goal);
  EXPECT_NEAR(Bicycle::wrap(3 * std::numbers::pi), std::numbers::pi, 1e-12);
}

TEST(Integrators, Rk4AndAdaptiveAgreeWithFineEuler) {
  Rng rng(1);
  const State s = vec({0.4, -1.0});
  const auto fine = make_domain("inverted_pendulum", {{"noise", 0.0}, {"substep", 1e-6}});
  const auto rk4 = make_domain("inverted_pendulum", {{"noise", 0.0}, {"integrator", std::string("rk4")}});
  const auto ad = make_domain("inverted_pendulum", {{"noise", 0.0}, {"integrator", std::string("adaptive")}});
  const State a = fine->step(s, 2, rng).next_state, b = rk4->step(s, 2, rng).next_state, c = ad->step(s, 2, rng).next_state;
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((b - c).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_THROW(make_domain("inverted_pendulum", {{"integrator", std::string("leapfrog")}}), ConfigError);
}

TEST(Domains, SharedChecksOnEveryRegisteredDomain) {
  for (const std::string& name : domain_names()) {
    SCOPED_TRACE(name);
    const auto d = make_domain(name);
    Rng a(11), b(11);
    std::uniform_int_distribution<int> pick(0, d->num_actions() - 1);
    State sa = d->initial_state(a), sb = d->initial_state(b);
    int terminals = 0;
    for (int k = 0; k < 2000; ++k) {
      ASSERT_EQ(sa, sb);
      const int act = pick(a);
      pick(b);
      const StepResult ra = d->step(sa, act, a), rb = d->step(sb, act, b);
      ASSERT_TRUE(ra.next_state.allFinite());
      ASSERT_TRUE(std::isfinite(ra.reward));
      ASSERT_EQ(ra.next_state, rb.next_state);
      ASSERT_FALSE(d->is_terminal(sa));  // the state stepped from was live
      ASSERT_EQ(d->is_terminal(ra.next_state), ra.terminal);  // Domain::is_terminal names the absorbing states
      if (ra.terminal) {
        ++terminals;
        const StepResult stay = d->step(ra.next_state, act, a);  // absorbing
        d->step(rb.next_state, act, b);
        ASSERT_TRUE(stay.terminal);
        ASSERT_EQ(stay.next_state, ra.next_state);
        ASSERT_EQ(stay.reward, 0.0);
        sa = d->initial_state(a);
        sb = d->initial_state(b);
      } else {
        sa = ra.next_state;
        sb = rb.next_state;
      }
    }
    if (name != "chain_walk" && name != "circle") {  // the two without terminal states
      EXPECT_GT(terminals, 0) << "random actions should end some episodes";
    } else {
      EXPECT_EQ(terminals, 0) << "a domain without terminal states ended an episode";
    }
  }
}

TEST(Domains, InitialStateDistributions) {
  Rng rng(5);
  // Bicycle: ψ₀ ~ U(−π, π) with random_psi = 1 (§5.9.1), the fixed init_psi otherwise; at rest.
  const auto any = make_domain("bicycle_balance", {{"random_psi", 1.0}});
  double lo = 10, hi = -10;
  for (int k = 0; k < 2000; ++k) {
    const State s = any->initial_state(rng);
    EXPECT_EQ(s.head(4), Vector::Zero(4));
    EXPECT_EQ(s.tail(2), Vector::Zero(2));
    lo = std::min(lo, s(4));
    hi = std::max(hi, s(4));
  }
  EXPECT_LT(lo, -3.0);
  EXPECT_GT(hi, 3.0);
  EXPECT_GE(lo, -std::numbers::pi);
  EXPECT_LE(hi, std::numbers::pi);
  const auto north = make_domain("bicycle_ride", {{"init_psi", std::numbers::pi / 2}, {"init_range", 0.01}});
  const State n = north->initial_state(rng);
  EXPECT_EQ(n(4), std::numbers::pi / 2);
  EXPECT_LE(n.head(4).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_GT(n.head(4).cwiseAbs().maxCoeff(), 0.0);
  // Car: small perturbations of (−0.5, 0) with init_noise.
  const auto car = make_domain("car_on_hill", {{"init_noise", 0.05}});
  bool moved = false;
  for (int k = 0; k < 200; ++k) {
    const State s = car->initial_state(rng);
    EXPECT_LE(std::abs(s(0) + 0.5), 0.05);
    EXPECT_LE(std::abs(s(1)), 0.05);
    moved = moved || s(0) != -0.5;
  }
  EXPECT_TRUE(moved);
  EXPECT_THROW(make_domain("bicycle_ride", {{"random_psi", 0.5}}), ConfigError);
  EXPECT_THROW(make_domain("car_on_hill", {{"init_noise", -0.1}}), ConfigError);
}

TEST(Domains, BadParametersAreNamed) {
  EXPECT_THROW(make_domain("cart_pole", {{"colour", 1.0}}), ConfigError);
  EXPECT_THROW(make_domain("car_on_hill", {{"substep", 0.5}}), ConfigError);  // > dt
  EXPECT_THROW(make_domain("inverted_pendulum", {{"gamma", 1.0}}), ConfigError);
  EXPECT_THROW(make_domain("inverted_pendulum", {{"noise", -1.0}}), ConfigError);
  Rng rng(1);
  EXPECT_THROW(make_domain("cart_pole")->step(vec({0.0, 0.0}), 0, rng), InputError);
  EXPECT_THROW(make_domain("car_on_hill")->step(vec({0.0, std::nan("")}), 0, rng), InputError);
}

}  // namespace
}  // namespace apibrm
