// formsim.run() and formsim.check(): whole runs, as `formsim run` and `formsim check` make
// them (ScenarioRunner, forEachInParallel), on a worker thread so that Ctrl-C reaches
// them. Each run comes back as a dict that formsim._results turns into a RunResult.
#include "batch_binding.hpp"

#include "errors.hpp"
#include "interruptible.hpp"

#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/parallel_runs.hpp>
#include <formsim/scenarios/runner.hpp>

#include <pybind11/stl.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace formsim::python {

namespace {

// One scenario file with one seed, loaded, and then its report.
struct RunItem {
  std::string path;
  scenarios::ScenarioDef scenario;
  std::vector<std::string> warnings;
  std::string outDir;
  scenarios::RunReport report;
};

// Loads before anything runs, as the command line does: a bad file raises ScenarioError
// and runs nothing. The loader's warnings are Python warnings when `warn` is set (the
// seeds of one file give the same ones) and events of the run always.
RunItem loadItem(const std::string& path, const std::vector<std::string>& overrides, bool warn) {
  scenarios::LoadResult loaded;
  {
    py::gil_scoped_release release;
    loaded = scenarios::loadScenarioFile(path, overrides);
  }
  if (!loaded.ok()) raiseScenarioError(loaded.diagnostics, path + ": the scenario has errors");
  if (warn) warnAll(loaded.diagnostics);
  RunItem item{path, std::move(*loaded.scenario), {}, {}, {}};
  for (const scenarios::Diagnostic& d : loaded.diagnostics)
    if (d.severity == scenarios::Severity::kWarning) item.warnings.push_back(d.format());
  return item;
}

void runItem(RunItem& item, const std::atomic<bool>& stop) {
  scenarios::ScenarioRunner runner(item.scenario);
  scenarios::RunOptions options;
  options.outDir = item.outDir;
  options.stop = &stop;
  options.warnings = item.warnings;
  item.report = runner.run(options);
}

py::dict resultOf(const RunItem& item) {
  py::dict out;
  out["path"] = item.path;
  out["scenario"] = item.scenario.name;
  out["seed"] = item.scenario.sim.seed;
  out["completed"] = item.report.completed;
  out["passed"] = item.report.passed();
  out["digest"] = item.report.digest;
  out["error"] = item.report.completed ? py::object(py::none()) : py::object(py::str(item.report.error));
  out["summary_json"] = item.report.summaryJson;
  out["out"] = item.outDir.empty() ? py::object(py::none()) : py::object(py::str(item.outDir));
  out["wall_seconds"] = item.report.wallSeconds;
  return out;
}

py::dict runFile(const std::string& path, const std::vector<std::string>& overrides, std::optional<std::string> out) {
  RunItem item = loadItem(path, overrides, true);
  // `formsim run`'s default folder: the scenario names it, as one safe path component.
  item.outDir = out ? *out : "runs/" + scenarios::safePathComponent(item.scenario.name);
  scenarios::removeStalePartials(item.outDir);
  // A run that stops (Ctrl-C, an error) leaves no folder it made and wrote nothing into.
  std::error_code ec;
  const bool existed = std::filesystem::exists(item.outDir, ec);
  const auto removeIfLeftEmpty = [&] {
    std::error_code ignored;
    if (!existed && std::filesystem::is_empty(item.outDir, ignored)) std::filesystem::remove(item.outDir, ignored);
  };
  try {
    runOnWorker([&](const std::atomic<bool>& stop) { runItem(item, stop); });
  } catch (...) {
    removeIfLeftEmpty();
    throw;
  }
  if (!item.report.completed) {
    removeIfLeftEmpty();
    raiseSimulationError(path + ": " + item.report.error);
  }
  return resultOf(item);
}

py::list checkFiles(const std::vector<std::string>& paths, const std::optional<std::vector<std::uint64_t>>& seeds,
                    int jobs, const std::vector<std::string>& overrides) {
  std::vector<RunItem> items;
  for (const std::string& path : paths) {
    const std::vector<std::optional<std::uint64_t>> seedList =
        seeds ? std::vector<std::optional<std::uint64_t>>(seeds->begin(), seeds->end())
              : std::vector<std::optional<std::uint64_t>>{std::nullopt};
    for (std::size_t s = 0; s < seedList.size(); ++s) {
      std::vector<std::string> withSeed;
      if (seedList[s]) withSeed.push_back("simulation.seed=" + std::to_string(*seedList[s]));
      withSeed.insert(withSeed.end(), overrides.begin(), overrides.end());
      items.push_back(loadItem(path, withSeed, s == 0));
    }
  }
  const int threads = jobs > 0 ? jobs : scenarios::hardwareJobs();
  runOnWorker([&](const std::atomic<bool>& stop) {
    scenarios::forEachInParallel(items.size(), threads, [&](std::size_t i) { runItem(items[i], stop); }, &stop);
  });
  py::list results;
  for (const RunItem& item : items) results.append(resultOf(item));
  return results;
}

}  // namespace

void bindBatch(py::module_& m) {
  m.def("_run", &runFile, py::arg("path"), py::arg("overrides"), py::arg("out"),
        "Runs a scenario file to its end with its outputs (formsim.run).");
  m.def("_check", &checkFiles, py::arg("paths"), py::arg("seeds"), py::arg("jobs"), py::arg("overrides"),
        "Runs scenario files for seeds in parallel (formsim.check).");
}

}  // namespace formsim::python
