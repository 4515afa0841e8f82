#pragma once
// One reader per table of a scenario file. Each reads its table through a TableReader, fills
// its part of the definition and reports its own problems; loader.cpp calls them in the order
// their dependencies need (robot types before robots, robots before graphs). A new table
// ([[faults]], [[expect]], [render]) gets a reader declared here, in its own source file, and
// an entry in loader.cpp's list of top-level tables.

#include "toml_reader.hpp"

#include <formsim/engine/simulation_def.hpp>
#include <formsim/scenarios/formation_shapes.hpp>
#include <formsim/scenarios/scenario_def.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// [scenario]: name and description. `defaultName` is the file's stem.
void readScenarioInfo(TableReader& table, const std::string& defaultName, ScenarioDef& out);
/// Hard caps of [limits]: beyond them formsim's counts or memory would not hold.
inline constexpr double kMaxRobotsCap = 1e6;
inline constexpr double kMaxFramesCap = 1e8;
inline constexpr double kMaxEdgesCap = 1e8;
/// [limits]: read first, because the other readers check against them.
void readLimits(TableReader& table, LimitsDef& out);
/// "WHAT, above the limit of N; raise it with [limits] KEY = N or --set limits.KEY=N (at
/// most CAP)": the message of a value over one of the [limits].
std::string aboveLimit(const std::string& what, const std::string& limitKey, std::int64_t limit,
                       double cap);

/// [control] scheme and [control.params]: the scheme by its registered name, and the
/// parameters it declares, each checked against its range (scheme_registry.hpp).
void readScheme(TableReader& control, engine::SimulationDef& out);
/// [simulation]: times, steps and seed. Warns when the controller period is not a whole
/// number of physics steps, and rounds it. The run's physics steps must be within
/// `bounds.maxSteps`.
void readSimulation(TableReader& table, const LimitsDef& bounds, engine::SimulationDef& out);
/// [output]
void readOutput(TableReader& table, OutputDef& out);
/// [metrics]
void readMetrics(TableReader& table, engine::SimulationDef& out);
/// [world] with its [[world.walls]] and [[world.obstacles]].
engine::WorldDef readWorld(TableReader& table);
/// [trajectory]
engine::TrajectoryDef readTrajectory(TableReader& table);
/// [execution]: each robot's clock, messages, encoders and motors (read_execution.cpp).
void readExecution(TableReader& table, engine::ExecutionDef& out);

/// Robot types by name; "amigobot" and "pioneer3dx" are always there.
using RobotTypeMap = std::map<std::string, engine::RobotTypeDef, std::less<>>;
/// [robot_types.NAME] tables, each a shipped or defined `base` with fields changed.
RobotTypeMap readRobotTypes(TableReader& table);
/// "amigobot, pioneer3dx, ..." for messages.
std::string describeTypeNames(const RobotTypeMap& types);

/// [formation] as read, before the team size is known.
struct FormationSpec {
  bool present = false;
  bool isExplicit = false;  ///< shape = "explicit": `offsets` lists every slot
  FormationShape shape = FormationShape::kBox;
  double size = 0.6;                  ///< m
  int columns = 0;                    ///< grid; 0: defaultGridColumns
  std::vector<engine::Vec2> offsets;  ///< m, explicit slots in robot order
  bool valid = true;                  ///< false when [formation] itself had an error
  toml::source_region shapeWhere;     ///< for "a box needs 4 robots"
  toml::source_region offsetsWhere;   ///< for "3 offsets for 4 robots"
};
FormationSpec readFormation(TableReader& table);
/// The slots of a `robotCount`-robot team, or nullopt (reported) when the shape cannot
/// hold that many.
std::optional<std::vector<engine::Vec2>> formationSlots(const FormationSpec& spec, int robotCount,
                                                        DiagnosticSink& sink);

/// What the robot readers need from the tables read before them.
struct TeamContext {
  const RobotTypeMap* types = nullptr;
  /// 1/s, control.alpha
  double defaultAlpha = 1.0;
  /// xi_d(0), the desired frame a [team] starts in
  engine::FormationState referenceStart = engine::FormationState::Zero();
  /// simulation.seed, for the start and estimate jitter
  std::uint64_t seed = 1;
  /// limits.max_robots: a team above it is refused before it is built
  std::int64_t maxRobots = LimitsDef{}.maxRobots;
};

/// The team as read from [formation], [team] and [[robots]]: robots in SimulationDef order.
struct Team {
  std::vector<engine::RobotDef> robots;
};
/// Reads [formation], [team] and [[robots]] from the top-level table.
Team readTeam(TableReader& root, const TeamContext& context);

/// Robot ids and slots by index, for reading graphs.
struct TeamIndex {
  std::vector<int> ids;
  std::vector<engine::Vec2> offsets;
  std::map<int, int> indexOfId;

  explicit TeamIndex(const std::vector<engine::RobotDef>& robots);
  std::optional<int> index(int id) const;
  /// "1, 2, 3, 4" or, for longer teams, with runs shortened: "1..100".
  std::string describeIds() const;
};

/// [control.safety], read after the team: its warnings compare the discs with the
/// robots' chassis and kappa with the controller period.
void readSafety(TableReader& table, const engine::SimulationDef& sim, engine::SafetyDef& out);

/// A graph table (estimation.graph, control.graph). `edgeWeight` is control.k for the
/// control graph, which alone may carry `weights`; estimation edges have weight 1.
engine::Digraph readGraph(TableReader& table, const TeamIndex& team,
                          std::optional<double> edgeWeight, std::int64_t maxEdges);

}  // namespace formsim::scenarios
