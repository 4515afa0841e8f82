#pragma once
// The fault scheduler: resolves each fault's random parts from its own stream, starts and
// ends faults at controller-sample boundaries, and writes their effects into the engine's
// seams. The estimator and controller never see it: only messages that do not arrive,
// wheels that do not turn, odometry that lies.

#include <formsim/engine/random.hpp>
#include <formsim/engine/simulation.hpp>
#include <formsim/faults/fault_def.hpp>

#include <cstdint>
#include <map>
#include <utility>
#include <string>
#include <vector>

namespace formsim::faults {

/// A fault with its times in samples and its random parts drawn.
struct ScheduledFault {
  FaultDef def;
  std::int64_t startSample = 0;
  std::int64_t endSample = -1;  ///< -1: permanent
  double tStart = 0.0;          ///< s
  double tEnd = -1.0;           ///< s; -1: permanent
  bool active = false;
  std::vector<int> robots;             ///< robot indices, resolved when it starts
  std::vector<int> estimationLinks;    ///< edge indices into the estimation graph
  std::vector<int> controlLinks;       ///< edge indices into the control graph
  std::vector<char> burstBad;          ///< Gilbert-Elliott state per link (estimation, then control)
  engine::Random stream;               ///< per-sample draws (loss, jitter, noise)
  engine::Random targetStream;         ///< "random:N" draws
};

struct FaultEvent {
  std::int64_t sample = 0;
  double t = 0.0;
  bool start = true;  ///< false: the fault ended
  const ScheduledFault* fault = nullptr;
};

class FaultScheduler : public engine::SampleHook {
 public:
  FaultScheduler(const engine::SimulationDef& def, std::vector<FaultDef> faults);

  /// Message history the comm_delay faults need (SimulationDef::messageHistory).
  static int requiredMessageHistory(const engine::SimulationDef& def, const std::vector<FaultDef>& faults);

  void beforeSample(engine::Simulation& sim) override;
  /// Puts the simulation in the structural state of sample `sample` (which faults are
  /// active, links, roles), without running anything: `formsim graph --at`.
  void applyStructureAt(engine::Simulation& sim, std::int64_t sample);

  std::vector<FaultEvent> takeEvents();
  const std::vector<ScheduledFault>& schedule() const { return faults_; }

 private:
  void resolveTargets(ScheduledFault& fault, const engine::Simulation& sim);
  void applyStructure(engine::Simulation& sim);
  void applySampleEffects(engine::Simulation& sim);

  const engine::SimulationDef& def_;
  std::vector<ScheduledFault> faults_;
  std::map<std::pair<int, int>, int> estimationIndex_;  // (from, to) robot indices -> edge index
  std::map<std::pair<int, int>, int> controlIndex_;
  std::vector<engine::Edge> estimationEdges_;
  std::vector<engine::Edge> controlEdges_;
  std::vector<int> stochastic_;   // indices of active faults with per-sample effects
  std::vector<FaultEvent> events_;
  std::int64_t nextChange_ = 0;   // the next sample at which some fault starts or ends
};

}  // namespace formsim::faults
