// Each `apibrm check` command run directly through the command table (besides cli_test.sh, which
// runs the binary): the files it writes, its manifest, its summary's result line, and that the
// same arguments give the same files, on one thread and on two (the checks' runs and bootstrap
// replicates are parallel: core/parallel.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/check_common.h"
#include "app/command.h"
#include "config/config.h"
#include "core/error.h"
#include "experiments/offline_experiment.h"
#include "theory_checks/mixing.h"
#include "theory_checks/rate_sweep.h"
#include "core/parallel.h"
#include "core/types.h"

namespace apibrm::app {
namespace {

namespace fs = std::filesystem;

struct Ran {
  std::string out;  // stdout
  fs::path dir;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("check_commands_test_" + std::to_string(getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

Ran run(const std::string& command, std::vector<std::string> args, const std::string& folder, bool result_line = true) {
  const fs::path dir = scratch(folder);
  args.push_back("--out");
  args.push_back(dir.string());
  const Command* c = find_command(command);
  EXPECT_NE(c, nullptr) << command;
  testing::internal::CaptureStdout();
  const int rc = c->run(Args(c->name, c->flags, c->positional, args));
  Ran r{testing::internal::GetCapturedStdout(), dir};
  EXPECT_EQ(rc, 0) << command;
  if (result_line) {
    EXPECT_NE(r.out.find("  result: "), std::string::npos) << r.out;
  }
  const nlohmann::json m = nlohmann::json::parse(slurp(dir / "manifest.json"));
  EXPECT_EQ(m["command"], command);
  for (const auto& f : m["files"]) EXPECT_TRUE(fs::exists(dir / f.get<std::string>())) << f;
  return r;
}

const std::string kPendulum = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/inverted_pendulum_rate.toml";

// The defaults that `apibrm help check mixing` and `help check rate` print are the option structs'
// (a default written again as text beside its struct could drift from it).
std::string printed_default(const std::string& command, const std::string& flag) {
  const Command* c = find_command(command);
  if (!c) return "no command " + command;
  for (const Flag& f : c->flags)
    if (f.name == flag) return f.fallback;
  return "no flag " + flag;
}

TEST(CheckCommands, PrintedDefaultsAreTheOptionStructs) {
  const theory::MixingOptions m;
  const std::vector<std::pair<std::string, std::string>> mixing = {
      {"--max-lag", std::to_string(m.max_lag)}, {"--memory", std::to_string(m.memory)}, {"--bins", std::to_string(m.bins)},
      {"--bootstrap", std::to_string(m.bootstrap)}, {"--seed", std::to_string(m.seed)}};
  for (const auto& [flag, value] : mixing) EXPECT_EQ(printed_default("check mixing", flag), value) << flag;
  EXPECT_EQ(std::stod(printed_default("check mixing", "--level")), m.level);
  EXPECT_EQ(printed_default("check mixing", "--max-lag"), "10");  // and they are the documented ones
  const theory::RateSweepOptions r;
  const std::vector<std::pair<std::string, std::string>> rate = {
      {"--n-min", std::to_string(r.n_min)}, {"--n-max", std::to_string(r.n_max)}, {"--reps", std::to_string(r.reps)},
      {"--bootstrap", std::to_string(r.bootstrap)}, {"--n0", std::to_string(static_cast<long>(r.n0))},
      {"--c-rule", r.c_rule}, {"--points", std::to_string(r.points)}, {"--draws", std::to_string(r.draws)},
      {"--reference-draws", std::to_string(r.reference_draws)}, {"--loss-states", std::to_string(r.loss_states)},
      {"--loss-rollouts", std::to_string(r.loss_rollouts)}};
  for (const auto& [flag, value] : rate) EXPECT_EQ(printed_default("check rate", flag), value) << flag;
  EXPECT_EQ(printed_default("check rate", "--n-max"), "6400");
}

TEST(CheckCommands, Bound) {
  const Ran r = run("check bound", {"--max-k", "3"}, "bound");
  const std::string csv = slurp(r.dir / "bound.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + K = 1..3
}

// On the circle: a von Mises ρ, the data's ν, C_PI along the run (theory_checks/circle_bound.h); the
// same files on one thread and two; data read from a file are refused (their law is unknown).
TEST(CheckCommands, BoundOnTheCircle) {
  const std::string circle = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/circle.toml";
  const std::vector<std::string> a = {circle, "--max-k", "2", "--set", "domain.reward_terms=50", "--set", "domain.init_concentration=3",
                                      "--set", "sampling.episodes=10"};
  set_threads(1);
  const Ran r = run("check bound", a, "bound_circle1");
  set_threads(2);
  const Ran r2 = run("check bound", a, "bound_circle2");
  set_threads(0);
  const std::string csv = slurp(r.dir / "bound.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + K = 1, 2
  EXPECT_EQ(csv, slurp(r2.dir / "bound.csv"));
  EXPECT_NE(r.out.find("C_PI along the run's policies"), std::string::npos) << r.out;
  const nlohmann::json m = nlohmann::json::parse(slurp(r.dir / "manifest.json"));
  EXPECT_TRUE(m["results"]["holds_fms"].get<bool>());  // vacuous at γ = 0.9: the horizon term alone is ~90
}

TEST(CheckCommands, RateIsReproducible) {
  const std::vector<std::string> a = {"--n-min", "40", "--n-max", "80", "--reps", "2", "--bootstrap", "10"};
  set_threads(1);
  const Ran r1 = run("check rate", a, "rate1");
  set_threads(2);
  const Ran r2 = run("check rate", a, "rate2");
  set_threads(0);
  EXPECT_EQ(slurp(r1.dir / "rate.csv"), slurp(r2.dir / "rate.csv"));
  EXPECT_EQ(slurp(r1.dir / "rate_fit.csv"), slurp(r2.dir / "rate_fit.csv"));
}

// --resume: a sweep continued from a folder gives the files of the sweep made at once (the rows
// are read back bit for bit, the runs it takes are not made again), and a folder of another config
// or other row settings is refused.
int exit_code_of(const std::string& command, const std::vector<std::string>& args) {
  const Command* c = find_command(command);
  try {
    return c->run(Args(c->name, c->flags, c->positional, args));
  } catch (const ConfigError&) {
    return 2;
  } catch (const InputError&) {
    return 2;
  }
}

TEST(CheckCommands, RateResumeGivesTheSweepMadeAtOnce) {
  const std::vector<std::string> b = {"--reps", "2", "--bootstrap", "10", "--n-min", "40"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = b;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Ran whole = run("check rate", with({"--n-max", "160"}), "rate_whole");
  const Ran part = run("check rate", with({"--n-max", "80"}), "rate_part");
  const Ran cont = run("check rate", with({"--n-max", "160", "--resume", part.dir.string()}), "rate_cont");
  EXPECT_EQ(slurp(cont.dir / "rate.csv"), slurp(whole.dir / "rate.csv"));
  EXPECT_EQ(slurp(cont.dir / "rate_fit.csv"), slurp(whole.dir / "rate_fit.csv"));
  // The reused rows were not made again: a damaged value in the folder comes through.
  const fs::path damaged = scratch("rate_damaged");
  fs::create_directories(damaged);
  fs::copy_file(part.dir / "manifest.json", damaged / "manifest.json");
  std::string csv = slurp(part.dir / "rate.csv");
  const size_t first_row = csv.find('\n') + 1;
  size_t residual = first_row;
  for (int cell = 0; cell < 4; ++cell) residual = csv.find(',', residual) + 1;  // after n, rep, C, epsilon
  csv.replace(residual, csv.find(',', residual) - residual, "12345");
  std::ofstream(damaged / "rate.csv") << csv;
  const Ran taken = run("check rate", with({"--n-max", "160", "--resume", damaged.string()}), "rate_taken");
  EXPECT_NE(slurp(taken.dir / "rate.csv").find(",12345,"), std::string::npos);
  // Refusals: another config, another c-rule, a rate.csv that is not one, a folder that is not a check's.
  const fs::path out = scratch("rate_refused");
  EXPECT_EQ(exit_code_of("check rate", with({"--n-max", "80", "--set", "svr.epsilon=0.2", "--resume", part.dir.string(), "--out", out.string()})), 2);
  EXPECT_EQ(exit_code_of("check rate", with({"--n-max", "80", "--c-rule", "lambda", "--alpha", "0.5", "--resume", part.dir.string(), "--out", out.string()})), 2);
  std::ofstream(damaged / "rate.csv") << "n,rep\n1,2\n";
  EXPECT_EQ(exit_code_of("check rate", with({"--n-max", "80", "--resume", damaged.string(), "--out", out.string()})), 2);
  EXPECT_EQ(exit_code_of("check rate", with({"--n-max", "80", "--resume", scratch("rate_nothing").string(), "--out", out.string()})), 2);
  EXPECT_FALSE(fs::exists(out));  // nothing written by a refusal
}

TEST(CheckCommands, Capacity) {
  const std::vector<std::string> a = {"--n", "64", "--replicates", "5"};
  set_threads(1);
  const Ran r = run("check capacity", a, "capacity", false);  // no result line yet
  set_threads(2);
  const Ran r2 = run("check capacity", a, "capacity2", false);
  set_threads(0);
  EXPECT_NE(slurp(r.dir / "capacity_fit.csv").find("\nbase,64,"), std::string::npos);
  EXPECT_EQ(slurp(r.dir / "capacity_fit.csv"), slurp(r2.dir / "capacity_fit.csv"));
}

TEST(CheckCommands, TruthOnTheCircle) {
  const std::string circle = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/circle.toml";
  const std::vector<std::string> a = {circle, "--set", "domain.reward_terms=50", "--max-lag", "5", "--grid", "10", "--policy", "action:2",
                                      "--floor-n", "400", "--floor-grid", "40,6"};
  set_threads(1);
  const Ran r = run("check truth", a, "truth1");
  set_threads(2);
  const Ran r2 = run("check truth", a, "truth2");
  set_threads(0);
  const std::string beta = slurp(r.dir / "beta.csv"), q = slurp(r.dir / "q_pi.csv");
  EXPECT_EQ(std::count(beta.begin(), beta.end(), '\n'), 1 + 5);
  EXPECT_EQ(std::count(q.begin(), q.end(), '\n'), 1 + 10 * 3);
  EXPECT_EQ(beta, slurp(r2.dir / "beta.csv"));
  EXPECT_EQ(q, slurp(r2.dir / "q_pi.csv"));
  const std::string c = slurp(r.dir / "concentrability_exact.csv");
  EXPECT_EQ(std::count(c.begin(), c.end(), '\n'), 1 + 11);  // m = 0..10
  EXPECT_NE(c.find("\n0,1.73205080756887"), std::string::npos);  // uniform ρ, π = action 2: c(m) = √(|A| Σ π²) = √3
  EXPECT_EQ(c, slurp(r2.dir / "concentrability_exact.csv"));
  // The single-sample population minimiser sits far above the expectation's (the bias of eq. 3.26).
  std::istringstream floor(slurp(r.dir / "floor.csv"));
  std::string header, one, expectation;
  std::getline(floor, header);
  std::getline(floor, one);
  std::getline(floor, expectation);
  const auto residual = [](const std::string& row) { return std::stod(row.substr(0, row.rfind(',')).substr(row.substr(0, row.rfind(',')).rfind(',') + 1)); };
  EXPECT_EQ(one.rfind("one sample,400,", 0), 0u) << one;
  EXPECT_EQ(expectation.rfind("expectation,400,", 0), 0u) << expectation;
  EXPECT_GT(residual(one), 3.0 * residual(expectation));
  EXPECT_EQ(slurp(r.dir / "floor.csv"), slurp(r2.dir / "floor.csv"));
  const nlohmann::json s = nlohmann::json::parse(slurp(r.dir / "summary.json"));
  EXPECT_EQ(s["alpha_exact"], 0.5);
  EXPECT_EQ(s["evaluated_policy"], "action:2");
  EXPECT_LE(s["q_pi_max_abs"].get<double>(), s["q_bound"].get<double>());
  EXPECT_LE(s["q_star_max_abs"].get<double>(), s["q_bound"].get<double>());
  EXPECT_EQ(nlohmann::json::parse(slurp(r.dir / "manifest.json"))["results"], s);
}

TEST(CheckCommands, Concentrability) {
  const Ran r = run("check concentrability", {kPendulum, "--m-max", "2", "--trajectories", "200", "--nu-samples", "500", "--bins", "1,2"},
                    "concentrability");
  const std::string csv = slurp(r.dir / "concentrability.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2);
}

TEST(CheckCommands, Mixing) {
  const fs::path input = scratch("mixing_input.csv");
  {
    std::ofstream f(input);
    f << "x\n";
    Rng rng(1);
    std::normal_distribution<double> g(0, 1);
    double x = 0;
    for (int t = 0; t < 2000; ++t) f << (x = 0.5 * x + g(rng)) << "\n";
  }
  const std::vector<std::string> a = {"--input", input.string(), "--max-lag", "3", "--bootstrap", "10"};
  set_threads(1);
  const Ran r = run("check mixing", a, "mixing");
  set_threads(2);
  const Ran r2 = run("check mixing", a, "mixing2");
  set_threads(0);
  const std::string csv = slurp(r.dir / "mixing.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "lag,beta_hat,ci_low,ci_high,beta_corrected");
  EXPECT_EQ(csv, slurp(r2.dir / "mixing.csv"));
}

// check mixing on the transitions.csv that a run writes: the episodes of its column by default (the
// estimate that of the within-episode pairs), one path with --episode-column none, and the draw > 0
// rows of sampling.next_state_draws left out; the pendulum's episodes (from near upright to the
// fall) are flagged as non-stationary, the chain walk's (from the uniform, stationary law) are not.
TEST(CheckCommands, MixingRespectsTheEpisodesOfARunsTransitions) {
  const fs::path chain = scratch("chain_transitions.csv");
  std::ofstream(chain) << experiments::run_offline_experiment(Config::defaults()).files.at("transitions.csv");
  const std::vector<std::string> a = {"--input", chain.string(), "--columns", "state", "--max-lag", "4", "--bootstrap", "0"};
  const Ran r = run("check mixing", a, "mixing_episodes");
  EXPECT_NE(r.out.find("50 episodes (column episode): pairs within an episode only"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no evidence against stationarity"), std::string::npos) << r.out;
  const SamplePath p = read_sample_path(chain.string(), {"state"}, "");
  theory::MixingOptions o;
  o.max_lag = 4;
  o.bootstrap = 0;
  const theory::MixingEstimate within = theory::estimate_mixing(p.values, o, p.episode), one = theory::estimate_mixing(p.values, o);
  const std::string csv = slurp(r.dir / "mixing.csv");
  char row[64];
  std::snprintf(row, sizeof row, "\n1,%.12g,", within.beta(0));
  EXPECT_NE(csv.find(row), std::string::npos) << csv;
  EXPECT_GT(within.beta(3), one.beta(3));  // a pair across a restart is independent: one path is biased down
  std::vector<std::string> none = a;
  none.insert(none.end(), {"--episode-column", "none"});
  EXPECT_NE(run("check mixing", none, "mixing_one").out.find("one path"), std::string::npos);
  EXPECT_THROW(read_sample_path(chain.string(), {"state"}, "trial"), InputError);  // no such column
  Config pendulum = Config::from_file(kPendulum);
  for (const std::string s : {"sampling.episodes=60", "sampling.next_state_draws=2", "evaluation.runs=1"}) pendulum.set(s);
  const fs::path pend = scratch("pendulum_transitions.csv");
  std::ofstream(pend) << experiments::run_offline_experiment(pendulum).files.at("transitions.csv");
  const Ran rp = run("check mixing", {"--input", pend.string(), "--columns", "theta,theta_dot", "--max-lag", "3", "--bootstrap", "0"},
                     "mixing_pendulum");
  EXPECT_NE(rp.out.find("rows with draw > 0 left out"), std::string::npos) << rp.out;
  EXPECT_NE(rp.out.find("looks non-stationary"), std::string::npos) << rp.out;
}

TEST(CheckCommands, Claims) {
  const Ran r = run("check claims", {"--recorded", "/nonexistent"}, "claims");
  EXPECT_NE(slurp(r.dir / "claims.md").find("# Claims ledger"), std::string::npos);
}

TEST(CheckCommands, MixingCalibrationPrintsItsTable) {
  const Command* c = find_command("check mixing-calibration");
  testing::internal::CaptureStdout();
  EXPECT_EQ(c->run(Args(c->name, c->flags, c->positional, {"--max-n", "1000"})), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("| 10^3 |"), std::string::npos) << out;
}

TEST(CheckCommands, BoundOnTheCircleRefusesDataOfUnknownLaw) {
  const std::string circle = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/circle.toml";
  const fs::path out = scratch("bound_circle_file");
  EXPECT_EQ(exit_code_of("check bound", {circle, "--set", "sampling.transitions=\"/nonexistent.csv\"", "--out", out.string()}), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(exit_code_of("check bound", {std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/inverted_pendulum_rate.toml", "--out", out.string()}), 2);
  EXPECT_FALSE(fs::exists(out));
}

// --seed-stream S: other data sets (other rows), the same ones again for the same S, and a folder
// of one stream cannot be continued under another.
TEST(CheckCommands, RateSeedStreamGivesFreshDataSets) {
  const std::vector<std::string> b = {"--n-min", "40", "--n-max", "80", "--reps", "2", "--bootstrap", "10"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = b;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Ran own = run("check rate", b, "stream0");
  const Ran s3 = run("check rate", with({"--seed-stream", "3"}), "stream3");
  const Ran again = run("check rate", with({"--seed-stream", "3"}), "stream3b");
  EXPECT_NE(slurp(own.dir / "rate.csv"), slurp(s3.dir / "rate.csv"));
  EXPECT_EQ(slurp(s3.dir / "rate.csv"), slurp(again.dir / "rate.csv"));
  EXPECT_EQ(nlohmann::json::parse(slurp(s3.dir / "manifest.json"))["options"]["seed_stream"], 3);
  const fs::path out = scratch("stream_resume");
  EXPECT_EQ(exit_code_of("check rate", with({"--resume", s3.dir.string(), "--out", out.string()})), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(exit_code_of("check rate", with({"--seed-stream", "-1", "--out", out.string()})), 2);
}

}  // namespace
}  // namespace apibrm::app
