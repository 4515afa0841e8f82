// formsim run: one scenario, headless, with its outputs.
#include "cli_support.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

#include <formsim/scenarios/runner.hpp>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

namespace formsim::app {

namespace {

std::atomic<bool> gStopRequested{false};
extern "C" void requestStop(int) { gStopRequested.store(true); }

struct RunArguments {
  std::string scenario;
  std::string outDir;
  std::vector<std::string> overrides;
  long long seed = -1;
  double duration = -1.0;
  bool quiet = false;
  bool digest = false;
};

void printSummaryTable(const scenarios::ScenarioDef& scenario, const engine::Simulation& sim,
                       const scenarios::RunReport& report, const std::string& outDir) {
  std::printf("%s: %zu robots, %.1f s simulated in %.3f s (%.0fx real time), seed %llu\n",
              scenario.name.c_str(), sim.def().robots.size(), sim.time(), report.wallSeconds,
              report.wallSeconds > 0 ? sim.time() / report.wallSeconds : 0.0,
              static_cast<unsigned long long>(sim.def().seed));
  std::printf("  %-22s %10s %10s %10s %13s %12s\n", "metric (team)", "mean", "max", "final", "settled_mean",
              "settled_max");
  for (engine::Metric m : engine::kAllMetrics) {
    const engine::MetricSummary s = sim.teamSummary(m);
    std::printf("  %-22s %10.5f %10.5f %10.5f %13.5f %12.5f\n", std::string(engine::metricName(m)).c_str(),
                s.mean, s.max, s.final, s.settledMean, s.settledMax);
  }
  if (!outDir.empty()) std::printf("  outputs in %s/ (summary.json, timeseries.csv, events.jsonl)\n", outDir.c_str());
}

int runScenario(const RunArguments& args) {
  std::vector<std::string> overrides;
  // --seed and --duration are shorthands for --set, so they are checked like the file.
  if (args.seed >= 0) overrides.push_back("simulation.seed=" + std::to_string(args.seed));
  if (args.duration >= 0) overrides.push_back("simulation.duration=" + std::to_string(args.duration));
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  std::vector<std::string> warnings;
  auto scenario = loadAndReport(args.scenario, overrides, &warnings);
  if (!scenario) return kExitBadInput;

  const std::string outDir = args.outDir.empty() ? "runs/" + scenario->name : args.outDir;
  scenarios::ScenarioRunner runner(*scenario);
  scenarios::RunOptions options;
  options.outDir = outDir;
  options.stop = &gStopRequested;
  options.warnings = warnings;
  if (!args.quiet && isatty(STDERR_FILENO)) options.progress = &std::cerr;
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  const scenarios::RunReport report = runner.run(options);
  if (!report.completed) {
    std::cerr << "formsim run: " << args.scenario << ": " << report.error << "; no outputs were written\n";
    return gStopRequested.load() ? kExitInterrupted : kExitFailure;
  }
  if (args.digest) std::printf("%s\n", report.digest.c_str());
  if (!args.quiet) printSummaryTable(*scenario, runner.simulation(), report, outDir);
  return kExitOk;
}

}  // namespace

CommandAction addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* run = app.add_subcommand("run", "Run a scenario headless and write its outputs");
  run->footer("Writes DIR/summary.json, DIR/timeseries.csv and DIR/events.jsonl (docs/outputs.md).\n"
              "Files appear only when the run completes. Example:\n"
              "  formsim run scenarios/paper/case1.toml --out runs/case1 --set estimation.gamma=3");
  run->add_option("scenario", args->scenario, "Scenario TOML file")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", args->outDir, "Output directory (default: runs/<scenario name>)");
  run->add_option("--seed", args->seed, "Seed, overriding simulation.seed")->check(CLI::NonNegativeNumber);
  run->add_option("--duration", args->duration, "Simulated seconds, overriding simulation.duration")
      ->check(CLI::PositiveNumber);
  run->add_option("--set", args->overrides, "Override a scenario value: key.path=value (repeatable)")
      ->allow_extra_args(false);
  run->add_flag("--quiet,-q", args->quiet, "Print nothing but errors");
  run->add_flag("--digest", args->digest, "Print the digest of the recorded results");
  return [args] { return runScenario(*args); };
}

}  // namespace formsim::app
