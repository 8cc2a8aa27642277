#include "theory_checks/lqr.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "core/error.h"

namespace apibrm::theory {

namespace {

// The model's next state from s under every action, restricted to vars.
Matrix next_states(const Domain& model, const State& s, const std::vector<int>& vars) {
  Rng rng(0);  // the model has no noise; the stream is never informative
  Matrix out(static_cast<Index>(vars.size()), model.num_actions());
  for (int a = 0; a < model.num_actions(); ++a) {
    const StepResult r = model.step(s, a, rng);
    for (size_t i = 0; i < vars.size(); ++i) out(static_cast<Index>(i), a) = r.next_state(vars[i]);
  }
  return out;
}

}  // namespace

Linearisation linearise(const Domain& model, const State& x0, const std::vector<int>& vars, double h) {
  require(h > 0, "h", h, "> 0");
  const Index n = static_cast<Index>(vars.size());
  const int na = model.num_actions();
  Linearisation lin{vars, x0, Matrix(n, n), Matrix(n, na), Vector::Constant(n, std::numeric_limits<double>::infinity())};
  for (Index j = 0; j < n; ++j) {
    State up = x0, down = x0;
    up(vars[static_cast<size_t>(j)]) += h;
    down(vars[static_cast<size_t>(j)]) -= h;
    // The derivative under the mean action: the mean over actions of each action's derivative.
    lin.A.col(j) = (next_states(model, up, vars) - next_states(model, down, vars)).rowwise().mean() / (2 * h);
  }
  const Matrix at = next_states(model, x0, vars);
  // x′(a) − mean_b x′(b) = B (e_a − 𝟙/|A|) for every a when B's columns are x′(a) − x̄′.
  lin.B = at.colwise() - at.rowwise().mean();
  return lin;
}

RiccatiResult discounted_riccati(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, double gamma,
                                 double tolerance, int max_iterations) {
  require(gamma > 0 && gamma <= 1, "gamma", gamma, "in (0, 1]");
  const Matrix Ag = std::sqrt(gamma) * A, Bg = std::sqrt(gamma) * B;
  RiccatiResult out{Q, 0, 0.0};
  for (out.iterations = 1; out.iterations <= max_iterations; ++out.iterations) {
    const Matrix BtP = Bg.transpose() * out.P;
    const Matrix gain = (R + BtP * Bg).ldlt().solve(BtP * Ag);
    Matrix next = Q + Ag.transpose() * out.P * Ag - Ag.transpose() * out.P * Bg * gain;
    next = 0.5 * (next + next.transpose());
    out.last_change = (next - out.P).cwiseAbs().maxCoeff() / std::max(1e-300, next.cwiseAbs().maxCoeff());
    out.P = std::move(next);
    if (!out.P.allFinite()) throw InputError("LQR: the Riccati iteration diverged (is the linearisation stabilisable?)");
    if (out.last_change <= tolerance) break;
  }
  out.iterations = std::min(out.iterations, max_iterations);
  return out;
}

LqrLookahead::LqrLookahead(std::shared_ptr<const Domain> model, Linearisation lin, Matrix P)
    : model_(std::move(model)), lin_(std::move(lin)), P_(std::move(P)) {}

Vector LqrLookahead::values(const State& s) const {
  Rng rng(0);
  Vector q(model_->num_actions());
  Vector dx(static_cast<Index>(lin_.vars.size()));
  for (int a = 0; a < model_->num_actions(); ++a) {
    const StepResult r = model_->step(s, a, rng);
    for (size_t i = 0; i < lin_.vars.size(); ++i) {
      const Index k = static_cast<Index>(i);
      const double now = s(lin_.vars[i]) - lin_.x0(lin_.vars[i]);
      const double setpoint = now - std::clamp(now, -lin_.clip(k), lin_.clip(k));  // 0 within the clip
      dx(k) = r.next_state(lin_.vars[i]) - lin_.x0(lin_.vars[i]) - setpoint;
    }
    q(a) = -dx.dot(P_ * dx) - (r.terminal && !r.goal ? 1e12 : 0.0);
  }
  return q;
}

}  // namespace apibrm::theory
