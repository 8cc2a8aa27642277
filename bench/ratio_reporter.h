// Console output of Google Benchmark plus, at the end, a table computed from the measured times
// (the peer comparisons of bench/ are printed as ratios in the same run). Subclasses print the table
// in finish(); times are keyed by the benchmark name without its /min_time and /manual_time suffixes.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace apibrm::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      std::string name = r.benchmark_name();
      name = name.substr(0, name.find("/min_time"));
      name = name.substr(0, name.find("/manual_time"));
      times_[name] = r.GetAdjustedRealTime();
      for (const auto& [key, counter] : r.counters) counters_[name][key] = counter.value;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    finish();
  }

 protected:
  virtual void finish() = 0;
  // Time (in the benchmark's unit) and a counter of a run, 0 when absent.
  double time(const std::string& name) const {
    auto it = times_.find(name);
    return it == times_.end() ? 0.0 : it->second;
  }
  double counter(const std::string& name, const std::string& key) const {
    auto it = counters_.find(name);
    if (it == counters_.end()) return 0.0;
    auto jt = it->second.find(key);
    return jt == it->second.end() ? 0.0 : jt->second;
  }

 private:
  std::map<std::string, double> times_;
  std::map<std::string, std::map<std::string, double>> counters_;
};

}  // namespace apibrm::bench
