// Google Benchmark main with a console reporter that also prints throughput ratios of the runs.
// Source: dsloc benchmark convention: ratios are taken between runs of the same process.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dsloc {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      real_ns_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Prints time(denominator) / time(numerator), i.e. how many times faster `fast` is than `slow`.
  void PrintRatios(const std::vector<std::pair<std::string, std::string>>& fast_slow) const {
    for (const auto& [fast, slow] : fast_slow) {
      const auto f = real_ns_.find(fast), s = real_ns_.find(slow);
      if (f == real_ns_.end() || s == real_ns_.end() || f->second <= 0.0) continue;
      std::printf("ratio %s is %.2fx faster than %s\n", fast.c_str(), s->second / f->second,
                  slow.c_str());
    }
  }

 private:
  std::map<std::string, double> real_ns_;
};

}  // namespace dsloc
