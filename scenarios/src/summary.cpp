#include <formsim/scenarios/summary.hpp>

#include "summary_contacts.hpp"

#include <nlohmann/json.hpp>

namespace formsim::scenarios {

namespace {

nlohmann::ordered_json summaryObject(const engine::MetricSummary& s) {
  return {{"mean", s.mean}, {"max", s.max}, {"final", s.final}, {"settled_mean", s.settledMean},
          {"settled_max", s.settledMax}};
}

}  // namespace

std::string summaryJson(const ScenarioDef& scenario, const engine::Simulation& sim, const RunFacts& facts) {
  const engine::SimulationDef& def = sim.def();
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["source"] = scenario.sourcePath;
  j["seed"] = def.seed;
  j["duration_s"] = sim.time();
  j["physics_step_s"] = def.physicsStep;
  j["controller_period_s"] = def.controllerPeriod();
  j["steps"] = sim.step();
  j["samples"] = sim.sample();
  j["robots"] = def.robots.size();
  j["scheme"] = def.schemeName;
  // Diverged: a topology change left graphs on which the estimator is unstable, and the
  // estimates grew from then on.
  const double errorAtEnd = sim.lastRecord().team.estimationError;
  const bool diverged = facts.divergence && errorAtEnd > facts.divergence->estimationErrorThen;
  j["diverged"] = diverged;
  if (diverged) {
    j["divergence"] = {{"t", facts.divergence->t},
                       {"spectral_radius", facts.divergence->spectralRadius},
                       {"estimation_error_then_m", facts.divergence->estimationErrorThen},
                       {"estimation_error_end_m", errorAtEnd}};
  }
  j["wall_time_s"] = facts.wallSeconds;
  j["realtime_factor"] = facts.wallSeconds > 0 ? sim.time() / facts.wallSeconds : 0.0;
  j["digest"] = facts.digest;
  j["overrides"] = scenario.overrides;
  nlohmann::ordered_json metrics;
  for (engine::Metric m : engine::kAllMetrics) {
    metrics[std::string(engine::metricName(m))] = summaryObject(sim.teamSummary(m));
  }
  j["metrics"] = metrics;
  j["contacts"] = contactsJson(sim.teamContacts());
  if (def.safety.enabled) j["safety"] = safetyTeamJson(sim);
  nlohmann::ordered_json perRobot = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < def.robots.size(); ++i) {
    nlohmann::ordered_json r;
    r["id"] = def.robots[i].id;
    r["role"] = engine::roleName(sim.role(static_cast<int>(i)));
    for (engine::Metric m : engine::kAllMetrics) {
      if (m == engine::Metric::kFormationError) continue;
      r[std::string(engine::metricName(m))] = summaryObject(sim.robotSummary(static_cast<int>(i), m));
    }
    r["contacts"] = contactsJson(sim.robotContacts(static_cast<int>(i)));
    if (const auto safety = sim.safetySummary(static_cast<int>(i))) r["safety"] = safetyRobotJson(*safety);
    perRobot.push_back(r);
  }
  j["per_robot"] = perRobot;
  nlohmann::ordered_json faultList = nlohmann::ordered_json::array();
  for (const FaultReport& report : facts.faults) {
    const faults::ScheduledFault& f = *report.fault;
    nlohmann::ordered_json entry;
    entry["id"] = f.def.id;
    entry["kind"] = faults::faultKindName(f.def.kind());
    entry["t_start"] = f.tStart;
    entry["t_end"] = f.tEnd >= 0 ? nlohmann::ordered_json(f.tEnd) : nlohmann::ordered_json(nullptr);
    entry["targets"] = report.targets;
    entry["peak_formation_error_m"] = report.outcome.peakFormationError;
    entry["peak_estimation_error_m"] = report.outcome.peakEstimationError;
    entry["recovery_time_s"] = report.outcome.recoveryTime ? nlohmann::ordered_json(*report.outcome.recoveryTime)
                                                           : nlohmann::ordered_json(nullptr);
    entry["iae"] = report.outcome.integralAbsoluteError;
    entry["contacts"] = report.outcome.contacts;
    faultList.push_back(entry);
  }
  j["recovery"] = {{"metric", scenario.recovery.metric},
                   {"threshold", scenario.recovery.threshold},
                   {"hold_s", scenario.recovery.holdTime}};
  j["faults"] = faultList;
  auto number = [](const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json expectations = nlohmann::ordered_json::array();
  for (const ExpectationResult& e : facts.expectations) {
    nlohmann::ordered_json entry;
    entry["name"] = e.name;
    entry["passed"] = e.passed;
    entry["value"] = number(e.value);
    entry["threshold"] = e.threshold;
    entry["margin"] = number(e.margin);
    entry["skipped"] = e.skipped;
    entry["robot"] = e.robot ? nlohmann::ordered_json(*e.robot) : nlohmann::ordered_json(nullptr);
    entry["note"] = e.note;
    entry["account"] = e.account;
    if (e.recovery) {
      entry["recovery"] = {{"metric", std::string(engine::metricName(e.recovery->metric))},
                           {"threshold", e.recovery->threshold},
                           {"hold_s", e.recovery->hold},
                           {"same_as_scenario", e.recovery->sameAsScenario}};
    }
    expectations.push_back(entry);
  }
  j["expectations"] = expectations;
  return j.dump(2) + "\n";
}

}  // namespace formsim::scenarios
