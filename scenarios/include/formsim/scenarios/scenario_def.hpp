#pragma once
// A scenario as loaded from TOML: the engine's compiled model plus what only the
// scenario knows (its name, outputs, and the id <-> index map of its robots).

#include <formsim/engine/simulation_def.hpp>
#include <formsim/faults/fault_def.hpp>
#include <formsim/scenarios/expectation.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace formsim::scenarios {

struct OutputDef {
  int recordEvery = 1;      ///< controller samples between rows of timeseries.csv
  bool timeseries = true;   ///< write timeseries.csv at all
  int trailLength = 600;    ///< samples of hand-point history kept for drawing
};

/// [render]: how frames and videos of the scenario look (formsim run --frames/--video).
struct RenderDef {
  int width = 1280;                  ///< px
  int height = 720;                  ///< px
  double fps = 30.0;                 ///< frames per simulated second
  bool followCamera = true;          ///< follow the team; false: the fixed view below
  engine::Vec2 centre{0.0, 0.0};     ///< m, fixed view centre
  double viewWidth = 4.0;            ///< m, fixed view width
  double margin = 0.5;               ///< m, kept around the team by the follow camera
  bool trails = true, edges = true, estimatedFrames = true, hud = true, chart = true, legend = true;
  double trailSeconds = 10.0;        ///< s of hand-point trail
  bool safetyDiscs = true;           ///< each robot's safety disc, with [control.safety] on
};

/// [limits]: how big a run may be before formsim refuses it, so that a typo (a duration
/// of 1e20 s, a million robots) is an error at once instead of a machine brought down.
/// Each may be raised, up to a hard cap, by the scenario or by `--set limits.KEY=N`.
struct LimitsDef {
  std::int64_t maxRobots = 20'000;        ///< robots in the team (about 15 kB of memory each)
  std::int64_t maxSteps = 100'000'000;    ///< physics steps of one run, duration / h
  std::int64_t maxFrames = 100'000;       ///< frames of `run --frames/--video`
  std::int64_t maxEdges = 1'000'000;      ///< edges of one communication graph
};

struct ScenarioDef {
  std::string name;         ///< [scenario] name, or the file's stem
  std::string description;
  std::string sourcePath;   ///< the file it came from
  std::vector<std::string> profiles;  ///< the profile files it included, each once
  engine::SimulationDef sim;
  OutputDef output;
  std::vector<faults::FaultDef> faults;  ///< [[faults]], in file order
  faults::RecoveryDef recovery;          ///< [recovery]: how fault recovery is judged
  std::vector<ExpectationDef> expectations;  ///< [[expect]], in file order
  RenderDef render;                      ///< [render]
  std::vector<std::string> overrides;  ///< the --set k=v applied, in order
  LimitsDef limits;                    ///< [limits]
  /// Where each key outside arrays was given ("case1.toml:3:12" or "--set k=v"), for
  /// problems found after loading (a frame count from duration and fps).
  std::map<std::string, std::string> origins;

  /// Index of the robot with this scenario id, or -1.
  int robotIndex(int id) const;
  /// origins' entry for `keyPath`, or "" when the key took its default.
  std::string originOf(const std::string& keyPath) const;
};

}  // namespace formsim::scenarios
