// formsim's full step against a bare Box2D step on the same bodies, for N robots.
//
// Both run in this one process on the same Box2D build (with the same b2Timer choice),
// so the ratio is formsim's own overhead: communication, estimator, controller, drive
// train, metrics. Run:  build/bench/formsim_step_bench --benchmark_repetitions=5
// The table at the end gives the median time per robot-step and the ratio.
#include "bench_args.hpp"
#include "bench_scenes.hpp"
#include "median_collector.hpp"

#include <benchmark/benchmark.h>
#include <box2d/box2d.h>
#include "physics_world.hpp"
#include <formsim/engine/simulation.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

namespace {

using namespace formsim;

// Bare Box2D: the same chassis bodies, held at the speed the team drives by one impulse a
// step each (as a driving robot's tyres push it), no controller, no tyres. A constant push
// instead sped them up and spun them faster without end: the faster they went the more
// often each left its broad-phase box, the larger their angles the slower their sines, and
// the step's cost grew with how long the benchmark ran (from 451 to 647 us for 1,000
// robots between 0.1 and 6 s of it; in a 6 s run, Box2D's tree re-insertions took 12 % of
// it against 3 % now, and sines of angles 13 % against 2 %).
void bareBox2D(benchmark::State& state, bool stockTimers) {
  engine::PhysicsWorld::setBox2DProfiling(stockTimers);
  const int n = static_cast<int>(state.range(0));
  const engine::SimulationDef def = bench::sparseTeam(n);
  engine::PhysicsWorld world(def.world);
  std::vector<b2Body*> bodies;
  for (const engine::RobotDef& r : def.robots) bodies.push_back(world.addRobot(r.type, r.startPose));
  const double h = def.physicsStep;
  const b2Vec2 cruise(static_cast<float>(def.trajectory.speed), 0.0f);  // the reference's velocity
  for (auto _ : state) {
    for (int s = 0; s < def.stepsPerSample; ++s) {
      for (b2Body* body : bodies) {
        body->ApplyLinearImpulseToCenter(body->GetMass() * (cruise - body->GetLinearVelocity()), true);
        body->ApplyAngularImpulse(-body->GetInertia() * body->GetAngularVelocity(), true);
      }
      world.step(h);
    }
  }
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(n) * def.stepsPerSample,
                                                    benchmark::Counter::kIsIterationInvariantRate);
  engine::PhysicsWorld::setBox2DProfiling(false);
}

// As Box2D ships: its profiling timers on (gettimeofday per island per step).
void BM_BareBox2DStock(benchmark::State& state) { bareBox2D(state, true); }
// With the same quiet timers formsim uses.
void BM_BareBox2D(benchmark::State& state) { bareBox2D(state, false); }

// formsim: one controller sample (stepsPerSample physics steps) of the whole stack.
void BM_FormsimStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  engine::SimulationDef def = bench::sparseTeam(n);
  def.duration = 1e6;  // never finishes inside the benchmark
  engine::Simulation sim(def);
  for (int i = 0; i < 20; ++i) sim.advance();  // past the start-up transient
  for (auto _ : state) sim.advance();
  state.counters["robot_steps"] = benchmark::Counter(static_cast<double>(n) * def.stepsPerSample,
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_BareBox2DStock)->Arg(4)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareBox2D)->Arg(4)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FormsimStep)->Arg(4)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  const std::string csvPath = formsim::bench::csvPathArgument(argc, argv, "step_bench.csv");
  benchmark::Initialize(&argc, argv);
  formsim::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::ofstream csv(csvPath);
  csv << "robots,stock_box2d_ns,bare_box2d_ns,formsim_ns,ratio_to_stock,ratio_to_bare,formsim_realtime_factor\n";
  std::printf("\nns per robot-step (medians)\n%8s %12s %12s %10s %15s %14s %12s\n", "robots", "stock Box2D",
              "bare Box2D", "formsim", "formsim/stock", "formsim/bare", "x real time");
  for (int n : {4, 100, 1000, 10000}) {
    const std::string arg = std::to_string(n);
    auto& times = reporter.usPerIteration;
    if (!times.count("BM_BareBox2D/" + arg) || !times.count("BM_FormsimStep/" + arg) ||
        !times.count("BM_BareBox2DStock/" + arg))
      continue;
    const double steps = 5.0 * n;  // robot-steps per iteration: stepsPerSample * n
    const double stock = 1e3 * times["BM_BareBox2DStock/" + arg] / steps;  // us to ns
    const double bare = 1e3 * times["BM_BareBox2D/" + arg] / steps;
    const double full = 1e3 * times["BM_FormsimStep/" + arg] / steps;
    const double realtime = 0.05 / (full * steps * 1e-9);  // one iteration simulates 0.05 s
    std::printf("%8d %12.1f %12.1f %10.1f %15.3f %14.3f %12.2f\n", n, stock, bare, full, full / stock,
                full / bare, realtime);
    csv << n << "," << stock << "," << bare << "," << full << "," << full / stock << "," << full / bare << ","
        << realtime << "\n";
  }
  std::printf("stock: Box2D's profiling timers on; bare: off, as in formsim. CSV in %s\n", csvPath.c_str());
  return 0;
}
