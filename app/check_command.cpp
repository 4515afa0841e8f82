// formsim check: runs scenarios (each for each seed, in parallel) and judges their
// expectations; a table, JUnit XML, pinned digests, and an exit code for CI.
#include <formsim/scenarios/output_files.hpp>
#include "check_rows.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "expectation_report.hpp"
#include "junit_report.hpp"
#include "pinned_digests.hpp"
#include "seed_statistics.hpp"
#include "sweep_file.hpp"

#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/runner.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace formsim::app {

namespace {

struct CheckArguments {
  std::vector<std::string> scenarios;
  std::vector<std::string> overrides;
  int jobs = 0;  // 0: one per hardware thread
  std::string threads;  // as typed: the loader checks it as simulation.threads
  std::string seeds;
  std::string junit;
  std::string outDir;
  std::string digests;
  std::string updateDigests;
  bool printDigests = false;
  bool quiet = false;
  bool noWarnings = false;
};

// "A..B" (inclusive) or "A".
std::optional<std::pair<std::uint64_t, std::uint64_t>> parseSeeds(const std::string& text) {
  auto number = [](std::string_view s) -> std::optional<std::uint64_t> {
    std::uint64_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
  };
  const std::size_t dots = text.find("..");
  const auto a = number(std::string_view(text).substr(0, dots));
  const auto b = dots == std::string::npos ? a : number(std::string_view(text).substr(dots + 2));
  if (!a || !b || *b < *a) return std::nullopt;
  return std::make_pair(*a, *b);
}

using SeedRange = std::pair<std::uint64_t, std::uint64_t>;

// The runs of one file: each seed of the range, or the file's own seed.
std::vector<std::optional<std::uint64_t>> seedsOf(const std::optional<SeedRange>& seeds) {
  std::vector<std::optional<std::uint64_t>> list;
  if (!seeds) return {std::nullopt};
  for (std::uint64_t s = seeds->first; s <= seeds->second; ++s) list.emplace_back(s);
  return list;
}

// Every file for every seed, before anything runs: bad input runs nothing. A sweep file
// is checked as a sweep and left out, with a line saying how to run it.
bool loadItems(const CheckArguments& args, const std::optional<SeedRange>& seeds, std::vector<CheckItem>& items) {
  for (std::size_t f = 0; f < args.scenarios.size(); ++f) {
    const std::string& path = args.scenarios[f];
    if (isSweepFile(path)) {
      std::string summary;
      if (!checkSweepFile(path, summary)) return false;
      std::cerr << "formsim check: " << path << " is a sweep (" << summary << "), not run here; run it with "
                << sweepCommandFor(path) << "\n";
      continue;
    }
    if (scenarios::isProfileFile(path)) {
      const std::vector<scenarios::Diagnostic> problems = scenarios::checkProfileFile(path);
      for (const scenarios::Diagnostic& d : problems) std::cerr << d.format() << "\n";
      if (scenarios::hasErrors(problems)) return false;
      std::cerr << "formsim check: " << path << " is a profile, included by scenarios, not run here\n";
      continue;
    }
    const std::vector<std::optional<std::uint64_t>> seedList = seedsOf(seeds);
    for (const std::optional<std::uint64_t>& seed : seedList) {
      std::vector<std::string> overrides;
      if (seed) overrides.push_back("simulation.seed=" + std::to_string(*seed));
      if (!args.threads.empty()) overrides.push_back("simulation.threads=" + args.threads);
      overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
      CheckItem item;
      item.file = f;
      item.seed = seed;
      // The seeds of a file give the same warnings: they are printed for the first only.
      std::optional<scenarios::ScenarioDef> scenario;
      if (&seed == &seedList.front()) {
        scenario = loadAndReport(path, overrides, &item.warnings, !args.noWarnings);
      } else {
        scenarios::LoadResult loaded = scenarios::loadScenarioFile(path, overrides);
        for (const scenarios::Diagnostic& d : loaded.diagnostics)
          if (d.severity == scenarios::Severity::kWarning) item.warnings.push_back(d.format());
        scenario = loaded.ok() ? std::move(loaded.scenario) : loadAndReport(path, overrides);
      }
      if (!scenario) return false;
      item.scenario = std::move(*scenario);
      items.push_back(std::move(item));
    }
  }
  return true;
}

void runItems(const CheckArguments& args, std::vector<CheckItem>& items, const std::atomic<bool>& stop) {
  const int jobs = args.jobs > 0 ? args.jobs : scenarios::hardwareJobs();
  scenarios::forEachInParallel(
      items.size(), jobs,
      [&](std::size_t i) {
        CheckItem& item = items[i];
        scenarios::ScenarioRunner runner(item.scenario);
        scenarios::RunOptions options;
        options.stop = &stop;
        options.warnings = item.warnings;
        if (!args.outDir.empty())
          options.outDir = args.outDir + "/" + scenarios::safePathComponent(item.scenario.name) + "/seed-" +
                           std::to_string(seedOf(item));
        item.report = runner.run(options);
        reportRemovedPartials("check", item.report.removedStalePartials);
      },
      &stop);
}

// --update-digests: the exit code on failure, nullopt when the pins were written.
std::optional<int> updatePins(const std::string& path, const std::vector<CheckItem>& items) {
  PinnedDigests updated;
  std::string error;
  if (std::filesystem::exists(path) && !readPinnedDigests(path, updated, error)) {
    std::cerr << "formsim check: --update-digests: " << error << "\n";
    return kExitBadInput;
  }
  for (const CheckItem& item : items) {
    if (!item.report.completed) continue;
    if (item.scenario.name.find_first_of(" \t") != std::string::npos) {
      std::cerr << "formsim check: --update-digests: scenario name \"" << item.scenario.name
                << "\" has a space; it cannot be pinned\n";
      return kExitBadInput;
    }
    updated[{item.scenario.name, seedOf(item)}] = PinnedDigest{item.report.digest, 0};
  }
  if (!scenarios::writeFileAtomically(path, pinnedDigestsText(updated, kRegenerateDigests), error)) {
    std::cerr << "formsim check: " << error << "\n";
    return kExitFailure;
  }
  std::cerr << "formsim check: pinned " << items.size() << " digest" << (items.size() == 1 ? "" : "s") << " in "
            << path << "\n";
  return std::nullopt;
}

bool writeJUnit(const CheckArguments& args, const std::vector<CheckItem>& items,
                const std::vector<std::vector<Row>>& rows) {
  std::vector<JUnitSuite> suites(args.scenarios.size());
  for (std::size_t f = 0; f < args.scenarios.size(); ++f) suites[f].file = args.scenarios[f];
  for (std::size_t i = 0; i < items.size(); ++i) {
    JUnitSuite& suite = suites[items[i].file];
    suite.name = items[i].scenario.name;
    for (const Row& r : rows[i]) {
      suite.cases.push_back(JUnitCase{r.expectation + " [seed " + std::to_string(seedOf(items[i])) + "]",
                                      items[i].scenario.name, args.scenarios[items[i].file], r.outcome, r.message,
                                      r.output});
    }
  }
  // A sweep file ran nothing: it has no suite.
  std::erase_if(suites, [](const JUnitSuite& suite) { return suite.cases.empty(); });
  std::string error;
  if (scenarios::writeFileAtomically(args.junit, junitXml("formsim check", suites), error)) return true;
  std::cerr << "formsim check: " << error << "\n";
  return false;
}

void printFailures(const CheckArguments& args, const std::vector<CheckItem>& items,
                   const std::vector<std::vector<Row>>& rows) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (const Row& r : rows[i]) {
      if (r.outcome != JUnitCase::Outcome::kFailure && r.outcome != JUnitCase::Outcome::kError) continue;
      std::fprintf(stderr, "FAILED: %s (%s) seed %llu: %s: %s\n", items[i].scenario.name.c_str(),
                   args.scenarios[items[i].file].c_str(), static_cast<unsigned long long>(seedOf(items[i])),
                   r.expectation.c_str(), r.message.c_str());
    }
  }
}

void printStatistics(const CheckArguments& args, const std::vector<CheckItem>& items) {
  SeedStatistics statistics;
  for (const CheckItem& item : items)
    if (item.report.completed)
      statistics.add(item.file, item.scenario.name, seedOf(item), item.report.expectations);
  const std::vector<ExpectationStatistics> rows = statistics.summaries();
  if (!rows.empty()) printSeedStatistics(stdout, rows, args.seeds);
}

int runCheck(const CheckArguments& args) {
  std::optional<SeedRange> seeds;
  if (!args.seeds.empty()) {
    seeds = parseSeeds(args.seeds);
    if (!seeds) {
      std::cerr << "formsim check: --seeds: expected A..B with A <= B (or one seed A), got \"" << args.seeds << "\"\n";
      return kExitBadInput;
    }
    if (seeds->second - seeds->first >= 100000) {
      std::cerr << "formsim check: --seeds: at most 100000 seeds\n";
      return kExitBadInput;
    }
  }
  PinnedDigests pinned;
  if (std::string error; !args.digests.empty() && !readPinnedDigests(args.digests, pinned, error)) {
    std::cerr << "formsim check: --digests: " << error << "\n";
    return kExitBadInput;
  }
  std::vector<CheckItem> items;
  if (!loadItems(args, seeds, items)) return kExitBadInput;

  const std::atomic<bool>& stop = stopOnInterrupt();
  runItems(args, items, stop);
  if (stop.load()) {
    std::cerr << "formsim check: interrupted\n";
    return kExitInterrupted;
  }
  if (!args.updateDigests.empty())
    if (const std::optional<int> code = updatePins(args.updateDigests, items)) return *code;

  std::vector<std::vector<Row>> rows;
  int failed = 0, skipped = 0, total = 0;
  for (const CheckItem& item : items) {
    rows.push_back(rowsOf(item, args.digests.empty() ? nullptr : &pinned, args.digests));
    for (const Row& r : rows.back()) {
      ++total;
      failed += r.outcome == JUnitCase::Outcome::kFailure || r.outcome == JUnitCase::Outcome::kError;
      skipped += r.outcome == JUnitCase::Outcome::kSkipped;
    }
  }
  if (args.printDigests) {
    for (const CheckItem& item : items)
      std::printf("%s %llu %s\n", item.scenario.name.c_str(), static_cast<unsigned long long>(seedOf(item)),
                  item.report.completed ? item.report.digest.c_str() : "-");
  } else if (!args.quiet) {
    printTable(items, rows);
    if (seeds && seeds->second > seeds->first) printStatistics(args, items);
  }
  std::fflush(stdout);
  printFailures(args, items, rows);
  if (!args.junit.empty() && !writeJUnit(args, items, rows)) return kExitFailure;
  if (!args.quiet || failed > 0) {
    std::fprintf(stderr, "formsim check: %zu run%s, %d check%s: %d passed, %d failed, %d skipped\n", items.size(),
                 items.size() == 1 ? "" : "s", total, total == 1 ? "" : "s", total - failed - skipped, failed, skipped);
  }
  return failed > 0 ? kExitFailure : kExitOk;
}

}  // namespace

CommandAction addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* check = app.add_subcommand("check", "Run scenarios for seeds in parallel and judge their [[expect]] entries");
  check->footer(
      "Prints one row per expectation per seed (scenario, seed, expectation, result, measured,\n"
      "margin, and why for what did not pass); the margin is positive when it passes\n"
      "(docs/expectations.md). With --seeds A..B, a second table gives each expectation's\n"
      "mean, standard deviation, worst value and worst margin over the seeds. A sweep file is\n"
      "checked as a sweep and not run. Exit code 1 if any expectation or run fails, 2 on bad\n"
      "input. Results do not depend on --jobs.\n"
      "Examples:\n"
      "  formsim check scenarios/paper/*.toml --jobs 2 --junit check.xml\n"
      "  formsim check scenarios/faults/leader_loss_two_leaders.toml --seeds 1..10");
  check->add_option("scenarios", args->scenarios, "Scenario TOML files (sweep files are checked, not run)")
      ->required()
      ->check(CLI::ExistingFile);
  check->add_option("--jobs,-j", args->jobs, "Simulations at once (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  check->add_option("--threads", args->threads,
                    "Threads within each simulation: --set simulation.threads=N (results do not change)");
  check->add_option("--seeds", args->seeds, "Run each scenario for seeds A..B (inclusive), overriding simulation.seed");
  check->add_option("--junit", args->junit, "Write JUnit XML to FILE (one testcase per expectation per seed)");
  check->add_option("--set", args->overrides, "Override a scenario value: key.path=value (repeatable)")
      ->allow_extra_args(false);
  check->add_option("--out,-o", args->outDir, "Also write each run's outputs to DIR/<scenario name>/seed-<seed>/");
  check->add_option("--digests", args->digests,
                    "Fail runs whose digest differs from the one pinned in FILE (NAME SEED DIGEST lines)")
      ->check(CLI::ExistingFile);
  check->add_option("--update-digests", args->updateDigests,
                    "Pin the runs' digests in FILE (kept: entries for other scenarios)");
  check->add_flag("--print-digests", args->printDigests, "Print `NAME SEED DIGEST` per run instead of the table");
  check->add_flag("--quiet,-q", args->quiet, "Print only warnings and failures");
  check->add_flag("--no-warnings", args->noWarnings, "Do not print the scenarios' warnings");
  return [args] { return runCheck(*args); };
}

}  // namespace formsim::app
