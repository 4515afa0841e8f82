#pragma once
// summary.json: the run's identity, its speed, and every metric's summary, team and per
// robot (docs/spec.md, section 6; the contract is in docs/outputs.md).

#include <formsim/engine/simulation.hpp>
#include <formsim/faults/recovery.hpp>
#include <formsim/faults/scheduler.hpp>
#include <formsim/scenarios/expectation.hpp>
#include <formsim/scenarios/scenario_def.hpp>

#include <optional>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// One fault as the summary reports it.
struct FaultReport {
  const faults::ScheduledFault* fault = nullptr;
  std::vector<std::string> targets;  ///< robot ids and links ("2->3"), as resolved
  faults::FaultOutcome outcome;
};

/// The estimator's graphs became unstable during the run: the sampled spectral radius of
/// the paper's estimator on the graphs a topology change left in effect was >= 1.
struct Divergence {
  double t = 0.0;              ///< s, the topology change
  double spectralRadius = 0.0;
  double estimationErrorThen = 0.0;  ///< m, the team's, at that change
};

struct RunFacts {
  double wallSeconds = 0.0;
  /// The last topology change that left an unstable estimator in effect, if any.
  std::optional<Divergence> divergence;
  std::string digest;
  std::vector<FaultReport> faults;
  std::vector<ExpectationResult> expectations;  ///< judged [[expect]] entries
};

std::string summaryJson(const ScenarioDef& scenario, const engine::Simulation& sim, const RunFacts& facts);

}  // namespace formsim::scenarios
