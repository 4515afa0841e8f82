// The robot stack on 1 and 2 threads (simulation.threads), 10,000 robots of the sparse
// team, one controller sample an iteration; Box2D's step is on one thread in both.
// Run:  build/bench/formsim_threads_bench --benchmark_repetitions=5
// The line at the end gives the medians and the speed-up, and how far apart the two
// cores were (a cache line's round trip between them, before and after): two threads
// gain less when every line they share crosses dies. threads_bench.csv holds them.
#include "bench_args.hpp"
#include "bench_scenes.hpp"
#include "core_round_trip.hpp"

#include <benchmark/benchmark.h>
#include <formsim/engine/simulation.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

namespace {

using namespace formsim;

constexpr int kRobots = 10000;

void BM_FormsimStepThreads(benchmark::State& state) {
  engine::SimulationDef def = bench::sparseTeam(kRobots);
  def.duration = 1e6;  // never finishes inside the benchmark
  def.threads = static_cast<int>(state.range(0));
  engine::Simulation sim(def);
  for (int i = 0; i < 20; ++i) sim.advance();  // past the start-up transient
  for (auto _ : state) sim.advance();
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(kRobots) * def.stepsPerSample,
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FormsimStepThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The median of each thread count's repetitions (or its single run).
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  std::map<int, double> msPerSample;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (!median && run.run_type != Run::RT_Iteration) continue;
      const int threads = std::stoi(run.run_name.args);
      if (median || !msPerSample.count(threads)) msPerSample[threads] = run.GetAdjustedRealTime();
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const std::string csvPath = formsim::bench::csvPathArgument(argc, argv, "threads_bench.csv");
  benchmark::Initialize(&argc, argv);
  MedianCollector reporter;
  const double tripBefore = formsim::bench::coreRoundTripNs();
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double tripAfter = formsim::bench::coreRoundTripNs();
  auto& ms = reporter.msPerSample;
  if (!ms.count(1) || !ms.count(2)) return 0;
  const double steps = 5.0 * kRobots;  // robot-steps per sample
  const double speedup = ms[1] / ms[2];
  std::printf("\n%d robots, ns per robot-step (medians): 1 thread %.1f, 2 threads %.1f; speed-up %.2fx\n", kRobots,
              ms[1] * 1e6 / steps, ms[2] * 1e6 / steps, speedup);
  std::printf("a cache line's round trip between the first two cores: %.0f ns before, %.0f ns after\n", tripBefore,
              tripAfter);
  std::ofstream csv(csvPath);
  csv << "robots,ns_1_thread,ns_2_threads,speedup,core_round_trip_before_ns,core_round_trip_after_ns\n"
      << kRobots << "," << ms[1] * 1e6 / steps << "," << ms[2] * 1e6 / steps << "," << speedup << "," << tripBefore
      << "," << tripAfter << "\n";
  std::printf("CSV in %s\n", csvPath.c_str());
  return 0;
}
