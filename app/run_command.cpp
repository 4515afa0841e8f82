// formsim run: one scenario, headless, with its outputs.
#include "cli_support.hpp"
#if FORMSIM_HAVE_RENDER
#include "recording.hpp"
#endif
#include "commands.hpp"
#include "exit_codes.hpp"
#include "progress_line.hpp"
#include "run_budget.hpp"
#include "run_report.hpp"

#include <formsim/scenarios/interrupt.hpp>
#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/output_targets.hpp>
#include <formsim/scenarios/runner.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <tuple>

namespace formsim::app {

namespace {

struct RunArguments {
  std::string scenario;
  std::string outDir;
  std::vector<std::string> overrides;
  std::string seed;      // as typed: parsed exactly, then handed on losslessly
  std::string duration;
  std::string threads;   // as typed: the loader checks it as simulation.threads
  bool quiet = false;
  bool noWarnings = false;
  bool digest = false;
  std::string framesDir;
  std::string videoFile;
  std::string size;
  std::string fps;
  bool overwrite = false;
};

// --seed, --duration and --threads become the first overrides, --fps a number; nullopt (reported)
// when one is not a finite number in range.
std::optional<std::vector<std::string>> flagOverrides(const RunArguments& args, double& fps) {
  std::vector<std::string> overrides;
  std::string error;
  if (!args.seed.empty()) {
    const auto seed = parseCountArgument(args.seed, std::numeric_limits<std::int64_t>::max(), error);
    if (!seed) return std::cerr << "formsim run: --seed: " << error << "\n", std::nullopt;
    overrides.push_back("simulation.seed=" + std::to_string(*seed));
  }
  if (!args.duration.empty()) {
    const auto duration = parseNumberArgument(args.duration, 0.0, std::numeric_limits<double>::max(), true, error);
    if (!duration) return std::cerr << "formsim run: --duration: " << error << "\n", std::nullopt;
    overrides.push_back("simulation.duration=" + exactNumberText(*duration));
  }
  if (!args.threads.empty()) overrides.push_back("simulation.threads=" + args.threads);
  if (!args.fps.empty()) {
    // The same range as [render] fps.
    const auto value = parseNumberArgument(args.fps, 0.0, 240.0, true, error);
    if (!value) return std::cerr << "formsim run: --fps: " << error << " (as [render] fps)\n", std::nullopt;
    fps = *value;
  }
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  return overrides;
}

// What an interrupted or failed run leaves in DIR, said truthfully: it wrote nothing, but
// DIR may hold an earlier run's complete outputs.
std::string leftInFolder(const std::string& outDir) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::path(outDir) / "summary.json", ec))
    return "this run wrote nothing; " + scenarios::printable(outDir) + " still holds the outputs of an earlier run";
  return "no outputs were written";
}

void printSummaryTable(const scenarios::ScenarioDef& scenario, const engine::Simulation& sim,
                       const scenarios::RunReport& report, const std::string& outDir) {
  std::printf("%s: %zu robots, %.1f s simulated in %.3f s (%s real time), seed %llu\n", scenario.name.c_str(),
              sim.def().robots.size(), sim.time(), report.wallSeconds,
              formatRealtime(sim.time(), report.wallSeconds).c_str(), static_cast<unsigned long long>(sim.def().seed));
  std::printf("  %-22s %10s %10s %10s %13s %12s\n", "metric (team)", "mean", "max", "final", "settled_mean",
              "settled_max");
  for (engine::Metric m : engine::kAllMetrics) {
    const engine::MetricSummary s = sim.teamSummary(m);
    std::printf("  %-22s %10.5f %10.5f %10.5f %13.5f %12.5f\n", std::string(engine::metricName(m)).c_str(),
                s.mean, s.max, s.final, s.settledMean, s.settledMax);
  }
  printFaultLines(stdout, report.summaryJson);
  printExpectationLines(stdout, report.expectations);
  if (!outDir.empty()) std::printf("  outputs in %s/ (summary.json, timeseries.csv, events.jsonl)\n", scenarios::printable(outDir).c_str());
}

#if FORMSIM_HAVE_RENDER
// Frames and video asked for: bad input (exit 2) is found before anything runs.
std::optional<RecordingRequest> recordingRequest(const RunArguments& args, const scenarios::ScenarioDef& scenario,
                                                 std::pair<int, int> size, double fps) {
  RecordingRequest request{args.framesDir, args.videoFile, size.first, size.second, fps, args.overwrite};
  const int width = request.width > 0 ? request.width : scenario.render.width;
  const int height = request.height > 0 ? request.height : scenario.render.height;
  // H.264 in yuv420p halves the colour resolution both ways, so a video needs even sizes.
  if (!args.videoFile.empty() && (width % 2 != 0 || height % 2 != 0)) {
    std::cerr << "formsim run: --video needs an even frame size, got " << width << "x" << height
              << (args.size.empty() ? " from [render]" : "") << " (try " << width + width % 2 << "x"
              << height + height % 2 << ")\n";
    return std::nullopt;
  }
  for (const std::string& path : {args.framesDir, args.videoFile}) {
    std::error_code ec;
    if (!path.empty() && !args.overwrite && std::filesystem::exists(path, ec)) {
      std::cerr << "formsim run: " << scenarios::printable(path) << " already exists: choose another path, or pass --overwrite to "
                << "replace it\n";
      return std::nullopt;
    }
  }
  return request;
}
#endif

// Where the run would write, against what it reads and against each other: nothing it
// writes may destroy an input, another output, or anything formsim did not write.
bool outputsAreSafe(const RunArguments& args, const scenarios::ScenarioDef& scenario, const std::string& outDir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(outDir, ec) && !fs::is_directory(outDir, ec)) {
    std::cerr << "formsim run: --out " << scenarios::printable(outDir) << " exists and is not a folder\n";
    return false;
  }
  std::vector<scenarios::OutputTarget> outputs;
  for (const char* file : {"summary.json", "timeseries.csv", "events.jsonl"}) {
    outputs.push_back({fs::path(outDir) / file, "--out", false, true});
  }
  if (!args.framesDir.empty()) outputs.push_back({args.framesDir, "--frames", true, args.overwrite});
  if (!args.videoFile.empty()) outputs.push_back({args.videoFile, "--video", false, args.overwrite, "ftyp"});
  std::vector<std::string> inputs{scenario.sourcePath};
  inputs.insert(inputs.end(), scenario.profiles.begin(), scenario.profiles.end());
  const std::string problem = scenarios::checkOutputTargets(outputs, inputs);
  if (problem.empty()) return true;
  std::cerr << "formsim run: " << scenarios::printable(problem) << "; nothing was run\n";
  return false;
}

// A failed expectation is a failed run: the outputs are written, and the exit code says so.
int reportExpectations(const scenarios::RunReport& report) {
  for (const scenarios::ExpectationResult& e : report.expectations) {
    if (e.passed) continue;
    std::cerr << "formsim run: expectation failed: " << e.name;
    if (e.value) std::cerr << " (measured " << *e.value << ", threshold " << e.threshold << ")";
    std::cerr << ": " << e.account << "\n";
  }
  return report.passed() ? kExitOk : kExitFailure;
}

// The bounds before anything runs: frames and bytes.
bool withinBudget(const scenarios::ScenarioDef& scenario, const RunArguments& args, const std::string& outDir,
                  std::pair<int, int> size, double fps) {
  RunPlan plan{outDir, args.framesDir, args.videoFile, size.first > 0 ? size.first : scenario.render.width,
               size.second > 0 ? size.second : scenario.render.height, fps > 0 ? fps : scenario.render.fps,
               fps > 0 ? "--fps " + args.fps : "render.fps from " + scenario.originOf("render.fps")};
  if (fps <= 0 && scenario.originOf("render.fps").empty()) plan.fpsOrigin = "render.fps (default)";
  std::string problem = checkFrameCount(scenario, plan);
  if (problem.empty()) problem = checkDiskSpace(scenario, plan);
  if (problem.empty()) return true;
  std::cerr << "formsim run: " << scenarios::printable(args.scenario) << ": " << problem << "; nothing was run\n";
  return false;
}

int runScenario(const RunArguments& args) {
  double fps = 0.0;
  const auto overrides = flagOverrides(args, fps);
  if (!overrides) return kExitBadInput;
  std::pair<int, int> size{0, 0};
  if (!args.size.empty()) {
    const auto parsed = parseSize(args.size);
    if (!parsed) {
      std::cerr << "formsim run: --size: expected WIDTHxHEIGHT from 16x16 to 7680x4320, got \""
                << scenarios::printable(args.size) << "\"\n";
      return kExitBadInput;
    }
    size = *parsed;
  }
  std::vector<std::string> warnings;
  auto scenario = loadAndReport(args.scenario, *overrides, &warnings, !args.noWarnings);
  if (!scenario) return kExitBadInput;

  // The name is the scenario's to choose, the folder is not: one safe component of runs/.
  const std::string outDir = args.outDir.empty() ? "runs/" + scenarios::safePathComponent(scenario->name) : args.outDir;
  if (!outputsAreSafe(args, *scenario, outDir)) return kExitBadInput;
  if (!withinBudget(*scenario, args, outDir, size, fps)) return kExitBadInput;
  scenarios::ScenarioRunner runner(*scenario);
  scenarios::RunOptions options;
#if FORMSIM_HAVE_RENDER
  const std::optional<RecordingRequest> request = recordingRequest(args, *scenario, size, fps);
  if (!request) return kExitBadInput;
  std::unique_ptr<Recording> recording;
  if (request->wanted()) {
    recording = std::make_unique<Recording>(*scenario, *request);
    std::string error;
    if (!recording->open(error)) {
      std::cerr << "formsim run: " << error << "\n";
      return kExitFailure;
    }
    reportRemovedPartials("run", recording->removedStalePartials());
  }
  options.observer = recording.get();
#else
  if (!args.framesDir.empty() || !args.videoFile.empty()) {
    std::cerr << "formsim run: --frames and --video need the renderer, and this formsim was built without it "
                 "(FORMSIM_BUILD_RENDER=OFF)\n";
    return kExitBadInput;
  }
#endif
  options.outDir = outDir;
  // SIGINT/SIGTERM (main installs the handlers) and a failed recording stop the run.
  options.stop = &scenarios::interruptFlag();
  options.warnings = warnings;
  ProgressLine progress(scenario->name, std::cerr, isatty(STDERR_FILENO) != 0);
  if (!args.quiet) options.progress = [&progress](const scenarios::RunProgress& p) { progress.update(p); };
  if (!args.noWarnings) {
    options.notice = [&scenario](const std::string& notice) {
      std::cerr << scenarios::printable(scenario->sourcePath) << ": warning: " << notice << "\n";
    };
  }
  const scenarios::RunReport report = runner.run(options);
  reportRemovedPartials("run", report.removedStalePartials);
#if FORMSIM_HAVE_RENDER
  if (recording) {
    std::string error;
    if (recording->failed()) {
      // A full disk under the frames or the video: the run stopped early on purpose.
      scenarios::interruptFlag().store(false);
      recording->finish(error);
      std::cerr << "formsim run: " << scenarios::printable(error) << "; the run was stopped and "
                << leftInFolder(outDir) << "\n";
      return kExitFailure;
    }
    if (!report.completed) {
      recording->abort();
    } else if (!recording->finish(error)) {
      std::cerr << "formsim run: " << scenarios::printable(error) << "; the run's other outputs are in "
                << scenarios::printable(outDir) << "\n";
      return kExitFailure;
    } else if (!args.quiet) {
      std::printf("  %lld frames%s%s%s%s\n", static_cast<long long>(recording->frames()),
                  request->framesDir.empty() ? "" : " in ", scenarios::printable(request->framesDir).c_str(),
                  request->videoFile.empty() ? "" : ", video ", scenarios::printable(request->videoFile).c_str());
    }
  }
#endif
  if (!report.completed) {
    const bool interrupted = scenarios::interruptRequested();
    // A non-finite state keeps its log in the folder, and report.error says so.
    const bool keptLog = runner.simulation().failure().has_value();
    std::cerr << "formsim run: " << scenarios::printable(args.scenario) << ": " << scenarios::printable(report.error)
              << (keptLog ? "" : "; " + leftInFolder(outDir)) << "\n";
    return interrupted ? kExitInterrupted : kExitFailure;
  }
  if (args.digest) std::printf("%s\n", report.digest.c_str());
  if (!args.quiet) printSummaryTable(*scenario, runner.simulation(), report, outDir);
  return reportExpectations(report);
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
  run->add_option("--seed", args->seed, "Seed, overriding simulation.seed (0 .. 2^63-1)");
  run->add_option("--duration", args->duration, "Simulated seconds: --set simulation.duration=S, exactly");
  run->add_option("--threads", args->threads,
                  "Threads for the robots' part of each step: --set simulation.threads=N (results do not change)");
  run->add_option("--set", args->overrides, "Override a scenario value: key.path=value (repeatable)")
      ->allow_extra_args(false);
  run->add_flag("--quiet,-q", args->quiet, "Print nothing but warnings, errors and failed expectations");
  run->add_flag("--no-warnings", args->noWarnings,
                "Do not print the scenario's warnings (they are still logged in events.jsonl)");
  run->add_flag("--digest", args->digest, "Print the digest of the recorded results");
  run->add_option("--frames", args->framesDir, "Write PNG frames DIR/frame_000000.png, ... (off screen)");
  run->add_option("--video", args->videoFile, "Write an mp4 video (needs ffmpeg)");
  run->add_option("--size", args->size, "Frame size WIDTHxHEIGHT (default: [render], 1280x720)");
  run->add_option("--fps", args->fps, "Frames per simulated second, at most 240 (default: [render], 30)");
  run->add_flag("--overwrite", args->overwrite, "Replace existing frames or video (otherwise they are bad input)");
  return [args] { return runScenario(*args); };
}

}  // namespace formsim::app
