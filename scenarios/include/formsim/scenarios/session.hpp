#pragma once
// A scenario being run: the simulation, its fault scheduler, the events so far, and the
// run's record (digest, expectations, recovery), advanced one controller sample at a time
// by whoever drives it: `formsim run`, `check`, `sweep`, the play window, Python. The
// scenario stays as it was loaded; what is changed live (faults injected or ended, roles,
// holds of the reference) is runtime data, each change a fault or a hold that a scenario
// file could hold too, so that a live run replays exactly from a saved file.
//
// The split is MuJoCo's mjModel / mjData around mj_step: ScenarioDef is the model,
// Session the data, step() the step.

#include <formsim/engine/records.hpp>
#include <formsim/engine/simulation.hpp>
#include <formsim/engine/snapshot.hpp>
#include <formsim/faults/scheduler.hpp>
#include <formsim/scenarios/diagnostics.hpp>
#include <formsim/scenarios/expectation.hpp>
#include <formsim/scenarios/scenario_def.hpp>

#include <toml++/toml.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::scenarios {

class RunOutputs;
class Session;

/// One line of events.jsonl, as a value: what happened, when, and the line itself.
struct SessionEvent {
  std::int64_t sample = 0;
  double t = 0.0;        ///< s
  std::string type;      ///< "topology", "fault_start", "fault_end", "isolated", ...
  std::string json;      ///< the events.jsonl line, without its newline
  // The parts a log or a window shows, as values (the line has them all).
  std::string faultId, faultKind;    ///< fault_start, fault_end
  std::vector<std::string> targets;  ///< fault_start, fault_end: robot ids and links
  std::vector<int> robots;           ///< topology: cut-off robots; isolated, reconnected: the robots
  bool spanningTree = true;          ///< topology
  std::string quantity;              ///< non_finite: the value that is not finite
};

/// The outcome of a live change: what was done, or why nothing was.
struct LiveResult {
  bool ok = false;
  std::string message;
  std::string faultId;                   ///< the fault injected or ended, when there is one
  double t = 0.0;                        ///< s, when the change takes effect
  std::vector<Diagnostic> diagnostics;   ///< a fault entry's problems, as the loader reports them
};

/// Sees the session after every controller sample (frames, the window).
class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  virtual void afterSample(const Session& session) = 0;
};

struct SessionOptions {
  /// s of sent messages kept beyond what the scenario's own delays need, so that a
  /// comm_delay injected live up to this long acts exactly as if it had been in the file.
  double liveDelayHistory = 0.0;
};

/// A scenario opened from a file or text: the session, or the problems that stopped it.
struct OpenResult {
  std::unique_ptr<Session> session;
  std::vector<Diagnostic> diagnostics;  ///< errors and warnings, in file order
  bool ok() const { return session != nullptr; }
};

class Session {
 public:
  /// `scenario` must have loaded without errors.
  explicit Session(ScenarioDef scenario, SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Loads a scenario file, or text, with `--set`-style overrides ("key.path=value").
  static OpenResult open(const std::string& path, std::span<const std::string> overrides = {},
                         SessionOptions options = {});
  static OpenResult fromText(const std::string& text, const std::string& name,
                             std::span<const std::string> overrides = {}, SessionOptions options = {});

  const ScenarioDef& scenario() const;
  const engine::Simulation& simulation() const;
  const faults::FaultScheduler& faults() const;

  // Stepping.
  /// One controller sample with its faults; false, and nothing done, once the run is over.
  bool step();
  /// Steps until the simulated time reaches `t` (s, rounded to a sample) or the run ends;
  /// stops early, returning false, when `stop` is set. True when it got there.
  bool runUntil(double t, const std::atomic<bool>* stop = nullptr);
  /// Steps to the end of the scenario's duration (or until `stop`).
  bool run(const std::atomic<bool>* stop = nullptr);
  /// A flag the simulation reads between physics steps too (Simulation::setStopFlag): a
  /// stop cuts a long sample short, and the session is then over, that sample unrecorded.
  void setStopFlag(const std::atomic<bool>* stop);
  /// Warnings the run gave since the last call, in time order: a topology change that
  /// made the paper's estimator diverge (its sampled spectral radius >= 1).
  std::vector<std::string> takeNotices();
  std::int64_t sample() const;  ///< controller samples done
  double time() const;          ///< s simulated: sample() * T
  double duration() const;      ///< s, the scenario's
  bool finished() const;

  // What the run shows.
  /// The last sample's record: what its timeseries.csv rows hold, as values.
  const engine::SampleRecord& lastRecord() const;
  /// Every event so far, oldest first, as events.jsonl has them.
  const std::vector<SessionEvent>& events() const;
  /// The digest of the recorded results so far; summary.json's once the run is over.
  std::string digest() const;
  /// The [[expect]] entries judged on the run so far.
  std::vector<ExpectationResult> expectations() const;
  /// summary.json of the run so far.
  std::string summaryJson() const;
  /// s of wall time spent stepping.
  double wallSeconds() const;
  /// The world as it is now, for drawing: robots, links, faults, the scenario's name.
  void fillSnapshot(engine::WorldSnapshot& snapshot) const;

  // Live control. Each change takes effect at a sample boundary: `at` (s, rounded to a
  // sample, not before the next one) or, without it, the next sample, time().
  /// A [[faults]] entry: its TOML keys, read and checked as the loader reads the file's.
  /// Its own `at` counts when the argument is absent.
  LiveResult inject(const toml::table& entry, std::optional<double> at = {});
  /// The same from text: the keys of one entry ("id = ...\nkind = ...").
  LiveResult inject(std::string_view entryToml, std::optional<double> at = {});
  /// Ends a fault, the scenario's or a live one; one not started by then never starts.
  LiveResult endFault(std::string_view id, std::optional<double> at = {});
  /// Gives a robot (by scenario id) a role from then on: a role_change fault.
  LiveResult setRole(int robotId, engine::Role role, std::optional<double> at = {});
  /// Holds the reference xi_d at a pose, or gives it back to its trajectory.
  LiveResult holdReference(const engine::Vec2& position, double theta, std::optional<double> at = {});
  LiveResult releaseReference(std::optional<double> at = {});

  /// What a replay needs: the scenario's faults come first in the schedule, in file
  /// order, the live ones after them in the order they were added.
  std::size_t fileFaultCount() const;
  /// Indices of the scenario's faults whose end was set live, ascending.
  const std::vector<std::size_t>& endedFileFaults() const;
  /// Holds added live, in time order, at most one per sample.
  const std::vector<engine::ReferenceHold>& liveHolds() const;
  /// Index in faults().schedule() of the fault with this id, or none.
  std::optional<std::size_t> faultIndex(std::string_view id) const;
  /// Whether fault `index` is in force at the next sample.
  bool inForce(std::size_t index) const;

  /// Puts the simulation, unrun, in the structural state the faults give it at `t` (s):
  /// links, roles, robots present. `formsim graph --at`.
  void applyFaultStructureAt(double t);

  /// Records the loader's warnings as events at t = 0 (they are part of the digest, after
  /// the CSV header and before the first sample); ignored once a sample has run.
  void recordWarnings(std::span<const std::string> warnings);

  /// Observers see the session after every sample; they must outlive it or be removed.
  void addObserver(SessionObserver* observer);
  void removeObserver(SessionObserver* observer);
  /// Rows and event lines also go to `outputs` (opened), from the next sample on; null
  /// detaches. Warnings recorded at t = 0 are written when it is attached before step 1.
  void attachOutputs(RunOutputs* outputs);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace formsim::scenarios
