#pragma once
// Runs a loaded scenario headless to its end, on a Session: the simulation, its fault
// schedule, and its outputs (summary.json, timeseries.csv, events.jsonl).

#include <formsim/scenarios/expectation.hpp>
#include <formsim/scenarios/scenario_def.hpp>
#include <formsim/scenarios/session.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// How far a run has got, for a progress display (the app formats it: app/progress_line).
struct RunProgress {
  double simulated = 0.0;  ///< s of simulated time reached
  double duration = 0.0;   ///< s the run lasts
  double wall = 0.0;       ///< s of wall-clock time since the run started
  bool done = false;       ///< the last call: the run completed or stopped
};

struct RunOptions {
  std::string outDir;                      ///< empty: write no files
  /// Called every 32 controller samples, and once with `done` when the run ends; its
  /// last `wall` is the report's wallSeconds, so the two speeds shown agree.
  std::function<void(const RunProgress&)> progress;
  /// Called with each warning the run gives as it goes (Session::takeNotices), when set.
  std::function<void(const std::string&)> notice;
  const std::atomic<bool>* stop = nullptr; ///< set (by a signal handler) to stop early
  SessionObserver* observer = nullptr;     ///< frames, a test
  std::vector<std::string> warnings;       ///< the loader's warnings, logged as events at t = 0
};

struct RunReport {
  bool completed = false;
  std::string error;         ///< why not, when not completed
  double wallSeconds = 0.0;
  std::string digest;        ///< of the recorded results
  std::string summaryJson;   ///< what summary.json holds
  /// Partial files of killed runs that this run found in its output folder and removed.
  std::vector<std::string> removedStalePartials;
  /// Every [[expect]] entry, judged, in file order (docs/expectations.md).
  std::vector<ExpectationResult> expectations;

  /// Completed, and no expectation failed.
  bool passed() const { return completed && allPassed(expectations); }
};

class ScenarioRunner {
 public:
  explicit ScenarioRunner(const ScenarioDef& scenario);

  Session& session() { return session_; }
  const engine::Simulation& simulation() const { return session_.simulation(); }
  /// Runs to the end of the scenario's duration and writes the outputs.
  RunReport run(const RunOptions& options);

 private:
  Session session_;
};

}  // namespace formsim::scenarios
