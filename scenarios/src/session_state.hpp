#pragma once
// What a Session holds, shared by session.cpp (stepping, the run's record) and
// session_live.cpp (live control).

#include <formsim/faults/faulted_simulation.hpp>
#include <formsim/faults/recovery.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/session.hpp>
#include <formsim/scenarios/summary.hpp>

#include <string>
#include <vector>

namespace formsim::scenarios {

struct Session::State {
  State(ScenarioDef scenario, SessionOptions options);

  /// Records one event, its events.jsonl line (with its newline) in `event.json`: digest,
  /// outputs, events().
  void record(SessionEvent event);
  /// The record of the sample just done: its events, team history, expectations, rows.
  void afterSample();
  /// A fault's outcome under [recovery] (peaks, recovery time, contacts, its window),
  /// judged up to the next fault to start.
  faults::FaultOutcome outcomeOf(const faults::ScheduledFault& fault) const;
  /// A hold (or release) of the reference at `at` or the next sample, kept for a replay.
  LiveResult addHold(engine::ReferenceHold hold, std::optional<double> at);

  const ScenarioDef scenario;  // never changed: live changes are the runtime data below
  SessionOptions options;
  faults::FaultedSimulation run;
  engine::Simulation& sim;            // run's
  faults::FaultScheduler& scheduler;  // run's

  std::vector<SessionEvent> events;
  ResultDigest digest;
  std::string rows;  // this sample's timeseries rows, reused
  faults::TeamHistory history;
  ExpectationRecorder expectations;
  double wallSeconds = 0.0;

  std::vector<SessionObserver*> observers;
  RunOutputs* outputs = nullptr;

  // Live changes, for a saved replay.
  std::vector<std::size_t> endedFileFaults;
  std::vector<engine::ReferenceHold> liveHolds;
  int roleChanges = 0;  // numbers the ids of setRole's faults

  // The estimator made unstable by a topology change still in effect (summary.json's
  // "diverged"), and the warnings said of it not yet taken (Session::takeNotices).
  std::optional<Divergence> divergence;
  std::vector<std::string> notices;
  void noteTopology(const engine::SimEvent& e);
};

}  // namespace formsim::scenarios
