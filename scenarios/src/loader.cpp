// The two stages of loading: parse the TOML (a syntax error stops here), then apply the
// overrides and read every table, collecting every problem; the engine's validate() has the
// last word on a scenario that read cleanly.
#include <formsim/scenarios/loader.hpp>

#include "diagnostic_sink.hpp"
#include "overrides.hpp"
#include "fault_readers.hpp"
#include "section_readers.hpp"

#include <formsim/engine/trajectory.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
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

// The theory of SPEC section 2: estimates converge only when every robot hears, through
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
  if (reach.spanningTree || reach.cutOff.empty()) {
    return;
  }
  std::string ids;
  for (const int index : reach.cutOff) {
    ids += (ids.empty() ? "" : ", ") + std::to_string(sim.robots[index].id);
  }
  const bool one = reach.cutOff.size() == 1;
  sink.warning(graphWhere, "estimation.graph",
               "no directed spanning tree from the leaders: robot" + std::string(one ? " " : "s ") +
                   ids + (one ? " hears" : " hear") + " from no leader, so " +
                   (one ? "its estimate" : "their estimates") +
                   " will not converge to the desired formation state");
}

ScenarioDef readScenario(toml::table& root, const std::string& sourceName,
                         std::span<const std::string> overrides, DiagnosticSink& sink) {
  ScenarioDef def;
  def.sourcePath = sourceName;
  def.overrides.assign(overrides.begin(), overrides.end());
  engine::SimulationDef& sim = def.sim;
  // Every top-level table the format knows is asked for below, so that `top.finish()`
  // reports the rest as unknown. A new table ([[faults]], [[expect]], [render]) is one more
  // block here, calling its own reader from section_readers.hpp.
  TableReader top(&root, "", sink);
  {
    TableReader table(top.table("scenario"), "scenario", sink);
    readScenarioInfo(table, std::filesystem::path(sourceName).stem().string(), def);
    table.finish();
  }
  {
    TableReader table(top.table("simulation"), "simulation", sink);
    readSimulation(table, sim);
    table.finish();
  }
  {
    TableReader table(top.table("world"), "world", sink);
    sim.world = readWorld(table);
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
  control.number("alpha", alpha, kPositive);
  control.number("k", k, kPositive);
  control.choice(
      "pose", sim.pose,
      {{"odometry", engine::PoseSource::kOdometry}, {"truth", engine::PoseSource::kTruth}});

  const Team team = readTeam(
      top, TeamContext{&types, alpha, referenceStart(sim.trajectory, trajectoryValid), sim.seed});
  sim.robots = team.robots;
  const TeamIndex index(sim.robots);

  TableReader estimation(top.table("estimation"), "estimation", sink);
  estimation.number("gamma", sim.gamma, kPositive);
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
    sim.estimationGraph = readGraph(graph, index, std::nullopt);
    graphValid = sink.errorCount() == errorsBefore;
  }
  estimation.finish();
  {
    TableReader graph(control.table("graph"), "control.graph", sink);
    sim.controlGraph = readGraph(graph, index, k);
  }
  control.finish();
  def.faults = readFaults(top, index, sim);
  {
    TableReader table(top.table("recovery"), "recovery", sink);
    def.recovery = readRecovery(table);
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
      root = toml::parse(text, sourceName);
    } catch (const toml::parse_error& error) {
      sink.error(error.source(), "", "TOML syntax error: " + std::string(error.description()));
      result.diagnostics = sink.takeSorted();
      return result;
    }
    applyOverrides(root, overrides, sink);
    ScenarioDef def = readScenario(root, sourceName, overrides, sink);
    if (!sink.hasErrors()) {
      for (const std::string& problem : engine::validate(def.sim)) {
        sink.add(Severity::kError, SourceLocation{sourceName, 0, 0}, "", problem);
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

LoadResult loadScenarioFile(const std::string& path, std::span<const std::string> overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult result;
    result.diagnostics.push_back(
        Diagnostic{Severity::kError, SourceLocation{path, 0, 0}, "",
                   "cannot open the file: " + std::string(std::strerror(errno))});
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return loadScenarioText(text.str(), path, overrides);
}

}  // namespace formsim::scenarios
