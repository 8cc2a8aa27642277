// Theorem 4.3 on the circle (theory_checks/circle_bound.h) against the finite machinery of bounds.h
// and concentrability.h on the grid's own MDP: the 64-point grid's operator P_a as a 64-state
// tabular MDP (its rows are the circulant of the multipliers), where the residuals, the loss, c_PI1
// and the thesis' C_PI are computed by dense matrix products. The FMS form's C_PI along the run is
// rebuilt from concentrability_c1 term by term. And the laws: ν from uniform starts is uniform, and
// one step of data is ρ itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/circle_bound.h"
#include "theory_checks/circle_truth.h"
#include "theory_checks/concentrability.h"

namespace apibrm::theory {
namespace {

constexpr int kPoints = 64;

Circle::Options small_options() {
  Circle::Options o;
  o.noise = 0.1;  // every entry of the 64-point operator well above rounding
  o.reward_terms = 20;
  o.gamma = 0.5;  // a short series: the test's c_PI1 products stay cheap
  o.init_concentration = 2.0;
  o.init_mean = 0.3;
  return o;
}

// The grid's operator as a tabular MDP: P_a(i, i') = (P_a e_{i'})(x_i).
TabularMdp grid_mdp(const CircleGrid& grid, int na) {
  std::vector<Matrix> P;
  for (int a = 0; a < na; ++a) {
    Matrix p(kPoints, kPoints);
    for (int j = 0; j < kPoints; ++j) p.col(j) = grid.apply(a, Vector::Unit(kPoints, j));
    EXPECT_GT(p.minCoeff(), 1e-8);
    p = p.array().colwise() / p.rowwise().sum().array();  // rows sum to 1 up to rounding already
    P.push_back(p);
  }
  return TabularMdp(P, grid.reward(), grid.discount());
}

Vector pairs(const Vector& w, int na) {  // s·|A| + a
  Vector out(w.size() * na);
  for (Index s = 0; s < w.size(); ++s)
    for (int a = 0; a < na; ++a) out(s * na + a) = w(s) / na;
  return out;
}

// Three iterates near Q* (deterministic perturbations) and the greedy policies they induce.
void iterates(const Matrix& q_star, std::vector<Matrix>& q, std::vector<Matrix>& pis) {
  Matrix previous = Matrix::Zero(q_star.rows(), q_star.cols());
  for (int k = 0; k < 3; ++k) {
    pis.push_back(greedy_on_grid(previous));
    Matrix qk = q_star;
    for (Index i = 0; i < qk.rows(); ++i)
      for (Index a = 0; a < qk.cols(); ++a) qk(i, a) += 0.3 / (k + 1) * std::sin(1.7 * i + 2.3 * a + k);
    q.push_back(qk);
    previous = qk;
  }
}

TEST(CircleBound, EqualsTheFiniteMachineryOnTheGridsOwnMdp) {
  const Circle circle(small_options());
  const int na = circle.num_actions();
  const CircleGrid grid(circle, kPoints);
  const TabularMdp mdp = grid_mdp(grid, na);
  const CircleLaws laws{circle_initial_weights(circle, kPoints), circle_data_weights(circle, 5, kPoints)};
  const Vector rho = pairs(laws.rho, na), nu = pairs(laws.nu, na);
  const Matrix q_star = grid.q_star();
  EXPECT_LT((q_star - mdp.policy_iteration().q).cwiseAbs().maxCoeff(), 1e-10);
  std::vector<Matrix> q, pis;
  iterates(q_star, q, pis);
  const BoundCheck b = check_circle_bound(grid, q, pis, laws, q_star, 1.0);
  Matrix nu_mat(kPoints, na);
  for (int s = 0; s < kPoints; ++s)
    for (int a = 0; a < na; ++a) nu_mat(s, a) = nu(s * na + a);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.residual_l2[k], bellman_residual(mdp, q[k], pis[k], nu_mat).l2, 1e-12);
  const Matrix qK = mdp.evaluate(TabularMdp::greedy(q.back()));
  double loss = 0.0;
  for (int s = 0; s < kPoints; ++s)
    for (int a = 0; a < na; ++a) loss += rho(s * na + a) * std::abs(q_star(s, a) - qK(s, a));
  EXPECT_NEAR(b.loss, loss, 1e-10);
  const Matrix pi_star = greedy_on_grid(q_star);
  for (const auto& [m1, m2] : {std::pair{0, 0}, {2, 3}, {1, 7}})
    EXPECT_NEAR(circle_c1(grid, laws, pi_star, pis[1], m1, m2), concentrability_c1(mdp, rho, nu, pi_star, pis[1], m1, m2), 1e-10);
  // The thesis' C_PI depends on π* only: the finite one at the side's r.
  EXPECT_NEAR(b.thesis.concentrability, concentrability_cpi(mdp, rho, nu, pi_star, 3, b.thesis.r, ConcentrabilityForm::thesis).value,
              1e-9 * b.thesis.concentrability);
  // The FMS form along π_0, π_1, π_2, π_3 = greedy(Q̂_3), term by term (the series to 1e-12).
  std::vector<Matrix> run = pis;
  run.push_back(greedy_on_grid(q.back()));
  const double gamma = grid.discount();
  double c = 0.0;
  for (int k = 0; k < 3; ++k) {
    double s = 0.0, g = 1.0;
    for (int m = 0; g > 1e-14; ++m, g *= gamma)
      s += g * (concentrability_c1(mdp, rho, nu, pi_star, run[k + 1], 3 - k - 1, m + 1) + concentrability_c1(mdp, rho, nu, pi_star, run[k], 3 - k, m));
    c += std::pow(error_propagation_weight(gamma, 3, k), 2 * (1 - b.fms.r)) * s * s;
  }
  EXPECT_NEAR(b.fms.concentrability, std::pow((1 - gamma) / 2, 2) * c, 1e-8 * b.fms.concentrability);
  EXPECT_GE(b.fms.rhs, b.fms.horizon_term);
  EXPECT_GE(b.thesis.rhs, b.thesis.horizon_term);
}

// The grid's error: the greedy policies switch between grid points, an O(1/N) error that moves with N
// without a sign. Measured for N = 1024 … 16 384 on these iterates: the loss 0.01021, 0.009988,
// 0.01003, 0.01002, 0.009991 (within 0.3 % from N = 2048 on), ‖ε_2‖ within 2·10⁻⁴, C_PI within 5·10⁻⁴.
TEST(CircleBound, TheGridConverges) {
  Circle::Options o = small_options();
  o.noise = 0.05;
  o.gamma = 0.9;
  const Circle circle(o);
  const auto at = [&](int N) {
    const CircleGrid grid(circle, N);
    const Matrix q_star = grid.q_star();
    std::vector<Matrix> q, pis;
    Matrix previous = Matrix::Zero(N, circle.num_actions());
    for (int k = 0; k < 3; ++k) {
      pis.push_back(greedy_on_grid(previous));
      Matrix qk = q_star;
      for (int i = 0; i < N; ++i)
        for (int a = 0; a < circle.num_actions(); ++a) qk(i, a) += 0.3 / (k + 1) * std::sin(2 * std::numbers::pi * 3 * grid.x(i) + a + k);
      q.push_back(qk);
      previous = qk;
    }
    return check_circle_bound(grid, q, pis, {circle_initial_weights(circle, N), circle_data_weights(circle, 20, N)}, q_star, 1.0);
  };
  const BoundCheck coarse = at(2048), fine = at(8192);
  EXPECT_NEAR(coarse.loss, fine.loss, 1e-2 * fine.loss);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(coarse.residual_l2[k], fine.residual_l2[k], 5e-4 * fine.residual_l2[k]);
  EXPECT_NEAR(coarse.fms.concentrability, fine.fms.concentrability, 1e-3 * fine.fms.concentrability);
  EXPECT_NEAR(coarse.thesis.rhs, fine.thesis.rhs, 1e-4 * fine.thesis.rhs);
}

TEST(CircleBound, TheLawsOfTheData) {
  Circle::Options o = small_options();
  const Circle peaked(o);
  const Vector rho = circle_initial_weights(peaked, 256);
  EXPECT_NEAR(rho.sum(), 1.0, 1e-12);
  EXPECT_NEAR((circle_data_weights(peaked, 1, 256) - rho).cwiseAbs().maxCoeff(), 0.0, 1e-12);  // T = 1: ν's states are ρ
  EXPECT_GT(rho.maxCoeff(), 5.0 * rho.minCoeff());
  const Vector spread = circle_data_weights(peaked, 50, 256);  // steps flatten the law towards uniform
  EXPECT_LT(spread.maxCoeff() - spread.minCoeff(), rho.maxCoeff() - rho.minCoeff());
  o.init_concentration = 0.0;
  const Circle flat(o);
  EXPECT_NEAR((circle_data_weights(flat, 7, 256).array() - 1.0 / 256).abs().maxCoeff(), 0.0, 1e-15);
}

TEST(CircleBound, BadInputIsRefused) {
  const Circle circle(small_options());
  const CircleGrid grid(circle, kPoints);
  const Matrix q_star = grid.q_star();
  std::vector<Matrix> q, pis;
  iterates(q_star, q, pis);
  const CircleLaws laws{circle_initial_weights(circle, kPoints), circle_data_weights(circle, 5, kPoints)};
  EXPECT_THROW(check_circle_bound(grid, {}, {}, laws, q_star, 1.0), InputError);
  EXPECT_THROW(check_circle_bound(grid, q, {pis[0]}, laws, q_star, 1.0), InputError);
  CircleLaws holes = laws;
  holes.nu(3) = 0.0;
  holes.nu /= holes.nu.sum();
  EXPECT_THROW(check_circle_bound(grid, q, pis, holes, q_star, 1.0), InputError);
  EXPECT_THROW(check_circle_bound(grid, q, pis, {Vector::Ones(kPoints), laws.nu}, q_star, 1.0), InputError);
}

}  // namespace
}  // namespace apibrm::theory
