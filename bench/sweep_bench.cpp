// Sweep throughput: 200 short runs (a 10 x 20 sweep of the loss x delay base scenario,
// 10 s each) with 1 job and with 2 jobs, a few repetitions each; reports the median
// runs per second and the ratio (target: >= 1.8x on 2 free cores). Writes
// sweep_bench.csv where it runs. Run by hand, never by CI:
//   build/bench/formsim_sweep_bench [repetitions] [max_jobs]
#include <formsim/scenarios/sweep.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace formsim::scenarios;

SweepDef benchSweep() {
  SweepDef s;
  s.name = "sweep-bench";
  s.scenarioPath = std::string(FORMSIM_SCENARIO_DIR) + "/sweeps/two_leaders_comm.toml";
  s.fixedOverrides = {"simulation.duration=10"};
  SweepAxis loss;
  loss.name = "loss";
  loss.key = "faults.0.probability";
  for (int i = 0; i < 10; ++i) {
    loss.values.push_back(std::to_string(0.08 * i));
    loss.labels.push_back(loss.values.back());
  }
  s.axes.push_back(loss);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) s.seeds.push_back(seed);
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int maxJobs = argc > 2 ? std::max(2, std::atoi(argv[2])) : 2;
  const SweepDef sweep = benchSweep();
  const std::size_t runs = sweepPointCount(sweep);
  const fs::path scratch = fs::temp_directory_path() / "formsim-sweep-bench";
  std::ofstream csv("sweep_bench.csv");
  csv << "jobs,repetition,runs,seconds,runs_per_s\n";
  std::map<int, double> medianSeconds;
  for (int jobs = 1; jobs <= maxJobs; jobs *= 2) {
    std::vector<double> seconds;
    for (int r = 0; r < repetitions; ++r) {
      fs::remove_all(scratch);  // a fresh folder: nothing to resume
      SweepRunOptions options;
      options.outDir = scratch.string();
      options.jobs = jobs;
      const auto start = std::chrono::steady_clock::now();
      const SweepRunReport report = runSweep(sweep, options);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!report.ok || report.ran != runs) {
        std::fprintf(stderr, "sweep failed: %s\n", report.error.c_str());
        return 1;
      }
      seconds.push_back(s);
      csv << jobs << "," << r << "," << runs << "," << s << "," << runs / s << "\n";
      std::printf("jobs %d, repetition %d: %zu runs in %.3f s (%.1f runs/s)\n", jobs, r, runs, s, runs / s);
    }
    medianSeconds[jobs] = median(seconds);
  }
  fs::remove_all(scratch);
  const double ratio = medianSeconds[1] / medianSeconds[2];
  std::printf("median: jobs 1 %.3f s, jobs 2 %.3f s: throughput ratio %.2fx (target >= 1.8x)\n", medianSeconds[1],
              medianSeconds[2], ratio);
  for (const auto& [jobs, s] : medianSeconds)
    csv << jobs << ",median," << runs << "," << s << "," << runs / s << "\n";
  csv << "ratio_2_over_1,," << runs << ",," << ratio << "\n";
  return 0;
}
