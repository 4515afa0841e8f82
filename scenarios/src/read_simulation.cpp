// Readers of the small tables that set up a run: [scenario], [simulation], [output], [metrics].
#include "section_readers.hpp"

#include <cmath>

namespace formsim::scenarios {

void readScenarioInfo(TableReader& table, const std::string& defaultName, ScenarioDef& out) {
  out.name = defaultName;
  table.string("name", out.name);
  table.string("description", out.description);
  if (out.name.empty()) {
    table.sink().error(table.get("name") ? table.get("name")->source() : table.where(),
                       table.pathOf("name"), "must not be empty");
  }
}

void readSimulation(TableReader& table, engine::SimulationDef& out) {
  // Above 0.1 s the tyre and motor models stop being stable (the engine's limit).
  constexpr double kMaxPhysicsStep = 0.1;
  table.number("duration", out.duration, kPositive);
  table.number("physics_step", out.physicsStep, {.above = 0.0, .atMost = kMaxPhysicsStep});
  // The default period is 0.05 s whatever the physics step, not 5 steps of it.
  double period = engine::SimulationDef{}.controllerPeriod();
  const bool periodGiven = table.number("controller_period", period, kPositive);
  std::int64_t seed = static_cast<std::int64_t>(out.seed);
  if (table.integer64("seed", seed, kNonNegative)) {
    out.seed = static_cast<std::uint64_t>(seed);
  }
  table.number("settle_time", out.settleTime, kNonNegative);

  // The controller runs every whole number of physics steps, so a period that is not one
  // is rounded, and said so: the run would otherwise quietly sample at another rate.
  const double ratio = period / out.physicsStep;
  const double steps = std::max(1.0, std::round(ratio));
  out.stepsPerSample = static_cast<int>(steps);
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
  table.integer("record_every", out.recordEvery, {.atLeast = 1.0});
  table.boolean("timeseries", out.timeseries);
  table.integer("trail_length", out.trailLength, kNonNegative);
}

void readMetrics(TableReader& table, engine::SimulationDef& out) {
  table.integer("max_formation_pairs", out.maxFormationPairs, {.atLeast = 1.0});
}

}  // namespace formsim::scenarios
