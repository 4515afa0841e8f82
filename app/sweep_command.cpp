// formsim sweep: a parameter sweep (docs/sweeps.md) into DIR/results.csv and a robustness
// map; resumable, shardable, and shards merge with --merge.
#include <formsim/scenarios/output_files.hpp>
#include "cli_support.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "sweep_report.hpp"

#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/sweep.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace formsim::app {

namespace {

namespace fs = std::filesystem;

struct SweepArguments {
  std::string sweep;
  std::string outDir;
  std::vector<std::string> merge;
  int jobs = 0;
  std::string threads;  // as typed: the loader checks it as simulation.threads
  std::string shard;
  std::vector<std::string> set;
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

// Shards merge only when they are one sweep run by one formsim: the same versions and id.
bool sameSweep(const std::string& firstDir, const scenarios::SweepManifest& first, const std::string& dir,
               const scenarios::SweepManifest& m, std::string& error) {
  for (const auto& [folder, manifest] : {std::pair{&firstDir, &first}, std::pair{&dir, &m}})
    if (manifest->id.empty()) {
      error = *folder + " was written by a formsim that kept no sweep identity: run its shard again";
      return false;
    }
  if (m.identity.formsimVersion != first.identity.formsimVersion || m.identity.box2dVersion != first.identity.box2dVersion) {
    error = dir + " was written by formsim " + m.identity.formsimVersion + " (Box2D " + m.identity.box2dVersion + "), " +
            firstDir + " by formsim " + first.identity.formsimVersion + " (Box2D " + first.identity.box2dVersion +
            "): results of different versions are not merged; run the shards with one formsim";
    return false;
  }
  if (m.id == first.id) return true;
  std::string what;
  for (const std::string& d : scenarios::identityDifferences(first.identity, m.identity)) what += (what.empty() ? "" : ", ") + d;
  error = dir + " holds another sweep (\"" + m.name + "\" from " + m.sweepFile + ", id " + m.id + ") than " + firstDir +
          " (\"" + first.name + "\" from " + first.sweepFile + ", id " + first.id + "); they differ in " +
          (what.empty() ? "their definition" : what);
  return false;
}

// One line per folder: its shard, and what each call on it did.
void printAccounts(const std::string& dir, std::size_t rows) {
  std::vector<scenarios::ShardAccount> accounts;
  std::string error;
  if (!scenarios::readAccounts(dir, accounts, error)) {
    std::cerr << "formsim sweep --merge: warning: " << error << "\n";
    return;
  }
  if (accounts.empty()) return;
  std::string calls;
  for (const scenarios::ShardAccount& a : accounts) {
    calls += (calls.empty() ? "" : "; ") + std::to_string(a.ran) + " run";
    if (a.skipped) calls += " after " + std::to_string(a.skipped) + " resumed";
    if (a.failed) calls += ", " + std::to_string(a.failed) + " failed to run";
    if (a.missed) calls += ", " + std::to_string(a.missed) + " missed an expectation";
    if (!a.job.empty()) calls += " (" + a.job + ")";
    if (a.interrupted) calls += " (interrupted)";
  }
  const scenarios::ShardAccount& last = accounts.back();
  std::cout << "  " << dir << ": shard " << last.shard << ", " << rows << " of " << last.points << " points; "
            << accounts.size() << (accounts.size() == 1 ? " call: " : " calls: ") << calls << "\n";
}

bool writeMerged(const fs::path& out, const scenarios::ResultTable& merged, const scenarios::SweepManifest& manifest,
                 std::string& error) {
  std::string csv = scenarios::csvLine(merged.header);
  for (const auto& row : merged.rows) csv += scenarios::csvLine(row);
  return scenarios::writeFileAtomically((out / "results.csv").string(), csv, error) &&
         scenarios::writeFileAtomically((out / "sweep.json").string(), scenarios::manifestJson(manifest), error);
}

int runMerge(const SweepArguments& args) {
  std::vector<scenarios::ResultTable> tables;
  scenarios::SweepManifest manifest;
  for (std::size_t i = 0; i < args.merge.size(); ++i) {
    scenarios::ResultTable table;
    scenarios::SweepManifest m;
    std::string error;
    const bool read = readResults(args.merge[i], table, m, error);
    if (read && i == 0) manifest = m;
    if (!read || !sameSweep(args.merge[0], manifest, args.merge[i], m, error)) {
      std::cerr << "formsim sweep --merge: " << error << "\n";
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
  const fs::path out(args.outDir);
  std::error_code ec;
  fs::create_directories(out, ec);
  scenarios::FolderLock lock;
  if (!lock.acquire(out.string(), error)) {
    std::cerr << "formsim sweep --merge: " << error << "\n";
    return kExitBadInput;
  }
  if (!writeMerged(out, merged, manifest, error)) {
    std::cerr << "formsim sweep --merge: " << error << "\n";
    return kExitFailure;
  }
  std::cout << "merged " << args.merge.size() << " folder" << (args.merge.size() == 1 ? "" : "s") << ": "
            << merged.rows.size() << " of " << manifest.points << " points in " << (out / "results.csv").string()
            << ": " << totalsText(sweepTotals(merged)) << "\n";
  for (std::size_t i = 0; i < args.merge.size(); ++i) printAccounts(args.merge[i], tables[i].rows.size());
  if (merged.rows.size() < manifest.points)
    std::cerr << "formsim sweep --merge: warning: " << manifest.points - merged.rows.size()
              << " points have no result yet (a shard missing or unfinished)\n";
  if (!writeSweepReport(out, manifest, merged, args.quiet, error)) {
    std::cerr << "formsim sweep --merge: " << error << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

// The closing summary, which counts every run in the folder, earlier calls' included; the
// cells and the maps.
int closeSweep(const SweepArguments& args, const std::string& name, int shards, const scenarios::SweepRunReport& report) {
  const fs::path dir(args.outDir);
  scenarios::ResultTable results;
  scenarios::SweepManifest manifest;
  std::string error;
  if (!readResults(dir, results, manifest, error)) {
    std::cerr << "formsim sweep: " << error << "\n";
    return kExitFailure;
  }
  const std::string what = "sweep " + name + (shards > 1 ? " shard " + args.shard : std::string());
  const std::string counts = std::to_string(results.rows.size()) + " of " + std::to_string(report.inShard) +
                             " points done (" + std::to_string(report.skipped) + " before this call, " +
                             std::to_string(report.ran) + " now): " + totalsText(sweepTotals(results));
  if (report.interrupted) {
    std::cerr << "formsim sweep: " << what << " interrupted: " << counts << "; run the same command again to resume\n";
    return kExitInterrupted;
  }
  std::cout << what << ": " << counts << "; results in " << (dir / "results.csv").string() << "\n";
  if (!writeSweepReport(dir, manifest, results, args.quiet, error)) {
    std::cerr << "formsim sweep: " << error << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

bool parseShard(const std::string& text, int& shard, int& shards) {
  if (text.empty()) return true;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  return (in >> shard >> slash >> shards) && slash == '/' && !(in >> extra) && shards >= 1 && shard >= 1 &&
         shard <= shards;
}

// The Slurm job running this call, for the folder's accounting ("slurm 12_3"), if any.
std::string slurmJob() {
  const char* array = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* job = std::getenv("SLURM_JOB_ID");
  if (array && task) return std::string("slurm ") + array + "_" + task;
  return job ? std::string("slurm ") + job : std::string();
}

int runSweepCommand(const SweepArguments& args) {
  int shard = 1, shards = 1;
  if (!parseShard(args.shard, shard, shards)) {
    std::cerr << "formsim sweep: --shard: expected K/N with 1 <= K <= N, got \"" << args.shard << "\"\n";
    return kExitBadInput;
  }
  scenarios::SweepLoadResult loaded = scenarios::loadSweepFile(args.sweep);
  for (const scenarios::Diagnostic& d : loaded.diagnostics) std::cerr << d.format() << "\n";
  if (!loaded.ok()) {
    std::cerr << args.sweep << ": nothing was run\n";
    return kExitBadInput;
  }
  scenarios::SweepDef& sweep = *loaded.sweep;
  sweep.fixedOverrides.insert(sweep.fixedOverrides.end(), args.set.begin(), args.set.end());

  scenarios::SweepRunOptions options;
  options.outDir = args.outDir;
  options.jobs = args.jobs > 0 ? args.jobs : scenarios::hardwareJobs();
  if (!args.threads.empty()) options.runOverrides.push_back("simulation.threads=" + args.threads);
  options.shard = shard;
  options.shards = shards;
  options.job = slurmJob();
  options.stop = &stopOnInterrupt();
  if (!args.quiet) {
    options.onRun = [](const scenarios::SweepPoint& point, const scenarios::RunReport& report, std::size_t done,
                       std::size_t todo) {
      std::printf("[%zu/%zu] %s: %s\n", done, todo, point.key.c_str(),
                  !report.completed ? "run failed" : report.passed() ? "pass" : "FAIL");
      std::fflush(stdout);
    };
  }
  const scenarios::SweepRunReport report = scenarios::runSweep(sweep, options);
  if (!report.ok) {
    printDiagnostics(sweep, report.diagnostics);
    std::cerr << "formsim sweep: " << args.sweep << ": " << report.error << "\n";
    return report.refused || !report.diagnostics.empty() ? kExitBadInput : kExitFailure;
  }
  return closeSweep(args, sweep.name, shards, report);
}

}  // namespace

CommandAction addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = app.add_subcommand("sweep", "Run a parameter sweep into DIR/results.csv and a robustness map");
  sweep->footer(
      "Every point of the axes' cartesian product (times the seeds) is one run, appended to\n"
      "DIR/results.csv as it finishes; running again resumes (the same sweep only: DIR/sweep.json\n"
      "holds its identity, and DIR is locked while a sweep writes it). DIR/cells.csv has each\n"
      "cell's statistics, DIR/robustness_map.png its pass rate over two axes and\n"
      "DIR/worst_margin_map.png its worst margins (docs/sweeps.md). Examples:\n"
      "  formsim sweep scenarios/sweeps/loss_delay.sweep.toml --out sweeps/loss --jobs 2\n"
      "  formsim sweep SWEEP.toml --out part-2 --shard 2/4 --set simulation.duration=10\n"
      "  formsim sweep --merge part-1 part-2 part-3 part-4 --out all");
  CLI::Option* file = sweep->add_option("sweep", args->sweep, "Sweep TOML file")->check(CLI::ExistingFile);
  sweep->add_option("--out,-o", args->outDir, "Results folder (results.csv, sweep.json, robustness_map.png)")
      ->required();
  CLI::Option* merge = sweep->add_option("--merge", args->merge, "Merge these shards' results folders into --out")
                           ->check(CLI::ExistingDirectory);
  sweep->add_option("--jobs,-j", args->jobs, "Simulations at once (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--threads", args->threads,
                    "Threads within each simulation: --set simulation.threads=N (results do not change)");
  sweep->add_option("--shard", args->shard, "Run only shard K of N (K/N, 1-based): points with index % N = K - 1");
  sweep->add_option("--set", args->set, "Override a key of every point, after [sweep] set (KEY=VALUE, repeatable)");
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
