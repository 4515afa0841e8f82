// The two stages of loading: parse the TOML (a syntax error stops here), then apply the
// overrides and read every table, collecting every problem; the engine's validate() has the
// last word on a scenario that read cleanly.
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/toml_parse.hpp>
#include <formsim/scenarios/overrides.hpp>

#include "diagnostic_sink.hpp"
#include "expectation_reader.hpp"
#include "fault_readers.hpp"
#include "profile_include.hpp"
#include "render_reader.hpp"
#include "section_readers.hpp"

#include <formsim/scenarios/input_file.hpp>
#include <formsim/scenarios/interrupt.hpp>

#include <formsim/engine/estimator_stability.hpp>
#include <formsim/engine/trajectory.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>
#include <sstream>

namespace formsim::scenarios {

namespace {

// The desired frame at t = 0, where a [team] starts its robots. A trajectory with errors
// has no trustworthy shape, so its start is taken as written.
engine::FormationState referenceStart(const engine::TrajectoryDef& trajectory, bool valid) {
  if (valid) {
    return engine::ReferenceTrajectory(trajectory).at(0.0).xi;
  }
  return engine::FormationState(trajectory.start.x(), trajectory.start.y(), trajectory.startTheta);
}

// The sampled estimator (rates one sample old, forward Euler) can diverge where the
// continuous scheme converges, e.g. on bipartite bidirectional follower graphs: its error
// iteration's spectral radius decides. Judged over the robots active at t = 0, like the
// spanning tree. A radius of 1 is what a robot cut off from the leaders gives, so it is
// news only when the spanning tree holds.
void checkSampledEstimator(const engine::SimulationDef& sim, std::span<const char> isActive,
                           bool spanningTree, const toml::source_region& graphWhere,
                           DiagnosticSink& sink) {
  constexpr double kTolerance = 1e-9;
  std::vector<engine::Role> roles;
  for (const engine::RobotDef& robot : sim.robots) roles.push_back(robot.role);
  const std::optional<double> radius = engine::estimatorSpectralRadius(
      sim.estimationGraph, roles, isActive, sim.gamma, sim.controllerPeriod(), sim.isolated);
  if (!radius) {
    return;  // too large a team to check
  }
  const bool diverges = *radius > 1.0 + kTolerance;
  const bool marginal = !diverges && *radius >= 1.0 - kTolerance;
  if (!diverges && !(marginal && spanningTree)) {
    return;
  }
  char text[64];
  // Four decimals say how far from 1 it is, unless they round it to 1.
  std::snprintf(text, sizeof text, "%.4f", *radius);
  if (diverges && std::string_view(text) == "1.0000") {
    std::snprintf(text, sizeof text, "%.10f", *radius);
  }
  char gammaT[32];
  std::snprintf(gammaT, sizeof gammaT, "%.3g", sim.gamma * sim.controllerPeriod());
  const std::string facts = "spectral radius " + std::string(marginal ? "1" : text) +
                            " (gamma T = " + gammaT + ")";
  const std::string seeDocs = "; see docs/scenario-reference.md, 'Choosing graphs'";
  if (diverges) {
    sink.warning(graphWhere, "estimation.graph",
                 "the sampled estimator diverges on this estimation graph: " + facts + seeDocs);
  } else {
    sink.warning(graphWhere, "estimation.graph",
                 "the sampled estimator is marginally stable on this estimation graph: " + facts +
                     ", so some estimation errors never decay although every robot hears from a "
                     "leader" + seeDocs);
  }
}

// The theory of docs/spec.md, section 2: estimates converge only when every robot hears, through
// the estimation graph, from some leader. Said as a warning, because a run that shows a
// robot drifting off is a legitimate experiment.
// A graph with errors is not the graph the author meant, so its reach is not judged.
void checkLeaders(const engine::SimulationDef& sim, bool graphValid,
                  const toml::source_region& graphWhere, DiagnosticSink& sink) {
  if (sim.robots.empty()) {
    return;
  }
  std::vector<char> isLeader;
  std::vector<char> isActive;
  for (const engine::RobotDef& robot : sim.robots) {
    isLeader.push_back(robot.role == engine::Role::kLeader ? 1 : 0);
    isActive.push_back(robot.active ? 1 : 0);
  }
  if (std::find(isLeader.begin(), isLeader.end(), 1) == isLeader.end()) {
    sink.add(Severity::kWarning, SourceLocation{sink.file(), 0, 0}, "",
             "no robot has role = \"leader\": nothing ties the estimates to the desired "
             "trajectory");
    return;
  }
  if (!graphValid) {
    return;
  }
  const engine::LeaderReachability reach =
      engine::checkLeaderSpanningTree(sim.estimationGraph, isLeader, isActive);
  if (!reach.spanningTree && !reach.cutOff.empty()) {
    std::string ids;
    for (const int index : reach.cutOff) {
      ids += (ids.empty() ? "" : ", ") + std::to_string(sim.robots[index].id);
    }
    const bool one = reach.cutOff.size() == 1;
    sink.warning(graphWhere, "estimation.graph",
                 "no directed spanning tree from the leaders: robot" +
                     std::string(one ? " " : "s ") + ids + (one ? " hears" : " hear") +
                     " from no leader, so " + (one ? "its estimate" : "their estimates") +
                     " will not converge to the desired formation state");
  }
  checkSampledEstimator(sim, isActive, reach.spanningTree, graphWhere, sink);
}

ScenarioDef readScenario(toml::table& root, const std::string& sourceName,
                         std::span<const std::string> overrides, DiagnosticSink& sink) {
  ScenarioDef def;
  def.sourcePath = sourceName;
  def.overrides.assign(overrides.begin(), overrides.end());
  sink.recordOrigins(&def.origins);
  engine::SimulationDef& sim = def.sim;
  // Every top-level table the format knows is asked for below, so that `top.finish()`
  // reports the rest as unknown. A new table ([[faults]], [[expect]], [render]) is one more
  // block here, calling its own reader from section_readers.hpp.
  TableReader top(&root, "", sink);
  {
    TableReader table(top.table("limits"), "limits", sink);
    readLimits(table, def.limits);
    table.finish();
  }
  {
    TableReader table(top.table("scenario"), "scenario", sink);
    readScenarioInfo(table, std::filesystem::path(sourceName).stem().string(), def);
    table.finish();
  }
  {
    TableReader table(top.table("simulation"), "simulation", sink);
    readSimulation(table, def.limits, sim);
    table.finish();
  }
  {
    TableReader table(top.table("world"), "world", sink);
    sim.world = readWorld(table);
    table.finish();
  }
  {
    TableReader table(top.table("execution"), "execution", sink);
    readExecution(table, sim.execution);
    table.finish();
  }
  RobotTypeMap types;
  {
    TableReader table(top.table("robot_types"), "robot_types", sink);
    types = readRobotTypes(table);
  }
  bool trajectoryValid = false;
  {
    TableReader table(top.table("trajectory"), "trajectory", sink);
    const int errorsBefore = sink.errorCount();
    sim.trajectory = readTrajectory(table);
    table.finish();
    trajectoryValid = sink.errorCount() == errorsBefore;
  }
  {
    TableReader table(top.table("output"), "output", sink);
    readOutput(table, def.output);
    table.finish();
  }
  {
    TableReader table(top.table("metrics"), "metrics", sink);
    readMetrics(table, sim);
    table.finish();
  }

  // [control]'s gains come before the team (alpha is every robot's default) and its graph
  // after it (edges name robots).
  TableReader control(top.table("control"), "control", sink);
  double alpha = 1.0;
  double k = 0.5;
  control.number("alpha", alpha, within(engine::limits::kGain));
  control.number("k", k, within(engine::limits::kGain));
  control.choice(
      "pose", sim.pose,
      {{"odometry", engine::PoseSource::kOdometry}, {"truth", engine::PoseSource::kTruth}});
  readScheme(control, sim);

  const Team team = readTeam(top, TeamContext{&types, alpha, referenceStart(sim.trajectory, trajectoryValid),
                                              sim.seed, def.limits.maxRobots});
  sim.robots = team.robots;
  const TeamIndex index(sim.robots);

  TableReader estimation(top.table("estimation"), "estimation", sink);
  estimation.number("gamma", sim.gamma, within(engine::limits::kGain));
  estimation.choice("isolated", sim.isolated,
                    {{"dead_reckon", engine::IsolatedPolicy::kDeadReckon},
                     {"hold", engine::IsolatedPolicy::kHold}});
  toml::source_region graphWhere = estimation.where();
  bool graphValid = false;
  {
    TableReader graph(estimation.table("graph"), "estimation.graph", sink);
    if (graph.present()) {
      graphWhere = graph.where();
    }
    const int errorsBefore = sink.errorCount();
    sim.estimationGraph = readGraph(graph, index, std::nullopt, def.limits.maxEdges);
    graphValid = sink.errorCount() == errorsBefore;
  }
  estimation.finish();
  {
    TableReader graph(control.table("graph"), "control.graph", sink);
    sim.controlGraph = readGraph(graph, index, k, def.limits.maxEdges);
  }
  {
    TableReader safety(control.table("safety"), "control.safety", sink);
    readSafety(safety, sim, sim.safety);
    safety.finish();
  }
  control.finish();
  def.faults = readFaults(top, index, sim);
  {
    TableReader table(top.table("recovery"), "recovery", sink);
    def.recovery = readRecovery(table, top.has("faults"));
    table.finish();
  }
  def.expectations = readExpectations(top, index, sim, def.faults, def.recovery);
  {
    TableReader table(top.table("render"), "render", sink);
    def.render = readRender(table);
    table.finish();
  }
  top.finish();

  checkLeaders(sim, graphValid, graphWhere, sink);
  return def;
}

}  // namespace

LoadResult loadScenarioText(const std::string& text, const std::string& sourceName,
                            std::span<const std::string> overrides) {
  DiagnosticSink sink(sourceName);
  LoadResult result;
  // Nothing may escape: a person gets a message, whatever went wrong.
  try {
    toml::table root;
    try {
      root = parseToml(text, sourceName);
    } catch (const toml::parse_error& error) {
      sink.error(error.source(), "", "TOML syntax error: " + std::string(error.description()));
      result.diagnostics = sink.takeSorted();
      return result;
    }
    // Profiles first, so that --set can change what a profile gave.
    std::vector<std::string> profiles = resolveIncludes(root, sourceName, sink);
    for (Diagnostic& problem : applyOverrides(root, overrides)) {
      sink.add(problem.severity, std::move(problem.where), std::move(problem.keyPath),
               std::move(problem.message));
    }
    ScenarioDef def = readScenario(root, sourceName, overrides, sink);
    def.profiles = std::move(profiles);
    if (interruptRequested()) {
      sink.add(Severity::kError, SourceLocation{sourceName, 0, 0}, "", "loading was interrupted");
    }
    if (!sink.hasErrors()) {
      // The readers' located checks cover validate()'s; a problem left for it to find came
      // from a combination of values, and may have come from an override.
      std::string changedBy;
      for (const std::string& o : overrides) changedBy += (changedBy.empty() ? " (as changed by --set " : ", --set ") + o;
      if (!changedBy.empty()) changedBy += ")";
      for (const std::string& problem : engine::validate(def.sim)) {
        sink.add(Severity::kError, SourceLocation{sourceName, 0, 0}, "", problem + changedBy);
      }
    }
    if (!sink.hasErrors()) {
      result.scenario = std::move(def);
    }
  } catch (const std::exception& error) {
    sink.add(Severity::kError, SourceLocation{sourceName, 0, 0}, "",
             std::string("internal error while loading: ") + error.what());
  }
  result.diagnostics = sink.takeSorted();
  return result;
}

bool isProfileFile(const std::string& path) {
  std::string text, error;
  if (!readInputFile(path, text, error)) return false;
  try {
    const toml::table root = parseToml(text, path);
    return root.contains("profile") && root.get("profile")->is_table();
  } catch (const toml::parse_error&) {
    return false;  // the scenario loader reports the syntax error
  }
}

std::vector<Diagnostic> checkProfileFile(const std::string& path) {
  // A one-robot scenario beside the profile that includes it: the profile's tables are
  // read exactly as a scenario reads them, and the problems located in it are its own.
  const std::filesystem::path file(path);
  const std::string includer = (file.parent_path() / "(scenario including the profile)").string();
  std::ostringstream text;
  text << "include = " << toml::value<std::string>(file.filename().string()) << "\n[[robots]]\nid = 1\nrole = \"leader\"\n";
  std::vector<Diagnostic> own;
  const std::string viaStub = " (included at " + includer;
  for (Diagnostic& d : loadScenarioText(text.str(), includer).diagnostics) {
    if (d.where.file == includer) continue;
    if (const auto at = d.message.find(viaStub); at != std::string::npos) d.message.erase(at);
    own.push_back(std::move(d));
  }
  // [profile] says what the profile is: name and description, nothing else.
  std::string profileText, error;
  if (readInputFile(path, profileText, error)) {
    try {
      const toml::table root = parseToml(profileText, path);
      DiagnosticSink sink(path);
      TableReader profile(root.get("profile") ? root.get("profile")->as_table() : nullptr, "profile", sink);
      std::string unused;
      profile.string("name", unused);
      profile.string("description", unused);
      profile.finish();
      for (Diagnostic& d : sink.takeSorted()) own.push_back(std::move(d));
    } catch (const toml::parse_error&) {
    }
  }
  return own;
}

LoadResult loadScenarioFile(const std::string& path, std::span<const std::string> overrides) {
  std::string text, error;
  if (!readInputFile(path, text, error)) {
    LoadResult result;
    result.diagnostics.push_back(Diagnostic{Severity::kError, SourceLocation{path, 0, 0}, "", error});
    return result;
  }
  return loadScenarioText(text, path, overrides);
}

}  // namespace formsim::scenarios
