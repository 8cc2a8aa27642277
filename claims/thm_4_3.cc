// Theorem 4.3 (thesis lines 6528-6580), error propagation:
//   ‖Q* − Q^{π_K}‖_{1,ρ} ≤ 2γ/(1 − γ)² [C_PI^{1/2} E(ε) + γ^{K−1} R_max],
// on the chain-walk run's iterations K = 1..10, with exact concentrability and residuals.
// Its testbed verdicts read the recorded `apibrm check bound` runs on the circle (recorded/circle/
// bound/*/bound.csv; theory_checks/circle_bound.h), by the reading of the run's manifest
// (sampling.next_state): holds when the loss is within both forms of the bound for every K of every
// run of that reading (C_PI along the run's policies, at most the theorem's: decisive), undecided
// when the FMS form fails there (the theorem's sup could still hold), not run without a run.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "theory_checks/bounds.h"
#include "claims/ledger.h"
#include "claims/recorded.h"
#include "core/domains/circle/circle.h"
#include "theory_checks/bound_table.h"

namespace apibrm::theory {

namespace {
namespace fs = std::filesystem;

// The recorded circle runs of one reading ("sampled" or "expectation"): the verdict and its numbers.
ReadingVerdict circle_bound_verdict(const fs::path& folder, const std::string& next_state, const std::string& reading) {
  const auto& cols = bound_table().columns();  // K, loss, residual_l2_last, rhs_fms, …
  const std::string loss = cols[1].name, rhs_fms = cols[3].name, rhs_thesis = cols[7].name;
  std::vector<fs::path> runs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) runs.push_back(e.path());
  std::sort(runs.begin(), runs.end());
  bool any = false, fms = true, thesis = true;
  std::string numbers;
  for (const fs::path& run : runs) {
    std::ifstream m(run / "manifest.json");
    const nlohmann::json j = nlohmann::json::parse(m, nullptr, false);
    if (j.is_discarded() || j["config"]["sampling"]["next_state"] != next_state) continue;
    double worst = 0.0, K = 0.0;
    for (const auto& row : read_table(run / "bound.csv")) {
      const double l = std::stod(row.at(loss)), f = std::stod(row.at(rhs_fms)), t = std::stod(row.at(rhs_thesis));
      fms = fms && l <= f;
      thesis = thesis && l <= t;
      worst = std::max(worst, l / f);
      K = std::max(K, std::stod(row.at(cols[0].name)));
      any = true;
    }
    const nlohmann::json& d = j["config"]["domain"];
    numbers += "; " + run.filename().string() + " (γ = " + num(d.value("gamma", Circle::Options().gamma)) + ", von Mises κ = " +
               num(d.value("init_concentration", Circle::Options().init_concentration)) + ", K = 1.." + num(K) + "): largest loss/bound " +
               num(worst, 3);
  }
  if (!any) return {reading, Verdict::not_run, "no recorded `apibrm check bound` run on the circle at " + folder.string()};
  return {reading, fms && thesis ? Verdict::holds : Verdict::undecided,
          std::string(fms && thesis ? "within both forms at every K" : "above the FMS form along the run's policies") +
              ", C_PI along the run's policies, ρ the initial law, ν the data's" + numbers};
}
}  // namespace

Claim claim_thm_4_3(const LedgerContext& c) {
  const TabularMdp& mdp = c.run.mdp;
  const Index np = mdp.num_states() * mdp.num_actions();
  const Vector rho = Vector::Constant(np, 1.0 / static_cast<double>(np));
  const double r_max = std::max(1e-300, mdp.rewards().cwiseAbs().maxCoeff());
  bool all_fms = true, all_thesis = true;
  double max_ratio = 0, loss_k = 0, rhs_k = 0;
  for (int k = 1; k <= c.K; ++k) {
    const BoundCheck b = check_api_bound(mdp, std::vector<Matrix>(c.run.q.begin(), c.run.q.begin() + k),
                                         std::vector<TabularPolicy>(c.run.pi.begin(), c.run.pi.begin() + k), rho, c.run.nu, r_max);
    all_fms = all_fms && b.loss <= b.fms.rhs;
    all_thesis = all_thesis && b.loss <= b.thesis.rhs;
    max_ratio = std::max(max_ratio, b.loss / b.fms.rhs);
    if (k == c.K) {
      loss_k = b.loss;
      rhs_k = b.fms.rhs;
    }
  }
  return {"Thm 4.3", "error propagation: ‖Q* − Q^{π_K}‖_{1,ρ} ≤ 2γ/(1 − γ)² [C_PI^{1/2} E(ε) + γ^{K−1} R_max]", "6528-6580",
          "chain walk, K = 1..10, exact C_PI,ρ,ν(K, r) (sup over deterministic policies), exact ‖ε_k‖_{2,ν}, ρ uniform, ν the "
          "data (also `apibrm check bound`)",
          all_fms && all_thesis ? Verdict::holds : Verdict::fails,
          "holds for every K in the FMS 2010 and the printed form; largest loss/bound ratio " + num(max_ratio, 3) +
              "; at K = 10 loss " + num(loss_k) + ", bound " + num(rhs_k) + " (vacuous: a loss is at most R_max/(1 − γ) = " +
              num(r_max / (1 - mdp.gamma())) + ")",
          {},
          {},
          {},
          {circle_bound_verdict(fs::path(c.recorded) / "circle" / "bound", "sampled", "one sample"),
           circle_bound_verdict(fs::path(c.recorded) / "circle" / "bound", "expectation", "expectation")}};
}

}  // namespace apibrm::theory
