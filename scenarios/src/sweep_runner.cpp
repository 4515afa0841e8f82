// Running a sweep's points: lock the folder, resume from DIR/results.csv when it holds
// this sweep's results, load every point, run them on worker threads, append one row per
// finished run, and account for the call.
#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/sweep.hpp>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace formsim::scenarios {

namespace {

namespace fs = std::filesystem;

bool readWhole(const fs::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  out = text.str();
  return true;
}

bool appendLine(const fs::path& path, const std::string& line, std::string& error) {
  std::FILE* file = openLog(path, false, error);
  if (!file) return false;
  const bool written = std::fwrite(line.data(), 1, line.size(), file) == line.size();
  if (std::fclose(file) != 0 || !written) {
    error = "writing " + path.string() + " failed";
    return false;
  }
  return true;
}

std::string unitOf(const ExpectationDef& e) {
  if (e.test == ExpectTest::kRecovery) return "s";
  if (e.collision == CollisionSignal::kContacts) return "contacts";
  const std::string name = signalName(e);  // formation_error_m, ..._rad, contact_time_s
  return name.substr(name.rfind('_') + 1);
}

std::vector<std::string> resultRow(const SweepDef& sweep, const SweepPoint& point, const ScenarioDef& scenario,
                                   const RunReport& report, const engine::Simulation& sim, std::size_t expectations) {
  std::vector<std::string> row{std::to_string(point.index), point.key};
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) row.push_back(sweep.axes[a].labels[point.valueIndex[a]]);
  row.push_back(std::to_string(scenario.sim.seed));
  row.push_back(report.completed ? "1" : "0");
  row.push_back(report.passed() ? "1" : "0");
  row.push_back(report.digest);
  for (engine::Metric m : engine::kAllMetrics) {
    const engine::MetricSummary s = sim.teamSummary(m);
    for (double v : {s.mean, s.max, s.final, s.settledMean, s.settledMax})
      row.push_back(report.completed ? shortestNumber(v) : "");
  }
  for (std::size_t e = 0; e < expectations; ++e) {
    if (e < report.expectations.size()) {
      const ExpectationResult& r = report.expectations[e];
      row.push_back(r.passed ? "1" : "0");
      row.push_back(r.value ? shortestNumber(*r.value) : "");
      row.push_back(r.margin ? shortestNumber(*r.margin) : "");
    } else {
      row.insert(row.end(), {"", "", ""});
    }
  }
  row.push_back(report.error);
  return row;
}

// What an existing results.csv contributes: the points done, and whether to start afresh.
struct Resume {
  std::set<std::string> finished;
  bool writeHeader = true;
};

bool refuse(SweepRunReport& out, std::string error) {
  out.refused = true;
  out.error = std::move(error);
  return false;
}

// The folder must hold this sweep's results: the same identity in sweep.json.
bool checkOwner(const fs::path& dir, const SweepManifest& ours, SweepRunReport& out) {
  std::string text, error;
  SweepManifest theirs;
  if (!readWhole(dir / "sweep.json", text))
    return refuse(out, dir.string() + " holds results but no sweep.json saying which sweep they are: write to another --out");
  if (!parseManifest(text, theirs, error)) return refuse(out, (dir / "sweep.json").string() + ": " + error);
  if (theirs.id.empty())
    return refuse(out, dir.string() + " was written by a formsim that kept no sweep identity, so its rows cannot be "
                                      "told to be this sweep's: write to another --out");
  if (theirs.id == ours.id) return true;
  std::string what;
  for (const std::string& d : identityDifferences(theirs.identity, ours.identity)) what += (what.empty() ? "" : ", ") + d;
  return refuse(out, dir.string() + " holds the results of another sweep (\"" + theirs.name + "\" from " +
                         theirs.sweepFile + ", id " + theirs.id + "); this one (\"" + ours.name + "\", id " + ours.id +
                         ") differs in " + (what.empty() ? "its definition" : what) +
                         ": write to another --out, or remove the folder to start again");
}

// Every row must be a point of this sweep, at its own index, and no point may appear twice.
bool checkRows(const fs::path& path, const SweepDef& sweep, const ResultTable& table, SweepRunReport& out) {
  const auto indexColumn = static_cast<std::size_t>(table.column("index"));
  const auto pointColumn = static_cast<std::size_t>(table.column("point"));
  const std::size_t count = sweepPointCount(sweep);
  std::map<std::string, std::size_t> rowOf;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& key = table.rows[r][pointColumn];
    const std::string& text = table.rows[r][indexColumn];
    std::size_t index = 0;
    const auto parsed = std::from_chars(text.data(), text.data() + text.size(), index);
    const std::string row = "row " + std::to_string(r + 1);
    if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size() || index >= count ||
        sweepPoint(sweep, index).key != key)
      return refuse(out, path.string() + ": " + row + " (index " + text + ", point " + key +
                             ") is not a point of this sweep: the file was edited; write to another --out");
    if (const auto [it, fresh] = rowOf.emplace(key, r + 1); !fresh)
      return refuse(out, path.string() + ": point " + key + " appears twice (rows " + std::to_string(it->second) +
                             " and " + std::to_string(r + 1) +
                             "): two sweeps wrote to the folder at once, or it was edited; write to another --out");
  }
  return true;
}

bool readResume(const fs::path& dir, const SweepDef& sweep, const SweepManifest& manifest,
                const std::vector<std::string>& header, Resume& resume, SweepRunReport& out) {
  const fs::path path = dir / "results.csv";
  // Resuming cuts a torn last line and appends: through a link planted there, that would
  // change the file it points at.
  std::error_code linkCheck;
  if (fs::is_symlink(path, linkCheck) || !nonRegularTarget(path).empty())
    return refuse(out, path.string() + " is a link or a special file, not results a sweep wrote; write to another --out");
  std::string text;
  if (!fs::exists(path) || !readWhole(path, text) || text.empty()) return true;
  ResultTable table;
  std::size_t complete = 0;
  std::string error;
  if (!parseResultTable(text, table, error, &complete))
    return refuse(out, path.string() + ": " + error + "; write to another --out");
  if (table.rows.empty()) return true;  // a header alone: nothing to keep
  if (!checkOwner(dir, manifest, out)) return false;
  if (table.header != header)
    return refuse(out, path.string() + " has other columns than this sweep writes (its expectations changed?): " +
                           "write to another --out folder");
  if (!checkRows(path, sweep, table, out)) return false;
  resume.writeHeader = false;
  const auto pointColumn = static_cast<std::size_t>(table.column("point"));
  for (const auto& row : table.rows) resume.finished.insert(row[pointColumn]);
  std::error_code ec;
  if (complete < text.size()) fs::resize_file(path, complete, ec);  // a torn last line
  if (ec) out.error = "cannot cut the torn last line of " + path.string() + ": " + ec.message();
  return !ec;
}

struct Todo {
  SweepPoint point;
  ScenarioDef scenario;
};

// The shard's points still to run, each loaded (and so checked) before any runs.
bool loadTodo(const SweepDef& sweep, const SweepRunOptions& options, const Resume& resume, std::vector<Todo>& todo,
              SweepRunReport& out) {
  const std::size_t count = sweepPointCount(sweep);
  for (std::size_t i = 0; i < count; ++i) {
    if (!inShard(i, options.shard, options.shards)) continue;
    ++out.inShard;
    SweepPoint point = sweepPoint(sweep, i);
    if (resume.finished.contains(point.key)) {
      ++out.skipped;
      continue;
    }
    todo.push_back(Todo{std::move(point), {}});
  }
  // Loading is a fair part of a short run's cost, so it is spread over the workers too;
  // the first point refused, in index order, is the one reported.
  std::vector<LoadResult> loads(todo.size());
  forEachInParallel(
      todo.size(), options.jobs,
      [&](std::size_t i) {
        std::vector<std::string> overrides = todo[i].point.overrides;
        overrides.insert(overrides.end(), options.runOverrides.begin(), options.runOverrides.end());
        loads[i] = loadScenarioFile(sweep.scenarioPath, overrides);
      },
      options.stop);
  if (options.stop && options.stop->load()) {  // a signal while loading: nothing ran yet
    out.interrupted = out.ok = true;
    return false;
  }
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (!loads[i].ok()) {
      out.error = "point " + todo[i].point.key + ": the scenario rejects it";
      out.diagnostics = std::move(loads[i].diagnostics);
      return false;
    }
    todo[i].scenario = std::move(*loads[i].scenario);
  }
  return true;
}

bool runTodo(const SweepDef& sweep, const SweepRunOptions& options, const std::vector<Todo>& todo,
             const std::vector<std::string>& header, std::size_t expectations, bool writeHeader, SweepRunReport& out) {
  const fs::path resultsPath = fs::path(options.outDir) / "results.csv";
  std::FILE* results = openLog(resultsPath, writeHeader, out.error);
  if (!results) return false;
  bool writeFailed = false;
  auto append = [&](const std::string& line) {
    writeFailed |= std::fwrite(line.data(), 1, line.size(), results) != line.size() || std::fflush(results) != 0;
  };
  if (writeHeader) append(csvLine(header));
  std::mutex mutex;
  forEachInParallel(
      todo.size(), options.jobs,
      [&](std::size_t i) {
        const Todo& t = todo[i];
        ScenarioRunner runner(t.scenario);
        RunOptions run;
        run.stop = options.stop;
        const RunReport report = runner.run(run);
        if (!report.completed && options.stop && options.stop->load()) return;  // lost, to be rerun
        const std::string line =
            csvLine(resultRow(sweep, t.point, t.scenario, report, runner.simulation(), expectations));
        const std::lock_guard<std::mutex> lock(mutex);
        append(line);
        ++out.ran;
        out.failed += !report.completed;
        out.missed += report.completed && !report.passed();
        if (options.onRun) options.onRun(t.point, report, out.ran, todo.size());
      },
      options.stop);
  writeFailed |= std::fclose(results) != 0;
  if (writeFailed) out.error = "writing " + resultsPath.string() + " failed";
  return !writeFailed;
}

}  // namespace

SweepRunReport runSweep(const SweepDef& sweep, const SweepRunOptions& options) {
  SweepRunReport out;
  if (options.outDir.empty()) {
    out.error = "no output folder";
    return out;
  }
  const fs::path dir(options.outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    out.error = "cannot create " + dir.string() + ": " + ec.message();
    return out;
  }
  // One writer at a time: the lock is held until this call returns.
  FolderLock lock;
  if (!lock.acquire(dir.string(), out.error)) {
    out.refused = true;
    return out;
  }

  // The base scenario names the expectations, and so the columns.
  std::vector<std::string> baseOverrides = sweep.fixedOverrides;
  baseOverrides.insert(baseOverrides.end(), options.runOverrides.begin(), options.runOverrides.end());
  LoadResult base = loadScenarioFile(sweep.scenarioPath, baseOverrides);
  if (!base.ok()) {
    out.error = "the base scenario " + sweep.scenarioPath + " does not load";
    out.diagnostics = std::move(base.diagnostics);
    return out;
  }
  std::vector<std::string> expectationNames;
  std::vector<SweepExpectation> expectations;
  for (const ExpectationDef& e : base.scenario->expectations) {
    expectationNames.push_back(e.name);
    expectations.push_back({e.name, describeExpectation(e), unitOf(e)});
  }
  SweepIdentity identity;
  if (!sweepIdentity(sweep, identity, out.error)) return out;
  const SweepManifest manifest = manifestOf(sweep, identity, std::move(expectations));
  const std::vector<std::string> header = resultHeader(sweep, expectationNames);

  Resume resume;
  if (!readResume(dir, sweep, manifest, header, resume, out)) return out;
  if (!writeFileAtomically(dir / "sweep.json", manifestJson(manifest), out.error)) return out;
  std::vector<Todo> todo;
  if (!loadTodo(sweep, options, resume, todo, out)) return out;
  const bool ran = runTodo(sweep, options, todo, header, expectationNames.size(), resume.writeHeader, out);
  out.interrupted = options.stop && options.stop->load();

  // The call's account, interrupted or not, so that a shard's history can be read back.
  const ShardAccount account{std::to_string(options.shard) + "/" + std::to_string(options.shards),
                             options.job, out.inShard, out.skipped, out.ran, out.failed, out.missed, out.interrupted};
  std::string error;
  if (!appendLine(dir / "accounting.jsonl", accountLine(account), error) && out.error.empty()) out.error = error;
  out.ok = ran && out.error.empty();
  return out;
}

}  // namespace formsim::scenarios
