// Table 3.1 (thesis lines 5541-5558): the limits of ℓ_{ε,Δ} (line 5505) against the losses the
// table names: quadratic, Huber, quadratic-insensitive, linear and linear-insensitive (DEVIATIONS T7).
#include <cmath>
#include <limits>

#include "claims/ledger.h"
#include "claims/losses.h"

namespace apibrm::theory {

Claim claim_table_3_1(const LedgerContext&) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double eps = 0.1;
  const double quad = sup_gap([](double z) { return eps_delta_loss(z, 0, kInf); }, [](double z) { return z * z; });
  const double huber = sup_gap([](double z) { return eps_delta_loss(z, 0, 1.0); },
                               [](double z) { return std::abs(z) < 1 ? z * z : 2 * std::abs(z) - 1; });
  const double quad_ins = sup_gap([&](double z) { return eps_delta_loss(z, eps, kInf); },
                                  [&](double z) { return eps_loss(z, eps) * eps_loss(z, eps); });
  // Δ → ε: the loss itself tends to 0; divided by 2(Δ − ε) it tends to the linear (insensitive) loss.
  const double h = 1e-6;
  const double lin_raw = sup_gap([&](double z) { return eps_delta_loss(z, 0, h); }, [](double) { return 0.0; });
  const EpsDeltaLoss linear{0.0, h}, linear_ins{eps, eps + h};  // the solver's ℓ_{ε,Δ}/(2(Δ − ε))
  const double lin_scaled = sup_gap([&](double z) { return linear.value(z); }, [](double z) { return std::abs(z); });
  const double lin_ins_raw = sup_gap([&](double z) { return eps_delta_loss(z, eps, eps + h); }, [](double) { return 0.0; });
  const double lin_ins_scaled =
      sup_gap([&](double z) { return linear_ins.value(z); }, [&](double z) { return eps_loss(z, eps); });
  return {"Table 3.1", "ℓ_{ε,Δ} gives Huber, quadratic, linear, quadratic- and linear-insensitive losses in its limits",
          "5541-5558",
          "ℓ_{ε,Δ} as defined at line 5505, compared on z ∈ [−5, 5] with each row's loss (ε = 0.1, Δ − ε = 10⁻⁶ for Δ → ε)",
          Verdict::fails,
          "Δ = ∞: quadratic (gap " + num(quad) + "), quadratic-insensitive (gap " + num(quad_ins) +
              "); Δ = 1, ε = 0: z² inside, 2|z| − 1 outside, a Huber loss (gap " + num(huber) + "); Δ → ε: sup ℓ_{ε,Δ} = " +
              num(lin_raw) + " (ε = 0) and " + num(lin_ins_raw) +
              " (ε = 0.1), so the printed limits are 0; only ℓ_{ε,Δ}/(2(Δ − ε)) tends to the linear losses (gaps " +
              num(lin_scaled) + ", " + num(lin_ins_scaled) + "), which rescales C by 2(Δ − ε)"};
}

}  // namespace apibrm::theory
