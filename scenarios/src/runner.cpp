#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/runner.hpp>

#include <memory>

namespace formsim::scenarios {

ScenarioRunner::ScenarioRunner(const ScenarioDef& scenario) : session_(scenario) {}

RunReport ScenarioRunner::run(const RunOptions& options) {
  RunReport report;
  Session& session = session_;
  session.recordWarnings(options.warnings);
  std::unique_ptr<RunOutputs> outputs;
  if (!options.outDir.empty()) {
    // A run killed in this folder left its partial files behind (their locks are free now).
    report.removedStalePartials = removeStalePartials(options.outDir);
    outputs = std::make_unique<RunOutputs>(options.outDir, session.scenario().output.timeseries,
                                           session.scenario().sim.safety.enabled,
                                           session.simulation().lastRecord().schemeColumns);
    if (!outputs->open(report.error)) return report;
    session.attachOutputs(outputs.get());
  }
  if (options.observer) session.addObserver(options.observer);
  session.setStopFlag(options.stop);
  auto progress = [&](bool done, double wall) {
    if (options.progress) options.progress(RunProgress{session.time(), session.duration(), wall, done});
  };
  while (!session.finished()) {
    if (options.stop && options.stop->load()) {
      report.error = "interrupted";
      break;
    }
    session.step();
    if (options.notice) {
      for (const std::string& notice : session.takeNotices()) options.notice(notice);
    }
    if (session.simulation().cutShort()) {
      report.error = "interrupted";
      break;
    }
    // A state that stopped being finite, or a full disk, ends the run here.
    const auto& failure = session.simulation().failure();
    if (failure || (outputs && outputs->failed())) {
      report.error = failure ? failure->message() : outputs->error();
      std::string kept;
      if (failure && outputs && outputs->commitIncomplete(kept)) {
        report.error += "; " + options.outDir + " holds timeseries.csv and events.jsonl up to that sample, no summary.json";
      }
      break;
    }
    // The session's own wall time, as the last call and the summary give it: one clock, so
    // the calls' times never run backwards (a clock of the whole loop ran ahead of it).
    if (options.progress && (session.sample() & 31) == 0) progress(false, session.wallSeconds());
  }
  if (options.observer) session.removeObserver(options.observer);
  session.setStopFlag(nullptr);
  session.attachOutputs(nullptr);
  // The session's wall time is the summary's: the last progress line shows the same speed.
  report.wallSeconds = session.wallSeconds();
  progress(true, report.wallSeconds);
  if (!report.error.empty()) return report;  // the outputs' destructor removes the partial files
  report.digest = session.digest();
  report.expectations = session.expectations();
  report.summaryJson = session.summaryJson();
  if (outputs && !outputs->commit(report.summaryJson, report.error)) {
    outputs->discard();
    return report;
  }
  report.completed = true;
  return report;
}

}  // namespace formsim::scenarios
