// What a scheme costs: formsim's full step at N robots with the default scheme (the
// engine's own code), the same scheme through the interface (engine/src/schemes/
// sorensen_ren.cpp), and the two baselines, on the same team. All run in this process with
// random interleaving; the ratios are of the medians of one run; it is never a test.
// Run:  build/bench/formsim_scheme_bench --benchmark_repetitions=9 --benchmark_enable_random_interleaving=true
#include "bench_args.hpp"
#include "bench_scenes.hpp"
#include "median_collector.hpp"
#include "schemes/builtin_schemes.hpp"

#include <benchmark/benchmark.h>
#include <formsim/engine/scheme_registry.hpp>
#include <formsim/engine/simulation.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

using namespace formsim;

const char* const kSchemes[] = {"default", "interface", "leader_follower", "reference_broadcast"};

std::shared_ptr<const engine::Scheme> schemeOf(int which) {
  if (which == 0) return nullptr;
  if (which == 1) return std::make_shared<engine::SorensenRenScheme>();
  const engine::SchemeEntry* entry = engine::findScheme(kSchemes[which]);
  return entry->make(engine::withDefaults(*entry, {}));
}

// One controller sample (5 physics steps) of the whole stack.
void BM_Scheme(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  engine::SimulationDef def = bench::sparseTeam(n);
  def.duration = 1e6;  // never finishes inside the benchmark
  def.scheme = schemeOf(static_cast<int>(state.range(1)));
  engine::Simulation sim(def);
  for (int i = 0; i < 20; ++i) sim.advance();  // past the start-up transient
  for (auto _ : state) sim.advance();
  state.SetLabel(kSchemes[state.range(1)]);
}

BENCHMARK(BM_Scheme)->ArgsProduct({{100, 1000}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  const std::string csvPath = formsim::bench::csvPathArgument(argc, argv, "scheme_bench.csv");
  benchmark::Initialize(&argc, argv);
  formsim::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::ofstream csv(csvPath);
  csv << "robots,scheme,us_per_sample,ratio_to_default\n";
  std::printf("\nus per controller sample (medians), and the ratio to the default scheme's\n%8s %20s %12s %8s\n",
              "robots", "scheme", "us", "ratio");
  for (int n : {100, 1000}) {
    auto& t = reporter.usPerIteration;
    const std::string base = "BM_Scheme/" + std::to_string(n) + "/0";
    if (!t.count(base)) continue;
    for (int which = 0; which < 4; ++which) {
      const std::string key = "BM_Scheme/" + std::to_string(n) + "/" + std::to_string(which);
      if (!t.count(key)) continue;
      std::printf("%8d %20s %12.1f %8.3f\n", n, kSchemes[which], t[key], t[key] / t[base]);
      csv << n << "," << kSchemes[which] << "," << t[key] << "," << t[key] / t[base] << "\n";
    }
  }
  std::printf("CSV in %s\n", csvPath.c_str());
  return 0;
}
