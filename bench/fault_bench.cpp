// The fault layer's cost on a step, at N = 1000: with faults scheduled but none active,
// and with Bernoulli loss on every link of both graphs, against the same step with no
// fault scheduler at all. Run: build/bench/formsim_fault_bench --benchmark_repetitions=5
#include "bench_args.hpp"
#include "median_collector.hpp"
#include "bench_scenes.hpp"

#include <benchmark/benchmark.h>
#include <formsim/engine/simulation.hpp>
#include <formsim/faults/scheduler.hpp>

#include <cstdio>
#include <fstream>
#include <map>

namespace {

using namespace formsim;

constexpr int kRobots = 1000;

enum class Load { kNoScheduler, kIdle, kBernoulliEverywhere };

void stepWithFaults(benchmark::State& state, Load load) {
  engine::SimulationDef def = bench::sparseTeam(kRobots);
  def.duration = 1e6;
  std::vector<faults::FaultDef> faults;
  if (load == Load::kIdle) {
    // Ten faults that start long after the benchmark ends: the scheduler is consulted
    // every sample and has nothing to do.
    for (int i = 0; i < 10; ++i) {
      faults::FaultDef f;
      f.id = "later" + std::to_string(i);
      f.settings = faults::makeFault(faults::FaultKind::kRobotLoss).settings;
      f.at.value = 1e5;
      f.targets.push_back({faults::TargetSpec::Kind::kRobot, i + 1});
      faults.push_back(f);
    }
  } else if (load == Load::kBernoulliEverywhere) {
    faults::FaultDef f;
    f.id = "loss";
    f.settings = faults::makeFault(faults::FaultKind::kLinkDropout).settings;
    f.as<faults::LinkDropout>().mode = faults::DropoutMode::kBernoulli;
    f.as<faults::LinkDropout>().probability = 0.2;
    f.at.value = 0.0;
    faults.push_back(f);
  }
  engine::Simulation sim(def);
  faults::FaultScheduler scheduler(sim.def(), faults);
  engine::SampleHook* hook = load == Load::kNoScheduler ? nullptr : &scheduler;
  for (int i = 0; i < 20; ++i) sim.advance(hook);
  // Events are drained as the runner drains them, so they do not pile up.
  for (auto _ : state) {
    sim.advance(hook);
    benchmark::DoNotOptimize(sim.takeEvents());
    benchmark::DoNotOptimize(scheduler.takeEvents());
  }
}

void BM_NoFaultLayer(benchmark::State& s) { stepWithFaults(s, Load::kNoScheduler); }
void BM_FaultsIdle(benchmark::State& s) { stepWithFaults(s, Load::kIdle); }
void BM_BernoulliOnEveryLink(benchmark::State& s) { stepWithFaults(s, Load::kBernoulliEverywhere); }
BENCHMARK(BM_NoFaultLayer)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FaultsIdle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BernoulliOnEveryLink)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  const std::string csvPath = formsim::bench::csvPathArgument(argc, argv, "fault_bench.csv");
  benchmark::Initialize(&argc, argv);
  formsim::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double base = reporter.usPerIteration["BM_NoFaultLayer"];
  if (base <= 0) return 0;
  const double idle = reporter.usPerIteration["BM_FaultsIdle"] / base;
  const double loss = reporter.usPerIteration["BM_BernoulliOnEveryLink"] / base;
  std::printf("\n1000 robots, one controller sample (medians):\n");
  std::printf("  faults scheduled, none active: %.3f x the step without a fault layer (+%.1f%%)\n", idle, (idle - 1) * 100);
  std::printf("  Bernoulli loss on every link:  %.3f x (+%.1f%%)\nCSV in %s\n", loss, (loss - 1) * 100, csvPath.c_str());
  std::ofstream(csvPath) << "case,ratio_to_no_fault_layer\nidle," << idle << "\nbernoulli_every_link," << loss << "\n";
  return 0;
}
