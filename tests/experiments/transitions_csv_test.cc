// transitions.csv (experiments/transitions_csv.h): written and read back it gives the same doubles,
// a run that learns from it (sampling.transitions) reproduces the run that wrote it, each row
// carries its episode and draw, a file written without those columns is still read, and bad files
// are refused with the file and line named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "config/config.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "experiments/offline_experiment.h"
#include "experiments/transitions_csv.h"

namespace apibrm::experiments {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("transitions_csv_test_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << content;
  return p;
}

TEST(TransitionsCsv, ExactRoundTrip) {
  const auto domain = make_domain("inverted_pendulum");
  Rng rng(3);
  const Dataset data = collect_episodes(*domain, UniformPolicy(3), 20, 30, rng);
  const fs::path p = write_temp("pendulum.csv", transitions_csv(*domain, data));
  const Dataset back = read_transitions_csv(p.string(), *domain);
  ASSERT_EQ(back.size(), data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(back[i].state, data[i].state);
    EXPECT_EQ(back[i].next_state, data[i].next_state);
    EXPECT_EQ(back[i].action, data[i].action);
    EXPECT_EQ(back[i].reward, data[i].reward);
    EXPECT_EQ(back[i].terminal, data[i].terminal);
    EXPECT_EQ(back[i].episode, data[i].episode);
    EXPECT_EQ(back[i].draw, data[i].draw);
  }
  fs::remove(p);
}

// collect_episodes labels each transition with its episode (0-based, in order) and draw; the
// further next states of sampling.next_state_draws share their step's episode and state.
TEST(TransitionsCsv, EpisodesAndDraws) {
  const auto domain = make_domain("inverted_pendulum");
  Rng rng(5);
  const Dataset data = collect_episodes(*domain, UniformPolicy(3), 7, 30, rng, 3);
  EXPECT_EQ(data.front().episode, 0);
  EXPECT_EQ(data.back().episode, 6);
  for (size_t i = 1; i < data.size(); ++i) {
    EXPECT_GE(data[i].episode, data[i - 1].episode);
    EXPECT_EQ(data[i].draw, static_cast<int>(i % 3));  // every step: its draw 0, then 1, 2
    if (data[i].draw > 0) EXPECT_EQ(data[i].state, data[i - 1].state);
  }
  // A file written before the columns existed: read, every episode −1.
  std::string old;
  for (const Transition& t : data) old += std::to_string(t.state(0)) + "," + std::to_string(t.state(1)) + "," + std::to_string(t.action) + ",0," +
                                          std::to_string(t.next_state(0)) + "," + std::to_string(t.next_state(1)) + ",0\n";
  const fs::path p = write_temp("old.csv", "theta,theta_dot,action,reward,next_theta,next_theta_dot,terminal\n" + old);
  const Dataset back = read_transitions_csv(p.string(), *domain);
  ASSERT_EQ(back.size(), data.size());
  EXPECT_EQ(back[5].episode, -1);
  EXPECT_EQ(back[5].draw, 0);
  fs::remove(p);
}

TEST(TransitionsCsv, ARunFromTheFileReproducesTheRun) {
  const RunOutput first = run_offline_experiment(Config::defaults());
  const fs::path p = write_temp("chain.csv", first.files.at("transitions.csv"));
  Config c = Config::defaults();
  c.set("sampling.transitions=\"" + p.string() + "\"");
  const RunOutput second = run_offline_experiment(c);
  EXPECT_EQ(second.files.at("q_values.csv"), first.files.at("q_values.csv"));
  EXPECT_EQ(second.files.at("iterations.csv"), first.files.at("iterations.csv"));
  EXPECT_EQ(second.files.at("transitions.csv"), first.files.at("transitions.csv"));
  fs::remove(p);
}

TEST(TransitionsCsv, BadFilesNameFileAndLine) {
  const auto domain = make_domain("car_on_hill");
  const std::string head = "p,p_dot,action,reward,next_p,next_p_dot,terminal\n";
  const auto message = [&](const std::string& content) {
    const fs::path p = write_temp("bad.csv", content);
    try {
      read_transitions_csv(p.string(), *domain);
    } catch (const InputError& e) {
      fs::remove(p);
      return std::string(e.what());
    }
    fs::remove(p);
    return std::string();
  };
  EXPECT_NE(message("x,y\n").find(":1: the header"), std::string::npos);
  EXPECT_NE(message(head + "0,0,1,0,0.1,0,0\n0,abc,1,0,0,0,0\n").find("bad.csv:3: 'abc'"), std::string::npos);
  EXPECT_NE(message(head + "0,0,2,0,0,0,0\n").find("action 2"), std::string::npos);
  EXPECT_NE(message(head + "0,0,1,0,0,0,2\n").find("terminal"), std::string::npos);
  EXPECT_NE(message(head + "nan,0,1,0,0,0,0\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(message(head).find("no transitions"), std::string::npos);
  const std::string full = "p,p_dot,action,reward,next_p,next_p_dot,terminal,episode,draw\n";
  EXPECT_NE(message(full + "0,0,1,0,0,0,0,0.5,0\n").find("episode '0.5'"), std::string::npos);
  EXPECT_NE(message(full + "0,0,1,0,0,0,0,0,-1\n").find("draw '-1'"), std::string::npos);
  EXPECT_NE(message(full + "0,0,1,0,0,0,0\n").find("has 7 columns, the header 9"), std::string::npos);
  EXPECT_THROW(read_transitions_csv("/nonexistent/t.csv", *domain), InputError);
}

}  // namespace
}  // namespace apibrm::experiments
