#pragma once
// A console reporter that also keeps the median of each benchmark's repetitions (or its
// single run), in the benchmark's time unit per iteration, keyed "BM_Name/args" ("BM_Name"
// for one without arguments): what the benchmarks' closing tables and CSV files are made of.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace formsim::bench {

class MedianCollector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> usPerIteration;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (median || run.run_type == Run::RT_Iteration) {
        const std::string& args = run.run_name.args;
        const std::string key = run.run_name.function_name + (args.empty() ? "" : "/" + args);
        if (median || !usPerIteration.count(key)) usPerIteration[key] = run.GetAdjustedRealTime();
      }
    }
  }
};

}  // namespace formsim::bench
