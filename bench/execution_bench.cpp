// The cost of running robots on their own clocks (docs/spec.md, section 7) against the
// lock-step sample, for the same team: N robots of bench::sparseTeam, one controller sample
// per iteration. "clocks" is the asynchronous step with every effect of the AmigoBot lab
// profile on (clock offset, skew, phase, jitter, overruns, lognormal message latency, loss,
// encoder calibration, motor latency and acceleration limit). Run:
//   build/bench/formsim_execution_bench --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
// It prints the medians and their ratio, and writes execution_bench.csv.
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

engine::DistributionDef normal(double mean, double std) {
  engine::DistributionDef d;
  d.kind = engine::DistributionKind::kNormal;
  d.mean = mean;
  d.std = std;
  return d;
}

engine::DistributionDef lognormal(double min, double median, double sigma) {
  engine::DistributionDef d;
  d.kind = engine::DistributionKind::kLognormal;
  d.min = min;
  d.median = median;
  d.sigma = sigma;
  return d;
}

// The values of scenarios/profiles/amigobot_lab.toml.
void onLabClocks(engine::ExecutionDef& e) {
  e.clock.offset = normal(0.0, 0.003);
  e.clock.skewPpm = normal(0.0, 30.0);
  e.clock.phase.kind = engine::DistributionKind::kUniform;
  e.clock.phase.max = 1.0;
  e.clock.jitter = lognormal(0.0, 0.001, 0.8);
  e.clock.overrunProbability = 0.005;
  e.clock.overrun.kind = engine::DistributionKind::kExponential;
  e.clock.overrun.mean = 0.02;
  e.messages.latency = lognormal(0.002, 0.006, 0.7);
  e.messages.loss = 0.01;  // the profile has none (TCP); here the loss draw is paid too
  e.messages.estimate = engine::SentEstimate::kCurrent;
  e.encoders.wheelDiameterError = normal(0.0, 0.001);
  e.motors.commandLatency = 0.03;
  e.motors.maxAcceleration = 0.3;
}

void step(benchmark::State& state, bool clocks) {
  const int n = static_cast<int>(state.range(0));
  engine::SimulationDef def = bench::sparseTeam(n);
  def.duration = 1e6;  // never finishes inside the benchmark
  if (clocks) onLabClocks(def.execution);
  engine::Simulation sim(def);
  for (int i = 0; i < 20; ++i) sim.advance();  // past the start-up transient
  for (auto _ : state) sim.advance();
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(n) * def.stepsPerSample,
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LockStep(benchmark::State& state) { step(state, false); }
void BM_RobotClocks(benchmark::State& state) { step(state, true); }

BENCHMARK(BM_LockStep)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RobotClocks)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  formsim::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::ofstream csv("execution_bench.csv");
  csv << "robots,lock_step_us,robot_clocks_us,ratio\n";
  std::printf("\nmedian us per controller sample\n%8s %12s %14s %8s\n", "robots", "lock-step", "robot clocks", "ratio");
  for (int n : {100, 1000}) {
    const std::string arg = std::to_string(n);
    if (!reporter.usPerIteration.count("BM_LockStep/" + arg) || !reporter.usPerIteration.count("BM_RobotClocks/" + arg)) continue;
    const double lock = reporter.usPerIteration["BM_LockStep/" + arg], clocks = reporter.usPerIteration["BM_RobotClocks/" + arg];
    std::printf("%8d %12.1f %14.1f %8.2f\n", n, lock, clocks, clocks / lock);
    csv << n << "," << lock << "," << clocks << "," << clocks / lock << "\n";
  }
  return 0;
}
