// Readers of the small tables that set up a run: [scenario], [simulation], [output],
// [metrics] and [limits].
#include "section_readers.hpp"

#include <cmath>

namespace formsim::scenarios {

namespace limits = engine::limits;

std::string aboveLimit(const std::string& what, const std::string& limitKey, std::int64_t limit,
                       double cap) {
  return what + ", above the limit of " + std::to_string(limit) + "; raise it with [limits] " +
         limitKey + " = N or --set limits." + limitKey + "=N (at most " + formatNumber(cap) + ")";
}

void readLimits(TableReader& table, LimitsDef& out) {
  table.integer64("max_robots", out.maxRobots, {.atLeast = 1.0, .atMost = kMaxRobotsCap});
  table.integer64("max_steps", out.maxSteps, {.atLeast = 1.0, .atMost = limits::kMaxSteps});
  table.integer64("max_frames", out.maxFrames, {.atLeast = 1.0, .atMost = kMaxFramesCap});
  table.integer64("max_edges", out.maxEdges, {.atLeast = 1.0, .atMost = kMaxEdgesCap});
}

void readScenarioInfo(TableReader& table, const std::string& defaultName, ScenarioDef& out) {
  out.name = defaultName;
  table.string("name", out.name);
  table.string("description", out.description);
  if (out.name.empty()) {
    table.sink().error(table.get("name") ? table.get("name")->source() : table.where(),
                       table.pathOf("name"), "must not be empty");
  }
}

void readSimulation(TableReader& table, const LimitsDef& bounds, engine::SimulationDef& out) {
  // Above 0.1 s the tyre and motor models stop being stable (the engine's limit).
  const bool durationOk = table.number("duration", out.duration, kPositive);
  const bool stepOk = table.number("physics_step", out.physicsStep, within(limits::kPhysicsStep));
  // The default period is 0.05 s whatever the physics step, not 5 steps of it.
  double period = engine::SimulationDef{}.controllerPeriod();
  const bool periodGiven = table.number("controller_period", period, kPositive);
  // Counted in double: a duration of 1e20 s must be refused, not wrap to zero steps.
  const double runSteps = out.duration / out.physicsStep;
  if (runSteps > static_cast<double>(bounds.maxSteps) && (durationOk || stepOk)) {
    const toml::node* where = table.get(durationOk ? "duration" : "physics_step");
    table.sink().error(where->source(), table.pathOf(durationOk ? "duration" : "physics_step"),
                       aboveLimit(formatNumber(out.duration) + " s is " + formatNumber(std::ceil(runSteps)) +
                                      " physics steps of " + formatNumber(out.physicsStep) + " s",
                                  "max_steps", bounds.maxSteps, limits::kMaxSteps));
  }
  if (period / out.physicsStep > limits::kMaxStepsPerSample) {
    const toml::node* where = table.get(periodGiven ? "controller_period" : "physics_step");
    table.sink().error(where ? where->source() : table.where(), table.pathOf("controller_period"),
                       "is " + formatNumber(period / out.physicsStep) + " physics steps of " +
                           formatNumber(out.physicsStep) + " s; at most " +
                           formatNumber(limits::kMaxStepsPerSample) + " steps are allowed");
    period = out.physicsStep;
  }
  std::int64_t seed = static_cast<std::int64_t>(out.seed);
  if (table.integer64("seed", seed, kNonNegative)) {
    out.seed = static_cast<std::uint64_t>(seed);
  }
  table.number("settle_time", out.settleTime, kTime);
  table.integer("threads", out.threads, within(limits::kThreads));

  // The controller runs every whole number of physics steps, so a period that is not one
  // is rounded, and said so: the run would otherwise quietly sample at another rate.
  const double ratio = period / out.physicsStep;
  const double steps = std::max(1.0, std::round(ratio));
  out.stepsPerSample = static_cast<int>(steps);
  if (durationOk && out.duration < 0.5 * out.controllerPeriod()) {
    table.sink().error(table.get("duration")->source(), table.pathOf("duration"),
                       formatNumber(out.duration) + " s is shorter than half a controller period (" +
                           formatNumber(out.controllerPeriod()) + " s): the run would have no sample");
  }
  if (std::abs(ratio - steps) > 1e-9 * std::max(1.0, ratio)) {
    const toml::node* where = table.get(periodGiven ? "controller_period" : "physics_step");
    table.sink().warning(where ? where->source() : table.where(), table.pathOf("controller_period"),
                         "controller period " + formatNumber(period) +
                             " s is not a whole multiple of physics_step " +
                             formatNumber(out.physicsStep) + " s; using " +
                             std::to_string(out.stepsPerSample) + " steps (" +
                             formatNumber(out.controllerPeriod()) + " s)");
  }
  if (out.settleTime >= out.duration && table.has("settle_time")) {
    table.sink().warning(table.get("settle_time")->source(), table.pathOf("settle_time"),
                         "is not before the end of the run (duration " +
                             formatNumber(out.duration) + " s): the settled summaries are empty");
  }
}

void readOutput(TableReader& table, OutputDef& out) {
  // Beyond a million samples a row, a run records its first sample and nothing else.
  table.integer("record_every", out.recordEvery, {.atLeast = 1.0, .atMost = 1e6});
  table.boolean("timeseries", out.timeseries);
  table.integer("trail_length", out.trailLength, {.atLeast = 0.0, .atMost = 1e6});
}

void readMetrics(TableReader& table, engine::SimulationDef& out) {
  // Every pair is measured every sample: ten million is already ~0.1 s a sample.
  table.integer("max_formation_pairs", out.maxFormationPairs, {.atLeast = 1.0, .atMost = 1e7});
}

}  // namespace formsim::scenarios
