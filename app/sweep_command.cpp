// formsim sweep: a parameter sweep (docs/sweeps.md) into DIR/results.csv and a robustness
// map; resumable, shardable, and shards merge with --merge.
#include "atomic_file.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "robustness_map.hpp"

#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/sweep.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace formsim::app {

namespace {

namespace fs = std::filesystem;

std::atomic<bool> gStopRequested{false};
extern "C" void requestSweepStop(int) { gStopRequested.store(true); }

struct SweepArguments {
  std::string sweep;
  std::string outDir;
  std::vector<std::string> merge;
  int jobs = 0;
  std::string shard;
  bool quiet = false;
};

bool readText(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  out = text.str();
  return true;
}

// "faults[1].delay" (as diagnostics write key paths) -> "faults.1.delay" (as --set does).
std::string dottedPath(const std::string& keyPath) {
  std::string out;
  for (const char c : keyPath) {
    if (c == '[') {
      out += '.';
    } else if (c != ']') {
      out += c;
    }
  }
  return out;
}

// A loader diagnostic about an axis' `--set` value is reported at the axis, in the sweep file.
void printDiagnostics(const scenarios::SweepDef& sweep, const std::vector<scenarios::Diagnostic>& diagnostics) {
  for (const scenarios::Diagnostic& d : diagnostics) {
    if (d.severity != scenarios::Severity::kError) continue;
    const scenarios::SweepAxis* axis = nullptr;
    const std::string path = dottedPath(d.keyPath);
    if (d.where.file == "--set")
      for (const scenarios::SweepAxis& a : sweep.axes)
        if (path == a.key || path.starts_with(a.key + ".") || a.key.starts_with(path + ".")) axis = &a;
    if (axis) {
      std::cerr << sweep.sourcePath << ":" << axis->sourceLine << ": error: axis " << axis->name << " (" << axis->key
                << "): " << d.message << "\n";
    } else {
      std::cerr << d.format() << "\n";
    }
  }
}

// Draws DIR/robustness_map.png from DIR's results and manifest; says what happened.
void drawMap(const fs::path& dir, const scenarios::SweepManifest& manifest, const scenarios::ResultTable& results,
             bool quiet) {
  const auto cells = scenarios::robustnessCells(manifest, results);
  if (!cells) {
    if (!quiet) std::cout << "  map skipped: the sweep has no axis to draw\n";
    return;
  }
  std::string error;
  const fs::path png = dir / "robustness_map.png";
  const std::string title = manifest.name + ": robustness map (" + std::to_string(results.rows.size()) + " runs)";
  if (writeRobustnessMap(*cells, title, png.string(), error)) {
    if (!quiet) std::cout << "  map: " << png.string() << "\n";
  } else {
    std::cout << "  map skipped: " << error << "\n";
  }
}

bool readResults(const fs::path& dir, scenarios::ResultTable& table, scenarios::SweepManifest& manifest,
                 std::string& error) {
  std::string text;
  if (!readText(dir / "results.csv", text)) {
    error = "no results.csv in " + dir.string();
    return false;
  }
  if (!scenarios::parseResultTable(text, table, error)) {
    error = (dir / "results.csv").string() + ": " + error;
    return false;
  }
  if (!readText(dir / "sweep.json", text)) {
    error = "no sweep.json in " + dir.string();
    return false;
  }
  if (!scenarios::parseManifest(text, manifest, error)) {
    error = (dir / "sweep.json").string() + ": " + error;
    return false;
  }
  return true;
}

int runMerge(const SweepArguments& args) {
  std::vector<scenarios::ResultTable> tables;
  scenarios::SweepManifest manifest;
  for (std::size_t i = 0; i < args.merge.size(); ++i) {
    scenarios::ResultTable table;
    scenarios::SweepManifest m;
    std::string error;
    if (!readResults(args.merge[i], table, m, error)) {
      std::cerr << "formsim sweep --merge: " << error << "\n";
      return kExitBadInput;
    }
    if (i == 0) {
      manifest = m;
    } else if (m.name != manifest.name || m.axisNames != manifest.axisNames || m.axisLabels != manifest.axisLabels ||
               m.points != manifest.points) {
      std::cerr << "formsim sweep --merge: " << args.merge[i] << " holds another sweep than " << args.merge[0] << "\n";
      return kExitBadInput;
    }
    tables.push_back(std::move(table));
  }
  scenarios::ResultTable merged;
  std::string error;
  if (!scenarios::mergeResultTables(tables, merged, error)) {
    std::cerr << "formsim sweep --merge: " << error << "\n";
    return kExitBadInput;
  }
  std::string csv = scenarios::csvLine(merged.header);
  for (const auto& row : merged.rows) csv += scenarios::csvLine(row);
  const fs::path out(args.outDir);
  if (!writeFileAtomically((out / "results.csv").string(), csv, error) ||
      !writeFileAtomically((out / "sweep.json").string(), scenarios::manifestJson(manifest), error)) {
    std::cerr << "formsim sweep --merge: " << error << "\n";
    return kExitFailure;
  }
  std::cout << "merged " << args.merge.size() << " folder" << (args.merge.size() == 1 ? "" : "s") << ": "
            << merged.rows.size() << " of " << manifest.points << " points in " << (out / "results.csv").string()
            << "\n";
  if (merged.rows.size() < manifest.points)
    std::cerr << "formsim sweep --merge: warning: " << manifest.points - merged.rows.size()
              << " points have no result yet (a shard missing or unfinished)\n";
  drawMap(out, manifest, merged, args.quiet);
  return kExitOk;
}

int runSweepCommand(const SweepArguments& args) {
  int shard = 1, shards = 1;
  if (!args.shard.empty()) {
    char slash = 0, extra = 0;
    std::istringstream in(args.shard);
    if (!(in >> shard >> slash >> shards) || slash != '/' || (in >> extra) || shards < 1 || shard < 1 ||
        shard > shards) {
      std::cerr << "formsim sweep: --shard: expected K/N with 1 <= K <= N, got \"" << args.shard << "\"\n";
      return kExitBadInput;
    }
  }
  const scenarios::SweepLoadResult loaded = scenarios::loadSweepFile(args.sweep);
  for (const scenarios::Diagnostic& d : loaded.diagnostics) std::cerr << d.format() << "\n";
  if (!loaded.ok()) {
    std::cerr << args.sweep << ": nothing was run\n";
    return kExitBadInput;
  }
  const scenarios::SweepDef& sweep = *loaded.sweep;

  scenarios::SweepRunOptions options;
  options.outDir = args.outDir;
  options.jobs = args.jobs > 0 ? args.jobs : scenarios::hardwareJobs();
  options.shard = shard;
  options.shards = shards;
  options.stop = &gStopRequested;
  if (!args.quiet) {
    options.onRun = [](const scenarios::SweepPoint& point, const scenarios::RunReport& report, std::size_t done,
                       std::size_t todo) {
      std::printf("[%zu/%zu] %s: %s\n", done, todo, point.key.c_str(),
                  !report.completed ? "run failed" : report.passed() ? "pass" : "FAIL");
      std::fflush(stdout);
    };
  }
  std::signal(SIGINT, requestSweepStop);
  std::signal(SIGTERM, requestSweepStop);
  const scenarios::SweepRunReport report = scenarios::runSweep(sweep, options);
  if (!report.ok) {
    printDiagnostics(sweep, report.diagnostics);
    std::cerr << "formsim sweep: " << args.sweep << ": " << report.error << "\n";
    return report.diagnostics.empty() ? kExitFailure : kExitBadInput;
  }
  if (report.interrupted) {
    std::cerr << "formsim sweep: interrupted after " << report.ran
              << " runs; run the same command again to resume\n";
    return kExitInterrupted;
  }
  const fs::path dir(args.outDir);
  std::cout << "sweep " << sweep.name << (shards > 1 ? " shard " + args.shard : std::string()) << ": "
            << report.inShard << " points, " << report.skipped << " already done, " << report.ran << " run now ("
            << report.failed << " failed an expectation); results in " << (dir / "results.csv").string() << "\n";
  scenarios::ResultTable results;
  scenarios::SweepManifest manifest;
  std::string error;
  if (!readResults(dir, results, manifest, error)) {
    std::cerr << "formsim sweep: " << error << "\n";
    return kExitFailure;
  }
  drawMap(dir, manifest, results, args.quiet);
  return kExitOk;
}

}  // namespace

CommandAction addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = app.add_subcommand("sweep", "Run a parameter sweep into DIR/results.csv and a robustness map");
  sweep->footer(
      "Every point of the axes' cartesian product (times the seeds) is one run, appended to\n"
      "DIR/results.csv as it finishes; running again resumes. DIR/robustness_map.png shows\n"
      "the pass rate over two axes (docs/sweeps.md). Examples:\n"
      "  formsim sweep scenarios/sweeps/loss_delay.sweep.toml --out sweeps/loss --jobs 2\n"
      "  formsim sweep SWEEP.toml --out part-2 --shard 2/4\n"
      "  formsim sweep --merge part-1 part-2 part-3 part-4 --out all");
  CLI::Option* file = sweep->add_option("sweep", args->sweep, "Sweep TOML file")->check(CLI::ExistingFile);
  sweep->add_option("--out,-o", args->outDir, "Results folder (results.csv, sweep.json, robustness_map.png)")
      ->required();
  CLI::Option* merge = sweep->add_option("--merge", args->merge, "Merge these shards' results folders into --out")
                           ->check(CLI::ExistingDirectory);
  sweep->add_option("--jobs,-j", args->jobs, "Simulations at once (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", args->shard, "Run only shard K of N (K/N, 1-based): points with index % N = K - 1");
  sweep->add_flag("--quiet,-q", args->quiet, "Print no line per run");
  file->excludes(merge);
  return [args, sweep] {
    if (!args->merge.empty()) return runMerge(*args);
    if (args->sweep.empty()) {
      std::cerr << "formsim sweep: give a sweep file, or --merge with results folders\n" << sweep->help() << "\n";
      return kExitBadInput;
    }
    return runSweepCommand(*args);
  };
}

}  // namespace formsim::app
