// Chapter 5's sparsity claims (thesis lines 8152-8153, 8241-8242, 8520-8522, 8690-8692,
// 8735-8737): the support vectors stay below 5 % or 10 % of the samples. Read from the recorded
// 10-seed studies (experiments/scripts/continuous_seeds.py); DEVIATIONS E7 for |S| against |S ∪ E|.
#include "theory_checks/claims/ledger.h"
#include "theory_checks/claims/recorded.h"

namespace apibrm::theory {

namespace {
struct Sparsity {
  std::string domain, file, where;
  double claim;
};

Claim sparsity_claim(const LedgerContext& ctx, const Sparsity& st) {
  const auto rows = read_table(std::filesystem::path(ctx.recorded) / st.file);
  Claim c{"§5 sparsity", "the support vectors stay below " + num(100 * st.claim) + " % of the samples (" + st.domain + ")",
          st.where,
          "the recorded 10-seed study " + ctx.recorded + "/" + st.file +
              " (experiments/scripts/continuous_seeds.py): mean final |S ∪ E|/n (β ≠ 0) and |S|/n (margin vectors only)",
          "not checkable", ""};
  if (rows.empty()) {
    c.numbers = "no recorded study at " + ctx.recorded + "/" + st.file + " (run the script, or pass --recorded DIR)";
    return c;
  }
  double sv = 0, margin = 0;
  for (const auto& r : rows) {
    sv += std::stod(r.at("support_fraction_last"));
    margin += std::stod(r.at("margin_fraction_last"));
  }
  sv /= static_cast<double>(rows.size());
  margin /= static_cast<double>(rows.size());
  c.verdict = sv < st.claim ? "holds" : margin < st.claim ? "holds for |S| only" : "fails";
  c.numbers = std::to_string(rows.size()) + " seeds: |S ∪ E|/n = " + num(100 * sv, 3) + " %, |S|/n = " + num(100 * margin, 3) +
              " % (DEVIATIONS E7)";
  return c;
}
}  // namespace

Claim claim_sparsity_pendulum(const LedgerContext& c) {
  return sparsity_claim(c, {"inverted pendulum", "inverted_pendulum_online.seeds.csv", "8152-8153", 0.05});
}
Claim claim_sparsity_cart_pole(const LedgerContext& c) {
  return sparsity_claim(c, {"cart-pole", "cart_pole_online.seeds.csv", "8241-8242", 0.10});
}
Claim claim_sparsity_car(const LedgerContext& c) {
  return sparsity_claim(c, {"car on the hill", "car_on_hill_online.seeds.csv", "8520-8522", 0.10});
}
Claim claim_sparsity_bicycle_balance(const LedgerContext& c) {
  return sparsity_claim(c, {"bicycle balancing (50 s of the thesis' 500 s)", "bicycle_balance_5000.seeds.csv", "8690-8692", 0.05});
}
Claim claim_sparsity_bicycle_ride(const LedgerContext& c) {
  return sparsity_claim(c, {"bicycle riding (50 s of the thesis' 500 s)", "bicycle_ride_5000.seeds.csv", "8735-8737", 0.05});
}

}  // namespace apibrm::theory
