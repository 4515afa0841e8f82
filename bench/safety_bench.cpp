// The safety layer's cost: formsim's full step at N robots with [control.safety] off and
// on, on the same team (a grid formation 1 m apart on a line, so that each robot senses
// about a dozen others within the default 2 m range and solves its QP every sample).
// Target: at N = 1000, on <= 1.3x off. Both run in this process with random
// interleaving, and the ratio is of the two medians of one run; it is never a test.
// Run:  build/bench/formsim_safety_bench --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
#include "bench_args.hpp"
#include "bench_scenes.hpp"
#include "median_collector.hpp"

#include <benchmark/benchmark.h>
#include <formsim/engine/simulation.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

namespace {

using namespace formsim;

// One controller sample (5 physics steps) of the whole stack.
void step(benchmark::State& state, bool safety) {
  const int n = static_cast<int>(state.range(0));
  engine::SimulationDef def = bench::gridTeam(n, 1.0);
  def.duration = 1e6;  // never finishes inside the benchmark
  def.safety.enabled = safety;
  engine::Simulation sim(def);
  for (int i = 0; i < 20; ++i) sim.advance();  // past the start-up transient
  for (auto _ : state) sim.advance();
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(n) * def.stepsPerSample,
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

void BM_StepSafetyOff(benchmark::State& state) { step(state, false); }
void BM_StepSafetyOn(benchmark::State& state) { step(state, true); }

BENCHMARK(BM_StepSafetyOff)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepSafetyOn)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);


}  // namespace

int main(int argc, char** argv) {
  const std::string csvPath = formsim::bench::csvPathArgument(argc, argv, "safety_bench.csv");
  benchmark::Initialize(&argc, argv);
  formsim::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::ofstream csv(csvPath);
  csv << "robots,off_us_per_sample,on_us_per_sample,ratio\n";
  std::printf("\nus per controller sample (medians)\n%8s %12s %12s %8s\n", "robots", "layer off", "layer on", "on/off");
  for (int n : {100, 1000}) {
    const std::string arg = std::to_string(n);
    auto& t = reporter.usPerIteration;
    if (!t.count("BM_StepSafetyOff/" + arg) || !t.count("BM_StepSafetyOn/" + arg)) continue;
    const double off = t["BM_StepSafetyOff/" + arg], on = t["BM_StepSafetyOn/" + arg];
    std::printf("%8d %12.1f %12.1f %8.3f\n", n, off, on, on / off);
    csv << n << "," << off << "," << on << "," << on / off << "\n";
  }
  std::printf("target at 1000 robots: on/off <= 1.3. CSV in %s\n", csvPath.c_str());
  return 0;
}
