// How formsim scales with the team: N = 10 ... 100,000 robots in a sparse grid (2 m
// apart, every robot its own Box2D island) and a crowded one (0.3 m apart, chassis of
// 0.33 m: every robot in contact with its neighbours). Each case is a scenario loaded from
// TOML text (k-nearest graphs, as grid100) in a child process of its own, so that its peak
// memory (getrusage of the child) is that case's alone. Per case: load time (parse, graphs,
// Box2D bodies), ns per robot-step of the simulation step (median of repetitions), the
// real-time factor that gives, and peak resident memory; then, per layout, how much the
// cost per robot-step grows from 1,000 to 100,000 robots.
// Run:  build/bench/formsim_scale_bench [--min-robots=N] [--max-robots=N] [--layout=sparse|crowded]
//                                        [--repetitions=R] [--threads=T] [--csv=FILE]
// (--min-robots, --max-robots and --layout pick cases, to profile one alone.)
#include <formsim/engine/simulation.hpp>
#include <formsim/scenarios/loader.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace formsim;
using Clock = std::chrono::steady_clock;

struct Options {
  long minRobots = 0, maxRobots = 100000;
  std::string layout;  // empty: both
  int repetitions = 3;
  int threads = 1;
  std::string csv = "scale_bench.csv";
};

struct CaseResult {
  double loadSeconds = 0.0;
  double nsPerRobotStep = 0.0;
  int failed = 0;  // the run stopped (non-finite state) or did not load
};

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A k-nearest grid team of n robots `spacing` m apart on a line at 0.1 m/s.
std::string teamText(long n, double spacing, double duration, int threads) {
  const long columns = static_cast<long>(std::ceil(std::sqrt(static_cast<double>(n))));
  const long rows = (n + columns - 1) / columns;
  const double halfX = spacing * static_cast<double>(columns) / 2 + 20, halfY = spacing * static_cast<double>(rows) / 2 + 20;
  char text[1024];
  std::snprintf(text, sizeof text, R"([simulation]
duration = %.17g
threads = %d
[limits]
max_robots = %ld
[world]
bounds = [[%.17g, %.17g], [%.17g, %.17g]]
[trajectory]
kind = "line"
speed = 0.1
[formation]
shape = "grid"
size = %.17g
columns = %ld
[team]
count = %ld
leaders = [1, %ld, %ld, %ld]
follower_kind = "intelligent"
[estimation.graph]
topology = "k_nearest"
k = 8
[control.graph]
topology = "k_nearest"
k = 4
bidirectional = true
[output]
timeseries = false
)",
                duration, threads, std::max(n, 20000L), -halfX, -halfY, halfX, halfY, spacing, columns, n,
                std::min(columns, n), std::max(1L, n - columns + 1), n);
  return text;
}

// Samples per repetition: about 3 million robot-steps, at least 2 samples.
long samplesPerRepetition(long n) { return std::max(2L, 3000000L / (5 * n)); }

CaseResult runCase(long n, double spacing, const Options& options) {
  constexpr int kWarmUp = 5;
  const long samples = samplesPerRepetition(n);
  const double duration = 0.05 * static_cast<double>(kWarmUp + samples * options.repetitions + 2);
  CaseResult result;
  const Clock::time_point loadStart = Clock::now();
  scenarios::LoadResult loaded = scenarios::loadScenarioText(teamText(n, spacing, duration, options.threads), "scale.toml");
  if (!loaded.ok()) {
    for (const scenarios::Diagnostic& d : loaded.diagnostics) std::fprintf(stderr, "%s\n", d.format().c_str());
    result.failed = 1;
    return result;
  }
  engine::Simulation sim(loaded.scenario->sim);
  result.loadSeconds = secondsSince(loadStart);
  for (int i = 0; i < kWarmUp; ++i) sim.advance();
  std::vector<double> perStep;
  for (int r = 0; r < options.repetitions; ++r) {
    const Clock::time_point start = Clock::now();
    for (long s = 0; s < samples; ++s) sim.advance();
    perStep.push_back(secondsSince(start) * 1e9 / (static_cast<double>(samples) * sim.def().stepsPerSample * n));
  }
  std::sort(perStep.begin(), perStep.end());
  result.nsPerRobotStep = perStep[perStep.size() / 2];
  result.failed = sim.failure() ? 1 : 0;
  return result;
}

// Runs one case in a child process; its peak memory is the child's maximum resident set.
bool runInChild(long n, double spacing, const Options& options, CaseResult& result, double& peakMb) {
  int pipeEnds[2];
  if (pipe(pipeEnds) != 0) return false;
  const pid_t child = fork();
  if (child < 0) return false;
  if (child == 0) {
    close(pipeEnds[0]);
    const CaseResult r = runCase(n, spacing, options);
    const bool written = write(pipeEnds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
    _exit(written ? 0 : 1);
  }
  close(pipeEnds[1]);
  const bool read = ::read(pipeEnds[0], &result, sizeof result) == static_cast<ssize_t>(sizeof result);
  close(pipeEnds[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  peakMb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
  return read && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

Options parseOptions(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--min-robots=", 0) == 0) options.minRobots = std::stol(arg.substr(13));
    if (arg.rfind("--max-robots=", 0) == 0) options.maxRobots = std::stol(arg.substr(13));
    if (arg.rfind("--layout=", 0) == 0) options.layout = arg.substr(9);
    if (arg.rfind("--repetitions=", 0) == 0) options.repetitions = std::max(1, std::stoi(arg.substr(14)));
    if (arg.rfind("--threads=", 0) == 0) options.threads = std::max(1, std::stoi(arg.substr(10)));
    if (arg.rfind("--csv=", 0) == 0) options.csv = arg.substr(6);
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  std::ofstream csv(options.csv);
  csv << "layout,robots,threads,load_s,ns_per_robot_step,realtime_factor,peak_mb,failed\n";
  std::printf("%8s %8s %8s %10s %18s %12s %10s\n", "layout", "robots", "threads", "load s", "ns/robot-step",
              "x real time", "peak MB");
  for (const auto& [layout, spacing] : {std::pair{"sparse", 2.0}, std::pair{"crowded", 0.3}}) {
    if (!options.layout.empty() && options.layout != layout) continue;
    std::map<long, double> nsOf;  // robots -> ns per robot-step, cases that ran to the end
    for (long n : {10L, 100L, 1000L, 10000L, 100000L}) {
      if (n < options.minRobots || n > options.maxRobots) continue;
      CaseResult r;
      double peakMb = 0.0;
      if (!runInChild(n, spacing, options, r, peakMb)) r.failed = 1;
      const double realtime = 1e9 / (r.nsPerRobotStep * static_cast<double>(n) * 100.0);  // h = 0.01 s
      std::printf("%8s %8ld %8d %10.3f %18.1f %12.2f %10.1f%s\n", layout, n, options.threads, r.loadSeconds,
                  r.nsPerRobotStep, realtime, peakMb, r.failed ? "  (failed)" : "");
      std::fflush(stdout);
      csv << layout << "," << n << "," << options.threads << "," << r.loadSeconds << "," << r.nsPerRobotStep << ","
          << realtime << "," << peakMb << "," << r.failed << "\n";
      if (!r.failed) nsOf[n] = r.nsPerRobotStep;
    }
    if (nsOf.count(1000) && nsOf.count(100000)) {
      std::printf("%8s growth of the cost per robot-step from 1,000 to 100,000 robots: %.2fx\n", layout,
                  nsOf[100000] / nsOf[1000]);
    }
  }
  std::printf("CSV in %s\n", options.csv.c_str());
  return 0;
}
