#pragma once
// A running simulation: the mutable state of a SimulationDef, and the step that
// advances it by one controller sample. The order of the phases is written once, in
// Simulation::advance().

#include <formsim/engine/contacts.hpp>
#include <formsim/engine/records.hpp>
#include <formsim/engine/scheme.hpp>
#include <formsim/engine/seams.hpp>
#include <formsim/engine/simulation_def.hpp>
#include <formsim/engine/snapshot.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace formsim::engine {

class Simulation;

/// One message a robot holds from one in-edge (Simulation::heldMessages).
struct HeldMessage {
  int sender = -1;            ///< the sender's robot index
  std::int64_t sentAt = -1;   ///< the sample it was sent after; -1: the initial message
  bool fresh = false;         ///< delivered at the last sample; false: held from before
  double weight = 1.0;        ///< the edge's weight
  std::vector<double> payload;
};

/// Called at the start of every controller sample, before anything else: the place where
/// a fault scheduler changes the seams and the leader set.
class SampleHook {
 public:
  virtual ~SampleHook() = default;
  virtual void beforeSample(Simulation& sim) = 0;
};

class Simulation {
 public:
  /// `def` must pass validate(); the constructor asserts it.
  explicit Simulation(SimulationDef def);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One controller sample: T / h physics steps. Returns false once the duration is over,
  /// and for a sample whose state is not finite: that sample's record and a kNonFinite
  /// event are kept, no physics step is taken, and failure() says what broke.
  bool advance(SampleHook* hook = nullptr);
  /// Runs to the end of the duration.
  void run(SampleHook* hook = nullptr);

  const SimulationDef& def() const;
  std::int64_t sample() const;      ///< controller samples done
  std::int64_t step() const;        ///< physics steps done
  double time() const;              ///< s, = step() * h
  bool finished() const;           ///< the duration is over, or the run failed
  /// Set when a sample's state was not finite; the simulation then stays finished.
  const std::optional<SimulationFailure>& failure() const;
  /// A flag read between physics steps, so that a stop (a signal) is seen within one step
  /// even when a sample takes minutes. A sample it cuts short leaves the simulation
  /// finished and mid-sample, never to go on (cutShort()); null, the default, reads none.
  void setStopFlag(const std::atomic<bool>* stop);
  bool cutShort() const;

  /// The record of the last sample (its metrics are at time sample * T before the steps).
  const SampleRecord& lastRecord() const;
  /// Events since the last call, oldest first.
  std::vector<SimEvent> takeEvents();
  /// Run summaries: team and per robot.
  MetricSummary teamSummary(Metric metric) const;
  MetricSummary robotSummary(int robotIndex, Metric metric) const;
  /// Collisions over the run (contacts.hpp): the team's, and one robot's.
  ContactSummary teamContacts() const;
  ContactSummary robotContacts(int robotIndex) const;
  /// What the safety layer did to a robot's commands; nothing when it is off.
  std::optional<SafetySummary> safetySummary(int robotIndex) const;

  /// What faults may change. Set seams().topologyChanged after a structural change.
  Seams& seams();
  const Seams& seams() const;
  Role role(int robotIndex) const;
  void setRole(int robotIndex, Role role);
  /// Moves the leaders' reference (the interactive window drags it); the trajectory's
  /// sample at the current time is replaced by this state and a zero rate.
  void overrideReference(const std::optional<ReferenceSample>& reference);
  /// Adds a hold of the reference (trajectory.hpp) that takes effect at the first sample
  /// at or after hold.t, which must not be before the next sample, sample() * T: the
  /// window holds xi_d where the user drags it. The hold joins def().trajectory.holds, so
  /// a scenario that lists the same holds replays the run exactly.
  void appendReferenceHold(const ReferenceHold& hold);

  /// Samples of sent messages kept for delayed delivery: at least def().messageHistory,
  /// more once reserveMessageHistory() grew it.
  int messageHistory() const;
  /// Keeps at least `samples` of sent messages from now on, for a delay added while the
  /// simulation runs (CommunicationLayer::growHistory).
  void reserveMessageHistory(int samples);

  /// The current estimation and control graphs with seams applied.
  Digraph effectiveEstimationGraph() const;
  Digraph effectiveControlGraph() const;
  LeaderReachability leaderReachability() const;
  /// The spectral radius of the paper's sampled estimator on effectiveEstimationGraph()
  /// with the roles now (estimator_stability.hpp; below 1 it converges); nothing for a
  /// team larger than kMaxStabilityCheckRobots.
  std::optional<double> estimatorSpectralRadius() const;
  /// The messages robot `robot` holds on its in-edges of graph `g` (scheme.hpp), as its
  /// last sample saw them, in Digraph::inEdges order. The paper's scheme's payloads are
  /// laid out as its interface form sends them: (xi, xidot) on the estimation graph, e on
  /// the control graph.
  std::vector<HeldMessage> heldMessages(int robot, SchemeGraph g) const;

  void fillSnapshot(WorldSnapshot& snapshot) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace formsim::engine
